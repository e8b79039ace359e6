#include "io/HeaderCheck.h"

#include "io/HeaderFile.h"

namespace voxlab {

HeaderCheck headerOk(std::uint64_t bytes) {
  HeaderCheck c;
  c.ok = true;
  c.bytes = bytes;
  return c;
}

HeaderCheck headerRefused(std::string reason) {
  HeaderCheck c;
  c.reason = std::move(reason);
  return c;
}

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

HeaderCheck checkVolumeHeader(const std::string& path) {
  std::uint64_t size = 0;
  const std::string regular = header::regularFile(path, size);
  if (!regular.empty()) return headerRefused(regular);
  const std::string p = header::lower(path);
  if (endsWith(p, ".mhd") || endsWith(p, ".mha")) return checkMetaImageHeader(path);
  if (endsWith(p, ".nrrd") || endsWith(p, ".nhdr")) return checkNrrdHeader(path);
  if (endsWith(p, ".nii") || endsWith(p, ".nii.gz")) return checkNiftiHeader(path);
  if (endsWith(p, ".vti")) return checkVtiHeader(path);
  if (endsWith(p, ".vtk")) return checkLegacyVtkHeader(path);
  return headerOk(0);
}

} // namespace voxlab
