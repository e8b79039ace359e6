#include "DicomSeries.h"
#include "SampleVolumes.h"
#include "VolumeFormat.h"
#include "VolumeLoader.h"

#include <catch2/catch.hpp>

#include "../test_skip.h"

#include <vtkDICOMMRGenerator.h>
#include <vtkDICOMWriter.h>
#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkStructuredPointsWriter.h>
#include <vtkXMLImageDataWriter.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sys/resource.h>

using namespace voxlab;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
namespace fs = std::filesystem;

namespace {
const fs::path kOut = VOXLAB_TEST_OUTPUT;
const fs::path kShared = VOXLAB_SHARED_DATA;

// 6 x 5 x 4 int16 volume, value = 100 x + 10 y + z - 500, anisotropic spacing, shifted origin.
vtkSmartPointer<vtkImageData> knownVolume() {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(6, 5, 4);
  img->SetSpacing(0.5, 0.75, 2.0);
  img->SetOrigin(-3.0, 1.0, 10.0);
  img->AllocateScalars(VTK_SHORT, 1);
  auto* p = static_cast<short*>(img->GetScalarPointer());
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 6; ++x) *p++ = static_cast<short>(100 * x + 10 * y + z - 500);
  return img;
}

void checkKnownValues(vtkImageData* img) {
  int dims[3];
  img->GetDimensions(dims);
  REQUIRE(dims[0] == 6);
  REQUIRE(dims[1] == 5);
  REQUIRE(dims[2] == 4);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 6; ++x) {
        INFO("voxel " << x << "," << y << "," << z);
        REQUIRE(img->GetScalarComponentAsDouble(x, y, z, 0) == 100 * x + 10 * y + z - 500);
      }
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}
} // namespace

TEST_CASE("formats are detected by extension, folder and spec", "[app][loader]") {
  CHECK(detectFormat("a/b/head.NII.GZ") == VolumeFormat::Nifti);
  CHECK(detectFormat("x.mha") == VolumeFormat::MetaImage);
  CHECK(detectFormat("x.nhdr") == VolumeFormat::Nrrd);
  CHECK(detectFormat("x.fld") == VolumeFormat::Fld);
  CHECK(detectFormat("x.inv3") == VolumeFormat::Inv3);
  CHECK(detectFormat(kOut.string()) == VolumeFormat::Dicom); // any folder is tried as DICOM
  CHECK(detectFormat("generated:ramp:8") == VolumeFormat::Generated);
  CHECK(detectFormat("notes.txt") == VolumeFormat::Unknown);
  CHECK_THAT(fileDialogFilters().front(), Contains("*.nii.gz") && Contains("*.inv3"));
}

TEST_CASE("VTK-written volumes load with values, spacing and origin", "[app][loader]") {
  auto img = knownVolume();
  const std::string ext = GENERATE(std::string(".mhd"), std::string(".vti"), std::string(".vtk"),
                                   std::string(".nii"));
  const fs::path path = kOut / ("known" + ext);
  if (ext == ".mhd") {
    vtkNew<vtkMetaImageWriter> w;
    w->SetFileName(path.c_str());
    w->SetCompression(false);
    w->SetInputData(img);
    w->Write();
  } else if (ext == ".vti") {
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(img);
    w->Write();
  } else if (ext == ".vtk") {
    vtkNew<vtkStructuredPointsWriter> w;
    w->SetFileName(path.c_str());
    w->SetFileTypeToBinary();
    w->SetInputData(img);
    w->Write();
  } else {
    vtkNew<vtkNIFTIImageWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(img);
    w->Write();
  }
  INFO("format " << ext);
  const LoadResult r = loadVolume(path.string());
  REQUIRE(r.ok);
  checkKnownValues(r.volume.image);
  CHECK(r.volume.info.range[0] == -500.0);
  CHECK(r.volume.info.range[1] == 43.0); // 100*5 + 10*4 + 3 - 500
  CHECK_THAT(r.volume.info.spacing[0], WithinAbs(0.5, 1e-6));
  CHECK_THAT(r.volume.info.spacing[1], WithinAbs(0.75, 1e-6));
  CHECK_THAT(r.volume.info.spacing[2], WithinAbs(2.0, 1e-6));
  if (ext != ".nii") { // NIfTI keeps the origin in its qform, not in the image origin
    CHECK_THAT(r.volume.info.origin[0], WithinAbs(-3.0, 1e-6));
    CHECK_THAT(r.volume.info.origin[2], WithinAbs(10.0, 1e-6));
  }
  std::uint64_t total = 0;
  for (auto c : r.volume.info.histogram.counts) total += c;
  CHECK(total == 120);
}

TEST_CASE("a hand-written NRRD volume loads", "[app][loader]") {
  // VTK's NRRD reader takes a first axis of 9 or fewer samples for vector components, so this
  // volume is 12 wide.
  std::vector<short> v(12 * 5 * 4);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<short>(i) - 100;
  const fs::path path = kOut / "known.nrrd";
  std::string bytes = "NRRD0004\ntype: short\ndimension: 3\nsizes: 12 5 4\nspacings: 0.5 0.75 2\n"
                      "endian: little\nencoding: raw\n\n";
  bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(short));
  writeBytes(path, bytes);
  const LoadResult r = loadVolume(path.string());
  REQUIRE(r.ok);
  CHECK(r.volume.info.dims[0] == 12);
  CHECK(r.volume.info.dims[2] == 4);
  CHECK(r.volume.image->GetScalarComponentAsDouble(3, 2, 1, 0) == 3 + 12 * (2 + 5 * 1) - 100);
  CHECK_THAT(r.volume.info.spacing[1], WithinAbs(0.75, 1e-9));
}

TEST_CASE("bad input gives a message naming the file and the reason", "[app][loader][errors]") {
  SECTION("missing file") {
    const LoadResult r = loadVolume("/nonexistent/x.mhd");
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.error, Contains("/nonexistent/x.mhd") && Contains("no such file"));
  }
  SECTION("unsupported extension") {
    const fs::path p = kOut / "notes.txt";
    writeBytes(p, "hello");
    const LoadResult r = loadVolume(p.string());
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.error, Contains("unsupported file type") && Contains("notes.txt"));
  }
  SECTION("truncated MetaImage raw data") {
    const fs::path p = kOut / "truncated.mhd";
    writeBytes(p, "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\nElementType = MET_SHORT\n"
                  "ElementDataFile = truncated.raw\n");
    writeBytes(kOut / "truncated.raw", std::string(1000, '\1'));
    const LoadResult r = loadVolume(p.string());
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.error, Contains("truncated.mhd") && Contains("truncated data"));
  }
  SECTION("garbage NIfTI") {
    const fs::path p = kOut / "garbage.nii";
    writeBytes(p, std::string(400, 'x'));
    const LoadResult r = loadVolume(p.string());
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.error, Contains("garbage.nii"));
  }
  SECTION("empty VTK XML file") {
    const fs::path p = kOut / "empty.vti";
    writeBytes(p, "");
    const LoadResult r = loadVolume(p.string());
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.error, Contains("empty.vti"));
  }
  SECTION("a legacy .vtk that is not an image") {
    const fs::path p = kOut / "poly.vtk";
    writeBytes(p, "# vtk DataFile Version 3.0\npoly\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 0\n");
    const LoadResult r = loadVolume(p.string());
    CHECK_FALSE(r.ok);
  }
  SECTION("a folder without DICOM files") {
    const fs::path d = kOut / "no_dicom";
    fs::create_directories(d);
    writeBytes(d / "readme.txt", "nothing here");
    const LoadResult r = loadVolume(d.string());
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.error, Contains("no DICOM image series"));
  }
  SECTION("unknown generated field and bad size") {
    CHECK_THAT(loadVolume("generated:torus").error, Contains("unknown generated field"));
    CHECK_THAT(loadVolume("generated:ramp:1").error, Contains("size must be"));
    CHECK_THAT(loadVolume("generated:ramp:abc").error, Contains("size must be"));
  }
}

TEST_CASE("loading can be cancelled from the progress callback", "[app][loader]") {
  auto img = knownVolume();
  const fs::path path = kOut / "cancel.vti";
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(img);
  w->Write();
  LoadOptions options;
  int calls = 0;
  options.progress = [&](double) { return ++calls < 1; };
  const LoadResult r = loadVolume(path.string(), options);
  REQUIRE(calls >= 1);
  CHECK_FALSE(r.ok);
  CHECK(r.cancelled);
}

TEST_CASE("generated volumes carry the analytic field", "[app][loader]") {
  const LoadResult r = loadVolume("generated:ramp:9");
  REQUIRE(r.ok);
  CHECK(r.volume.info.dims[0] == 9);
  CHECK(r.volume.info.scalarType == "float");
  CHECK(r.volume.info.range[0] == 0.0);
  CHECK(r.volume.info.range[1] == 1.0);
  CHECK(r.volume.image->GetScalarComponentAsDouble(4, 2, 7, 0) == 0.5);
}

TEST_CASE("every volume in ../shared/data opens", "[app][loader][shared]") {
  if (!fs::exists(kShared)) {
    VOXLAB_SKIP("no ../shared/data here");
  }
  struct Expect { const char* path; int nx, ny, nz; double minValue; };
  const Expect expected[] = {
      {"ct/invesalius_cranium_ct.mhd", 256, 256, 108, -1024},
      {"ct/christmastree.mhd", 128, 124, 128, 0},
      {"ct/headsq/headsq.mhd", 64, 64, 93, 0},
      {"mri/ch2.nii.gz", 181, 217, 181, 0},
      {"mri/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii.gz", 197, 233, 189, 0},
      {"mri/volpack_brainsmall.mhd", 128, 128, 84, 0},
      {"scivis/hydrogenAtom.mhd", 128, 128, 128, 0},
      {"scivis/neghip.mhd", 64, 64, 64, 0},
      {"scivis/bucky.mhd", 32, 32, 32, 0},
      {"scivis/hydrogen.vti", 64, 64, 64, 0},
      {"fld/hydrogenAtom.fld", 128, 128, 128, 0},
      {"fld/christmastree.fld", 128, 124, 128, 0},
      {"fld/headsq.fld", 64, 64, 93, 0},
      {"dicom/vs_seg_001_t1_mr_120slices", 512, 512, 120, 0},
  };
  for (const Expect& e : expected) {
    const fs::path p = kShared / e.path;
    INFO(p.string());
    const LoadResult r = loadVolume(p.string());
    REQUIRE(r.ok);
    CHECK(r.volume.info.dims[0] == e.nx);
    CHECK(r.volume.info.dims[1] == e.ny);
    CHECK(r.volume.info.dims[2] == e.nz);
    CHECK(r.volume.info.range[1] > r.volume.info.range[0]);
    if (e.minValue < 0) {
      CHECK(r.volume.info.range[0] == e.minValue);
    }
  }
}

TEST_CASE("the DICOM series in ../shared/data is found and sorted", "[app][dicom][shared]") {
  const fs::path d = kShared / "dicom/vs_seg_001_t1_mr_120slices";
  if (!fs::exists(d)) {
    VOXLAB_SKIP("no shared DICOM series here");
  }
  std::vector<DicomSeriesInfo> series;
  std::string error;
  REQUIRE(findDicomSeries(d.string(), series, error));
  REQUIRE(series.size() == 1);
  CHECK(series[0].fileCount == 120);
  CHECK(series[0].modality == "MR");
  // One file of the series opens the whole series.
  const LoadResult r = loadVolume((d / "1-057.dcm").string());
  REQUIRE(r.ok);
  CHECK(r.volume.info.dims[2] == 120);
  CHECK_THAT(r.volume.info.spacing[2], WithinAbs(1.5, 0.01));
}

TEST_CASE("the default data set is the head CT, or a generated volume with a reason", "[app][samples]") {
  std::string why;
  const SampleVolume s = defaultSample(why);
  if (fs::exists(defaultCtPath())) {
    CHECK(why.empty());
    CHECK(s.id == "cranium-ct");
    const LoadResult r = loadVolume(s.source);
    REQUIRE(r.ok);
    CHECK(r.volume.info.modality == "CT");
    CHECK(r.volume.info.dims[0] == 256);
    CHECK(r.volume.info.dims[2] == 108);
  } else {
    CHECK_THAT(why, Contains("invesalius-examples"));
    CHECK(s.generated);
  }
}

TEST_CASE("a folder with two DICOM series lists both and loads the one asked for", "[app][dicom]") {
  const fs::path dir = kOut / "two_series";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto writeSeries = [&](const char* pattern, const char* description, int slices, short base) {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetDimensions(16, 12, slices);
    img->SetSpacing(0.8, 0.8, 2.5);
    img->AllocateScalars(VTK_SHORT, 1);
    auto* p = static_cast<short*>(img->GetScalarPointer());
    for (int i = 0; i < 16 * 12 * slices; ++i) p[i] = static_cast<short>(base + i % 100);
    vtkNew<vtkDICOMMRGenerator> generator;
    vtkNew<vtkDICOMWriter> writer;
    writer->SetGenerator(generator);
    writer->SetSeriesDescription(description);
    writer->SetFilePrefix(dir.c_str());
    writer->SetFilePattern(pattern);
    writer->SetInputData(img);
    writer->Write();
  };
  writeSeries("%s/A%04.4d.dcm", "first", 5, 10);
  writeSeries("%s/B%04.4d.dcm", "second", 7, 500);

  std::vector<DicomSeriesInfo> series;
  std::string error;
  REQUIRE(findDicomSeries(dir.string(), series, error));
  REQUIRE(series.size() == 2);
  int second = series[0].description == "second" ? 0 : 1;
  CHECK(series[static_cast<std::size_t>(second)].fileCount == 7);

  LoadOptions options;
  options.dicomSeries = second;
  const LoadResult r = loadVolume(dir.string(), options);
  REQUIRE(r.ok);
  CHECK(r.volume.info.dims[2] == 7);
  CHECK(r.volume.info.range[0] == 500.0);
  CHECK_THAT(r.volume.info.spacing[2], WithinAbs(2.5, 1e-3));
  CHECK_THAT(r.volume.info.note, Contains("of 2"));
}

TEST_CASE("DICOM files whose header claims a huge element neither stop the scan nor grow it",
          "[app][dicom][bad-input][dicom-scan]") {
  // Found by fuzz_dicom_scan: 127 bytes of 0xFF after the tag (0020,0013) of a slice make
  // vtk-dicom's header parser ask for 822 MB for a 1.2 KB file (untouched in a release build,
  // shadowed by AddressSanitizer). The scan must list the intact series beside it, refuse the
  // folder that holds only the hostile file with a reason, and not grow the process.
  const fs::path dir = kOut / "huge_element";
  fs::remove_all(dir);
  fs::create_directories(dir / "good");
  fs::create_directories(dir / "bad");
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(4, 3, 2);
  img->AllocateScalars(VTK_SHORT, 1);
  auto* p = static_cast<short*>(img->GetScalarPointer());
  for (int i = 0; i < 24; ++i) p[i] = static_cast<short>(7 * i);
  vtkNew<vtkDICOMMRGenerator> generator;
  vtkNew<vtkDICOMWriter> writer;
  writer->SetGenerator(generator);
  writer->SetSeriesDescription("good");
  writer->SetFilePrefix((dir / "good").c_str());
  writer->SetFilePattern("%s/S%04.4d.dcm");
  writer->SetInputData(img);
  writer->Write();
  std::string slice;
  {
    std::ifstream in(dir / "good" / "S0001.dcm", std::ios::binary);
    slice.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string tag("\x20\x00\x13\x00IS", 6); // (0020,0013) Instance Number, VR IS
  const std::size_t at = slice.find(tag);
  REQUIRE(at != std::string::npos);
  std::string hostile = slice;
  hostile.insert(at + 4, std::string(127, '\xff'));
  for (const fs::path& f : {dir / "good" / "zz-hostile.dcm", dir / "bad" / "hostile.dcm"})
    std::ofstream(f, std::ios::binary) << hostile;
  // The second finding: a meta element (0002,FFFF) with an unknown VR, read as a 4-byte length of
  // 4294967086, for which vtk-dicom asked malloc for 4 GB. The probe in front refuses it.
  // It goes after (0002,0000) UL (12 bytes at 132) and (0002,0001) OB of 2 (14 bytes), at 158.
  std::string claims4g = slice;
  REQUIRE(claims4g.compare(128, 4, "DICM") == 0);
  claims4g.insert(158, std::string("\x02\x00\xff\xff\xff\xff\x00\x00\x2e\xff\xff\xff", 12));
  fs::create_directories(dir / "bad4g");
  for (const fs::path& f : {dir / "good" / "zz-claims4g.dcm", dir / "bad4g" / "claims4g.dcm"})
    std::ofstream(f, std::ios::binary) << claims4g;
  // The third (2026-12-24): 105 bytes, mostly 0xFF, after the tag (0008,0030) Study Time. The
  // element then has VR bytes FF FF and, read as the probe reads an unknown VR, a 4-byte length of
  // 255 that the file holds; vtk-dicom read it otherwise and asked malloc for 4 GB. The probe now
  // refuses any element without a VR of two capital letters.
  const std::string timeTag("\x08\x00\x30\x00TM", 6);
  const std::size_t timeAt = slice.find(timeTag);
  REQUIRE(timeAt != std::string::npos);
  std::string noVr = slice;
  noVr.insert(timeAt + 4, std::string("\xff\xff\xff\xff\xff\x00\x00\x00\x10", 9) + std::string(96, '\xff'));
  fs::create_directories(dir / "badvr");
  for (const fs::path& f : {dir / "good" / "zz-novr.dcm", dir / "badvr" / "novr.dcm"})
    std::ofstream(f, std::ios::binary) << noVr;

  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const long before = u.ru_maxrss;
  std::vector<DicomSeriesInfo> series;
  std::string error;
  REQUIRE(findDicomSeries((dir / "good").string(), series, error));
  REQUIRE(series.size() == 1);
  CHECK(series[0].description == "good");
  CHECK(series[0].fileCount == 2); // the two slices, not the hostile files
  CHECK_FALSE(findDicomSeries((dir / "bad").string(), series, error));
  CHECK_THAT(error, Contains("no DICOM image series found") && Contains("bad"));
  CHECK_FALSE(findDicomSeries((dir / "bad4g").string(), series, error));
  CHECK_THAT(error, Contains("1 files whose header claims more than they hold") &&
                        Contains("claims4g.dcm: element (0002,FFFF) claims 4294967086 bytes"));
  CHECK_FALSE(findDicomSeries((dir / "badvr").string(), series, error));
  CHECK_THAT(error, Contains("novr.dcm: element (0008,0030) has no valid VR"));
  const LoadResult r = loadVolume((dir / "good").string());
  REQUIRE(r.ok);
  CHECK(r.volume.info.dims[2] == 2);
  CHECK(r.volume.info.range[1] == 7.0 * 23);
  getrusage(RUSAGE_SELF, &u);
#if !defined(__SANITIZE_ADDRESS__) // ASan poisons shadow memory for the 822 MB it is asked for
  CHECK(u.ru_maxrss - before < 64 * 1024); // kB: the 64 MB bound of the bad-input matrix
#endif
}
