// The bad-input matrix of issue 10: each class of hostile file is generated into a temporary
// folder and loadVolume (what `voxlab info`, the window and sessions use) must refuse it with a
// message that names the file and the reason, without growing the process by more than
// kMemoryBound (peak RSS, so an allocation that was attempted and failed still counts).
#include "MemoryBudget.h"
#include "VolumeLoader.h"
#include "hostile_files.h"

#include <catch2/catch.hpp>

#include "../test_skip.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <functional>
#include <unistd.h>

using namespace voxlab;
using namespace voxlab::hostile;
using Catch::Matchers::Contains;

namespace {
#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer keeps freed blocks in its quarantine (256 MB by default) and adds shadow
// memory, so peak RSS grows with what a refusal allocated and freed: the 20,001-file DICOM scan
// peaked at +86 MB there (+<10 MB in a release build). The bound stays 64 MB without it.
constexpr std::uint64_t kMemoryBound = 160ull << 20;
#else
constexpr std::uint64_t kMemoryBound = 64ull << 20;
#endif

struct Hostile {
  const char* what;   // the class of input, for the report
  std::string file;   // the file (or folder) handed to loadVolume, inside the temp folder
  std::function<void(const fs::path& dir)> make;
  std::string reason; // must appear in the message
};

void expectRefused(const std::vector<Hostile>& cases) {
  for (const Hostile& c : cases) {
    Folder dir;
    c.make(dir.path);
    const fs::path path = dir.path / c.file;
    const std::uint64_t before = peakRss();
    const LoadResult r = loadVolume(path.string());
    const std::uint64_t grown = peakRss() - before;
    INFO(c.what << ": " << r.error);
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.error, Contains(path.string()) && Contains(c.reason));
    CHECK(grown < kMemoryBound);
  }
}

std::string bytesOf(std::size_t n) { return std::string(n, '\7'); }
} // namespace

TEST_CASE("hostile InVesalius projects are refused", "[app][bad-input][inv3]") {
  expectRefused({
      {"shape whose byte count wraps to 4096 in 64 bits", "wrap.inv3",
       [](const fs::path& d) {
         writeTarGz(d / "wrap.inv3", {{"p/main.plist", plist(shape(308761441, 858001, 69632), "uint8")},
                                      {"p/matrix.dat", bytesOf(4096)}});
       },
       "invalid matrix shape"},
      {"tar member claiming 6 GiB in a tiny archive", "claim.inv3",
       [](const fs::path& d) {
         writeTarGz(d / "claim.inv3", {{"p/main.plist", plist(shape(4, 4, 4))},
                                       {"p/matrix.dat", bytesOf(128), 6ull << 30}});
       },
       "claims 6442450944 bytes"},
      {"matrix member larger than its shape", "bigger.inv3",
       [](const fs::path& d) {
         writeTarGz(d / "bigger.inv3", {{"p/main.plist", plist(shape(4, 4, 4))},
                                        {"p/matrix.dat", bytesOf(100000)}});
       },
       "where 128 are expected"},
      {"plist nested 300000 deep", "deep.inv3",
       [](const fs::path& d) { writeTarGz(d / "deep.inv3", {{"p/main.plist", nestedPlist(300000)}}); },
       "nested too deeply"},
      {"negative shape", "negative.inv3",
       [](const fs::path& d) { writeTarGz(d / "negative.inv3", {{"p/main.plist", plist(shape(-4, 4, 4))}}); },
       "invalid matrix shape"},
  });
}

TEST_CASE("hostile MetaImage headers are refused", "[app][bad-input][metaimage]") {
  expectRefused({
      {"negative DimSize", "neg.mhd", [](const fs::path& d) { write(d / "neg.mhd", mhd("-64 -64 1", "LOCAL")); },
       "DimSize -64 is not a positive size"},
      {"DimSize 2^32", "big.mhd", [](const fs::path& d) { write(d / "big.mhd", mhd("4294967296 1 1", "LOCAL")); },
       "not a positive size"},
      {"non-numeric DimSize", "abc.mhd", [](const fs::path& d) { write(d / "abc.mhd", mhd("64 abc 1", "LOCAL")); },
       "is not 3 integers"},
      {"NDims 65536", "ndims.mhd", [](const fs::path& d) { write(d / "ndims.mhd", mhd("2 2 2", "LOCAL", "65536")); },
       "NDims = 65536"},
      {"overflowing size product", "product.mhd",
       [](const fs::path& d) { write(d / "product.mhd", mhd("2000000000 2000000000 2000000000", "LOCAL")); },
       "more voxels than any volume may hold"},
      {"unknown element type", "type.mhd",
       [](const fs::path& d) { write(d / "type.mhd", mhd("2 2 2", "LOCAL", "3", "MET_COMPLEX")); },
       "ElementType 'MET_COMPLEX'"},
      {"truncated raw data", "short.mhd",
       [](const fs::path& d) {
         write(d / "short.mhd", mhd("64 64 64", "short.raw"));
         write(d / "short.raw", bytesOf(1000));
       },
       "truncated data"},
      {"truncated LOCAL data", "short.mha",
       [](const fs::path& d) { write(d / "short.mha", mhd("64 64 64", "LOCAL") + bytesOf(100)); },
       "truncated data"},
      {"no ElementDataFile", "nodata.mhd",
       [](const fs::path& d) { write(d / "nodata.mhd", "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"); },
       "no ElementDataFile"},
      {"header line of 100000 characters", "long.mhd",
       [](const fs::path& d) { write(d / "long.mhd", "NDims = 3\nDimSize = " + std::string(100000, '1') + "\n"); },
       "longer than 250 characters"},
      // Both overflowed metaio's 255-byte buffers (SIGABRT, found by mutation).
      {"a key of 1000 characters", "key.mhd",
       [](const fs::path& d) { write(d / "key.mhd", "Cente" + std::string(1000, '\xf7') + "rOfRotation = 0 0 0\n" + mhd("6 5 4", "LOCAL")); },
       "line 1 is longer than 250 characters"},
      {"a string value of 1000 characters", "value.mhd",
       [](const fs::path& d) { write(d / "value.mhd", "ObjectType = Ima" + std::string(1000, '\xb8') + "ge\n" + mhd("6 5 4", "LOCAL")); },
       "line 1 is longer than 250 characters"},
      {"CompressedDataSize of 50 GB in a 200-byte file (metaio allocates it)", "csize.mha",
       [](const fs::path& d) {
         write(d / "csize.mha", "NDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\nCompressedData = True\n"
                                "CompressedDataSize = 50000000000\nElementDataFile = LOCAL\n" + bytesOf(100));
       },
       "CompressedDataSize 50000000000 is more than the 100 bytes after the header"},
      {"slice pattern over the whole 64-bit range", "range.mhd",
       [](const fs::path& d) { write(d / "range.mhd", mhd("2 2 2", "s%d -9000000000000000000 9000000000000000000 1")); },
       "longer than 100000 files"},
      {"slice pattern with a second conversion", "pattern.mhd",
       [](const fs::path& d) { write(d / "pattern.mhd", mhd("2 2 2", "s%d%s 1 2 1")); },
       "exactly one %d"},
  });
}

TEST_CASE("data files outside the header's folder are refused", "[app][bad-input][datafile]") {
  expectRefused({
      {"MetaImage data file /etc/passwd", "abs.mhd",
       [](const fs::path& d) { write(d / "abs.mhd", mhd("2 2 2", "/etc/passwd")); }, "is an absolute path"},
      {"MetaImage data file ../", "up.mhd",
       [](const fs::path& d) { write(d / "up.mhd", mhd("2 2 2", "../up.raw")); },
       "climbs out of the header's folder"},
      {"MetaImage data file linked to /dev/zero", "zero.mhd",
       [](const fs::path& d) {
         write(d / "zero.mhd", mhd("1024 1024 1024", "zero.raw"));
         fs::create_symlink("/dev/zero", d / "zero.raw");
       },
       "outside the header's folder"},
      {"MetaImage data file linked to a FIFO in the folder", "fifo.mhd",
       [](const fs::path& d) {
         write(d / "fifo.mhd", mhd("2 2 2", "pipe.raw"));
         fifo(d / "pipe");
         fs::create_symlink(d / "pipe", d / "pipe.raw");
       },
       "not a regular file (a FIFO)"},
      {"NRRD data file /etc/shadow", "abs.nhdr",
       [](const fs::path& d) {
         write(d / "abs.nhdr", nrrd("type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: /etc/shadow\n"));
       },
       "is an absolute path"},
      {"NRRD data file ../../", "up.nhdr",
       [](const fs::path& d) {
         write(d / "up.nhdr", nrrd("type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: ../../x.raw\n"));
       },
       "climbs out of the header's folder"},
  });
}

TEST_CASE("hostile NRRD headers are refused", "[app][bad-input][nrrd]") {
  const std::string fields = "type: short\ndimension: 3\nencoding: raw\n";
  expectRefused({
      {"only the magic line", "magic.nrrd", [](const fs::path& d) { write(d / "magic.nrrd", "NRRD0004\n"); },
       "no 'dimension' field"},
      {"no sizes line", "nosizes.nrrd",
       [&](const fs::path& d) { write(d / "nosizes.nrrd", nrrd(fields + "\n") + bytesOf(64)); }, "no 'sizes' field"},
      {"negative sizes", "neg.nrrd",
       [&](const fs::path& d) { write(d / "neg.nrrd", nrrd(fields + "sizes: 4 -4 4\n\n") + bytesOf(64)); },
       "sizes: -4 is not a positive size"},
      {"huge sizes", "huge.nrrd",
       [&](const fs::path& d) {
         write(d / "huge.nrrd", nrrd(fields + "sizes: 2147483647 2147483647 2147483647\n\n") + bytesOf(64));
       },
       "more voxels than any volume may hold"},
      {"header cut mid-line", "cut.nrrd",
       [&](const fs::path& d) { write(d / "cut.nrrd", nrrd(fields + "sizes: 4 4")); }, "in the middle of a line"},
      {"NUL byte in the header", "nul.nrrd",
       [&](const fs::path& d) { write(d / "nul.nrrd", nrrd(fields + std::string("sizes: 4 4 4\0\n\n", 15)) + bytesOf(128)); },
       "holds a NUL byte"},
      {"truncated raw data", "short.nrrd",
       [&](const fs::path& d) { write(d / "short.nrrd", nrrd(fields + "sizes: 16 16 16\n\n") + bytesOf(100)); },
       "truncated data"},
      {"header with no data", "empty.nrrd",
       [&](const fs::path& d) { write(d / "empty.nrrd", nrrd(fields + "sizes: 16 16 16\n")); }, "holds no data"},
      {"unsupported encoding", "bz.nrrd",
       [](const fs::path& d) {
         write(d / "bz.nrrd", nrrd("type: short\ndimension: 3\nsizes: 2 2 2\nencoding: bzip2\n\n") + bytesOf(16));
       },
       "encoding: 'bzip2'"},
  });
}

TEST_CASE("hostile NIfTI headers are refused", "[app][bad-input][nifti]") {
  expectRefused({
      {"datatype 9999", "dt.nii", [](const fs::path& d) { write(d / "dt.nii", nifti({4, 4, 4}, 9999, 8, 64)); },
       "NIfTI datatype 9999 is not supported"},
      {"datatype 9999 inside gzip", "dt.nii.gz",
       [](const fs::path& d) { writeGz(d / "dt.nii.gz", nifti({4, 4, 4}, 9999, 8, 64)); },
       "NIfTI datatype 9999 is not supported"},
      {"32767^3 int16", "huge.nii",
       [](const fs::path& d) { write(d / "huge.nii", nifti({32767, 32767, 32767}, 4, 16, 0)); },
       "more voxels than any volume may hold"},
      {"negative dimension", "neg.nii", [](const fs::path& d) { write(d / "neg.nii", nifti({4, -4, 4}, 2, 8, 64)); },
       "dim[2] is -4"},
      {"dim[0] of 0", "zero.nii", [](const fs::path& d) { write(d / "zero.nii", nifti({}, 2, 8, 64)); }, "dim[0] is 0"},
      {"truncated data", "short.nii",
       [](const fs::path& d) { write(d / "short.nii", nifti({64, 64, 64}, 2, 8, 1000)); }, "truncated data"},
      {"not NIfTI at all", "garbage.nii", [](const fs::path& d) { write(d / "garbage.nii", std::string(400, 'x')); },
       "not a NIfTI file"},
  });
}

TEST_CASE("hostile VTK files are refused", "[app][bad-input][vtk]") {
  expectRefused({
      {"VTI huge extent", "huge.vti",
       [](const fs::path& d) { write(d / "huge.vti", vti("0 2000000000 0 2000000000 0 2000000000")); },
       "more voxels than any volume may hold"},
      {"VTI extent beyond int (e1 - e0 would overflow)", "wide.vti",
       [](const fs::path& d) { write(d / "wide.vti", vti("-9000000000000000000 9000000000000000000 0 1 0 1")); },
       "beyond an extent's range"},
      {"VTI inverted extent", "inverted.vti", [](const fs::path& d) { write(d / "inverted.vti", vti("0 -5 0 3 0 3")); },
       "dimension 1 is -4"},
      {"VTI non-numeric extent", "text.vti", [](const fs::path& d) { write(d / "text.vti", vti("0 a 0 3 0 3")); },
       "is not six integers"},
      {"VTI nested 300000 deep", "deep.vti", [](const fs::path& d) { write(d / "deep.vti", deepXml(300000)); },
       "nested deeper than 32 levels"},
      {"legacy negative DIMENSIONS", "neg.vtk",
       [](const fs::path& d) { write(d / "neg.vtk", legacyVtk("-4 4 4", "64", 64)); }, "sizes must be positive"},
      {"legacy truncated binary data", "short.vtk",
       [](const fs::path& d) { write(d / "short.vtk", legacyVtk("8 8 8", "512", 100)); }, "truncated data"},
      {"legacy truncated ASCII data", "short_ascii.vtk",
       [](const fs::path& d) { write(d / "short_ascii.vtk", legacyVtk("8 8 8", "512", 100, "ASCII")); },
       "truncated data"},
      {"legacy POINT_DATA not matching DIMENSIONS", "count.vtk",
       [](const fs::path& d) { write(d / "count.vtk", legacyVtk("4 4 4", "1000000", 64)); }, "does not match DIMENSIONS"},
      {"legacy polydata", "poly.vtk",
       [](const fs::path& d) {
         write(d / "poly.vtk", "# vtk DataFile Version 3.0\np\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 0\n");
       },
       "is not an image"},
  });
}

TEST_CASE("damaged compressed data is refused, not loaded as zeros", "[app][bad-input][decompress]") {
  expectRefused({
      {"NRRD gzip encoding over bytes that are not gzip", "gz.nrrd",
       [](const fs::path& d) {
         write(d / "gz.nrrd", nrrd("type: uchar\ndimension: 3\nsizes: 16 16 16\nencoding: gzip\n\n") + bytesOf(100));
       },
       "gzip"},
      {"NIfTI.gz cut in half", "cut.nii.gz",
       [](const fs::path& d) {
         std::string volume = nifti({64, 64, 64}, 2, 8, 0);
         for (int i = 0; i < 64 * 64 * 64; ++i) volume += static_cast<char>(i * 7919 % 251); // not compressible to nothing
         writeGz(d / "whole.nii.gz", volume);
         std::ifstream in(d / "whole.nii.gz", std::ios::binary);
         const std::string gz((std::istreambuf_iterator<char>(in)), {});
         write(d / "cut.nii.gz", gz.substr(0, gz.size() / 2));
       },
       "truncated"},
  });
}

TEST_CASE("FIFOs, devices and links to them are refused without being opened", "[app][bad-input][special]") {
  std::vector<Hostile> cases;
  for (const char* name : {"pipe.fld", "pipe.nii", "pipe.mhd", "pipe.nrrd", "pipe.inv3", "pipe.vti", "pipe.vtk"}) {
    cases.push_back({"FIFO", name, [name](const fs::path& d) { fifo(d / name); }, "not a regular file (a FIFO)"});
  }
  cases.push_back({"link to /dev/null", "null.nrrd",
                   [](const fs::path& d) { fs::create_symlink("/dev/null", d / "null.nrrd"); },
                   "not a regular file (a character device)"});
  cases.push_back({"link to /dev/zero", "zero.fld",
                   [](const fs::path& d) { fs::create_symlink("/dev/zero", d / "zero.fld"); },
                   "not a regular file (a character device)"});
  cases.push_back({"DICOM folder holding only a FIFO", "series",
                   [](const fs::path& d) {
                     fs::create_directories(d / "series");
                     fifo(d / "series" / "1.dcm");
                   },
                   "1 entries that are not regular files skipped"});
  expectRefused(cases);
}

TEST_CASE("a folder scan for DICOM stops at its file limit and says so", "[app][bad-input][dicom-scan]") {
  // `voxlab info /` walked 26 000 files; the scan stops after 20 000 within 4 folder levels.
  expectRefused({{"folder with 20001 files", "many",
                  [](const fs::path& d) {
                    fs::create_directories(d / "many" / "a");
                    for (int i = 0; i <= 20000; ++i) write(d / "many" / "a" / std::to_string(i), "");
                  },
                  "holds more than 20000 files within 4 folder levels"}});
}

TEST_CASE("a volume larger than the memory budget is refused before it is read", "[app][bad-input][budget]") {
  setMemoryAvailableForTesting(8'000'000'000ull);
  expectRefused({
      {"NIfTI.gz claiming 2048^3 float32 (a zlib bomb's header)", "bomb.nii.gz",
       [](const fs::path& d) { writeGz(d / "bomb.nii.gz", nifti({2048, 2048, 2048}, 16, 32, 4096)); },
       "needs 240.5 GB, 8.0 GB available"},
      {"compressed MetaImage claiming 1024^3 x 8 bytes", "bomb.mha",
       [](const fs::path& d) {
         write(d / "bomb.mha", "NDims = 3\nDimSize = 1024 1024 1024\nElementType = MET_DOUBLE\n"
                               "CompressedData = True\nElementDataFile = LOCAL\n" + bytesOf(4096));
       },
       "needs 60.1 GB, 8.0 GB available"},
  });
  // The same budget for generated volumes: refused at once, nothing sampled.
  const std::uint64_t before = peakRss();
  const LoadResult big = loadVolume("generated:sphere:1024");
  CHECK_FALSE(big.ok);
  CHECK_THAT(big.error, Contains("generated:sphere:1024") && Contains("needs 30.1 GB, 8.0 GB available"));
  CHECK(peakRss() - before < kMemoryBound);
  CHECK(loadVolume("generated:sphere:64").ok); // 1 MB x 7 fits
  setMemoryAvailableForTesting(0);
}

TEST_CASE("an error VTK reports while reading becomes the refusal", "[app][bad-input][vtk-error]") {
  Folder dir;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 32);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* v = static_cast<float*>(image->GetScalarPointer());
  for (int i = 0; i < 32 * 32 * 32; ++i) v[i] = static_cast<float>(i % 97);
  const fs::path path = dir.path / "damaged.vti";
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(image);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  REQUIRE(w->Write() == 1);
  REQUIRE(loadVolume(path.string()).ok); // the intact file loads
  // Overwrite the compressed blocks (past the '_' that starts the appended data) with noise.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t start = bytes.find("<AppendedData");
  REQUIRE(start != std::string::npos);
  const std::size_t data = bytes.find('_', start) + 1;
  for (std::size_t i = data + 64; i + 20 < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 131 % 251);
  write(path, bytes);
  const LoadResult r = loadVolume(path.string());
  INFO(r.error);
  CHECK_FALSE(r.ok);
  // The reader's own error, and what its zlib compressor printed through vtkOutputWindow
  // (caught by VtkMessageCapture, not printed).
  CHECK_THAT(r.error, Contains("damaged.vti") && Contains("Error reading extent 0 31 0 31 0 31") &&
                          Contains("Zlib error while uncompressing data"));
}


TEST_CASE("std::bad_alloc inside a VTK reader becomes the refusal", "[app][bad-input][exception]") {
#if defined(__SANITIZE_ADDRESS__)
  VOXLAB_SKIP("AddressSanitizer reports an impossible new[] as fatal instead of throwing std::bad_alloc");
#endif
  // A compressed VTI whose block header claims 2^58 blocks: vtkXMLDataParser news an array of
  // 2^58 sizes, which throws before touching memory. loadVolume's boundary catches it.
  expectRefused({{"VTI compressed block count of 2^58", "blocks.vti",
                  [](const fs::path& d) {
                    std::string header =
                        "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\""
                        " header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n"
                        "<ImageData WholeExtent=\"0 3 0 3 0 3\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
                        "<Piece Extent=\"0 3 0 3 0 3\">\n<PointData Scalars=\"s\">\n"
                        "<DataArray type=\"UInt8\" Name=\"s\" format=\"appended\" offset=\"0\"/>\n"
                        "</PointData>\n</Piece>\n</ImageData>\n<AppendedData encoding=\"raw\">\n_";
                    const std::uint64_t words[3] = {1ull << 58, 64, 64};
                    header.append(reinterpret_cast<const char*>(words), sizeof words);
                    write(d / "blocks.vti", header + std::string(64, '\0') + "\n</AppendedData>\n</VTKFile>\n");
                  },
                  "out of memory while reading it"}});
}
