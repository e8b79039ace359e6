// NIfTI-1 and NIfTI-2 (.nii, .nii.gz): the fixed binary header is read (through zlib for .gz,
// only its first bytes), its dimensions, datatype and data offset checked, and for .nii the file
// size compared with what the header promises. vtkNIFTIImageReader crashes on datatypes it does
// not know and allocates whatever dim[] claims, so neither reaches it.
#include "io/CheckedSize.h"
#include "io/HeaderCheck.h"
#include "io/HeaderFile.h"

#include <cstring>
#include <map>

#include <zlib.h>

namespace voxlab {
namespace {
using namespace header;

constexpr std::size_t kNifti1Bytes = 348;
constexpr std::size_t kNifti2Bytes = 540;

// The datatypes vtkNIFTIImageReader reads, with bytes per voxel.
long long datatypeBytes(int datatype) {
  static const std::map<int, long long> types = {
      {2, 1}, {4, 2}, {8, 4}, {16, 4}, {64, 8}, {128, 3}, {256, 1}, {512, 2}, {768, 4},
      {1024, 8}, {1280, 8}, {2304, 4}};
  const auto it = types.find(datatype);
  return it == types.end() ? 0 : it->second;
}

template <typename T> T get(const unsigned char* p, std::size_t offset, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p + offset, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

bool readStart(const std::string& path, bool gz, unsigned char* out, std::size_t& got,
               std::string& error) {
  if (gz) {
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f) {
      error = "cannot open it for reading";
      return false;
    }
    const int n = gzread(f, out, static_cast<unsigned>(kNifti2Bytes));
    gzclose(f);
    if (n < 0) {
      error = "its gzip stream is damaged";
      return false;
    }
    got = static_cast<std::size_t>(n);
    return true;
  }
  std::string text;
  bool whole = false;
  if (!readHead(path, kNifti2Bytes, text, whole, error)) return false;
  got = text.size();
  std::memcpy(out, text.data(), got);
  return true;
}
} // namespace

HeaderCheck checkNiftiHeader(const std::string& path) {
  const bool gz = lower(path).size() > 3 && lower(path).compare(path.size() - 3, 3, ".gz") == 0;
  unsigned char h[kNifti2Bytes] = {};
  std::size_t got = 0;
  std::string error;
  if (!readStart(path, gz, h, got, error)) return headerRefused(error);
  if (got < kNifti1Bytes) return headerRefused("too short for a NIfTI header (" + bytesText(got) + ")");
  const std::int32_t sizeofHdr = get<std::int32_t>(h, 0, false);
  bool swap = false;
  int version = 0;
  for (bool s : {false, true}) {
    const std::int32_t v = get<std::int32_t>(h, 0, s);
    if (v == 348) version = 1;
    if (v == 540) version = 2;
    if (version) {
      swap = s;
      break;
    }
  }
  if (version == 0)
    return headerRefused("not a NIfTI file (sizeof_hdr is " + std::to_string(sizeofHdr) +
                         ", not 348 or 540)");
  if (version == 2 && got < kNifti2Bytes) return headerRefused("too short for a NIfTI-2 header");
  const char* magic = reinterpret_cast<const char*>(version == 1 ? h + 344 : h + 4);
  if (std::memcmp(magic, "n+", 2) != 0) {
    if (std::memcmp(magic, "ni", 2) == 0)
      return headerRefused("a NIfTI header of a .hdr/.img pair (VoxLab reads single-file .nii)");
    return headerRefused("no NIfTI magic ('n+1' or 'n+2') in its header");
  }
  long long dim[8];
  for (int i = 0; i < 8; ++i)
    dim[i] = version == 1 ? get<std::int16_t>(h, 40 + 2 * static_cast<std::size_t>(i), swap)
                          : get<std::int64_t>(h, 16 + 8 * static_cast<std::size_t>(i), swap);
  const int datatype = version == 1 ? get<std::int16_t>(h, 70, swap) : get<std::int16_t>(h, 12, swap);
  const double voxOffset = version == 1 ? get<float>(h, 108, swap)
                                        : static_cast<double>(get<std::int64_t>(h, 168, swap));
  if (dim[0] < 1 || dim[0] > 7)
    return headerRefused("dim[0] is " + std::to_string(dim[0]) + " (1 to 7 dimensions)");
  for (int i = 1; i <= dim[0]; ++i)
    if (dim[i] <= 0 || dim[i] > (1LL << 31))
      return headerRefused("dim[" + std::to_string(i) + "] is " + std::to_string(dim[i]) +
                           " (sizes must be positive)");
  const long long elem = datatypeBytes(datatype);
  if (elem == 0)
    return headerRefused("NIfTI datatype " + std::to_string(datatype) +
                         " is not supported (integers of 8 to 64 bits, float32, float64, RGB, RGBA)");
  long long at[7];
  for (int i = 1; i <= 7; ++i) at[i - 1] = i <= dim[0] ? dim[i] : 1;
  const VolumeSize extra = volumeSize({at[3], at[4], at[5], at[6]});
  if (!extra.ok) return headerRefused("dim[4..7]: " + extra.error);
  const VolumeSize size = volumeSize({at[0], at[1], at[2]}, static_cast<long long>(extra.voxels), elem);
  if (!size.ok) return headerRefused("dim[1..3]: " + size.error);
  const double minOffset = version == 1 ? 352 : 544;
  if (!(voxOffset >= minOffset) || voxOffset > 1e12)
    return headerRefused("vox_offset " + std::to_string(voxOffset) + " is outside the file");
  if (!gz) {
    std::uint64_t fileSize = 0;
    regularFile(path, fileSize);
    const auto offset = static_cast<std::uint64_t>(voxOffset);
    if (fileSize < offset || fileSize - offset < size.bytes)
      return headerRefused("truncated data: " + bytesText(fileSize > offset ? fileSize - offset : 0) +
                           " after vox_offset, " + bytesText(size.bytes) + " promised by dim[]");
  }
  return headerOk(size.bytes);
}

} // namespace voxlab
