#pragma once
// Generators for the bad-input matrix: each writes one hostile file (or a small set) of a class
// from issue 10 into a folder. Kept apart from the assertions so every class reads as one line
// in test_bad_inputs.cpp.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

namespace voxlab::hostile {
namespace fs = std::filesystem;

// A temporary folder per case, removed afterwards.
struct Folder {
  fs::path path;
  Folder() {
    static int n = 0;
    path = fs::temp_directory_path() / ("voxlab_input_" + std::to_string(getpid()) + "_" + std::to_string(n++));
    fs::create_directories(path);
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

inline void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline void writeGz(const fs::path& p, const std::string& bytes) {
  gzFile gz = gzopen(p.c_str(), "wb");
  gzwrite(gz, bytes.data(), static_cast<unsigned>(bytes.size()));
  gzclose(gz);
}

// A tar member whose header may claim a size other than its real body (`claimed`).
struct TarMember {
  std::string name, data;
  std::uint64_t claimed = UINT64_MAX; // UINT64_MAX: the body's size
};

inline std::string tarHeader(const std::string& name, std::uint64_t size) {
  char h[512] = {};
  std::memcpy(h, name.data(), std::min<std::size_t>(name.size(), 100));
  std::memcpy(h + 100, "0000644", 7);
  std::memcpy(h + 108, "0001750", 7);
  std::memcpy(h + 116, "0001750", 7);
  if (size < (1ULL << 33)) {
    std::snprintf(h + 124, 12, "%011llo", static_cast<unsigned long long>(size));
  } else { // GNU base-256 for 8 GiB and more
    h[124] = static_cast<char>(0x80);
    for (int i = 0; i < 8; ++i) h[135 - i] = static_cast<char>((size >> (8 * i)) & 0xff);
  }
  std::memcpy(h + 136, "14017272330", 11);
  std::memset(h + 148, ' ', 8);
  h[156] = '0';
  std::memcpy(h + 257, "ustar\0" "00", 8);
  unsigned sum = 0;
  for (unsigned char c : h) sum += c;
  std::snprintf(h + 148, 7, "%06o", sum);
  return std::string(h, 512);
}

inline void writeTarGz(const fs::path& p, const std::vector<TarMember>& members) {
  std::string tar;
  for (const TarMember& m : members) {
    tar += tarHeader(m.name, m.claimed == UINT64_MAX ? m.data.size() : m.claimed);
    tar += m.data + std::string((512 - m.data.size() % 512) % 512, '\0');
  }
  tar += std::string(1024, '\0');
  writeGz(p, tar);
}

inline std::string plist(const std::string& shapeZYX, const std::string& dtype = "int16") {
  return "<?xml version=\"1.0\"?>\n<plist version=\"1.0\"><dict>"
         "<key>matrix</key><dict><key>dtype</key><string>" + dtype + "</string>"
         "<key>filename</key><string>matrix.dat</string>"
         "<key>shape</key><array>" + shapeZYX + "</array></dict>"
         "<key>modality</key><string>CT</string></dict></plist>\n";
}

inline std::string shape(long long z, long long y, long long x) {
  auto i = [](long long v) { return "<integer>" + std::to_string(v) + "</integer>"; };
  return i(z) + i(y) + i(x);
}

inline std::string nestedPlist(int depth) {
  std::string s = "<?xml version=\"1.0\"?>\n<plist version=\"1.0\">";
  for (int i = 0; i < depth; ++i) s += "<array>";
  for (int i = 0; i < depth; ++i) s += "</array>";
  return s + "</plist>\n";
}

// A NIfTI-1 single-file header (352 bytes with the extension flag), then `dataBytes` zeros.
inline std::string nifti(std::vector<short> dims, short datatype, short bitpix, std::size_t dataBytes) {
  std::string h(352, '\0');
  auto put = [&](std::size_t at, const void* v, std::size_t n) { std::memcpy(&h[at], v, n); };
  const int sizeofHdr = 348;
  put(0, &sizeofHdr, 4);
  short dim[8] = {static_cast<short>(dims.size()), 1, 1, 1, 1, 1, 1, 1};
  for (std::size_t i = 0; i < dims.size() && i < 7; ++i) dim[i + 1] = dims[i];
  put(40, dim, sizeof dim);
  put(70, &datatype, 2);
  put(72, &bitpix, 2);
  const float pixdim[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  put(76, pixdim, sizeof pixdim);
  const float voxOffset = 352;
  put(108, &voxOffset, 4);
  put(344, "n+1\0", 4);
  return h + std::string(dataBytes, '\0');
}

inline std::string mhd(const std::string& dims, const std::string& dataFile,
                       const std::string& ndims = "3", const std::string& type = "MET_UCHAR") {
  return "ObjectType = Image\nNDims = " + ndims + "\nDimSize = " + dims + "\nElementType = " + type +
         "\nElementDataFile = " + dataFile + "\n";
}

inline std::string nrrd(const std::string& fields) { return "NRRD0004\n" + fields; }

inline std::string vti(const std::string& extent, const std::string& inner = "") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "<ImageData WholeExtent=\"" + extent + "\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"" +
         extent + "\">\n<PointData Scalars=\"s\">\n<DataArray type=\"Float32\" Name=\"s\" format=\"ascii\">\n0 0\n"
         "</DataArray>\n</PointData>\n" + inner + "</Piece>\n</ImageData>\n</VTKFile>\n";
}

inline std::string deepXml(int depth) {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n"
                  "<ImageData WholeExtent=\"0 1 0 1 0 1\">\n";
  for (int i = 0; i < depth; ++i) s += "<a>";
  for (int i = 0; i < depth; ++i) s += "</a>";
  return s + "</ImageData>\n</VTKFile>\n";
}

inline std::string legacyVtk(const std::string& dims, const std::string& points, std::size_t dataBytes,
                             const std::string& format = "BINARY") {
  return "# vtk DataFile Version 3.0\nhostile\n" + format + "\nDATASET STRUCTURED_POINTS\nDIMENSIONS " +
         dims + "\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA " + points +
         "\nSCALARS s unsigned_char 1\nLOOKUP_TABLE default\n" + std::string(dataBytes, '\1');
}

inline void fifo(const fs::path& p) { ::mkfifo(p.c_str(), 0600); }

// The process's peak resident memory so far, in bytes.
inline std::uint64_t peakRss() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::uint64_t>(u.ru_maxrss) * 1024;
}

} // namespace voxlab::hostile
