#include "VolumeFormat.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace voxlab {
namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
} // namespace

const std::vector<FormatInfo>& volumeFormats() {
  static const std::vector<FormatInfo> formats = {
      {VolumeFormat::Inv3, "InVesalius project", {".inv3"}},
      {VolumeFormat::Fld, "AVS field", {".fld"}},
      {VolumeFormat::MetaImage, "MetaImage", {".mhd", ".mha"}},
      {VolumeFormat::Nifti, "NIfTI", {".nii", ".nii.gz"}},
      {VolumeFormat::Nrrd, "NRRD", {".nrrd", ".nhdr"}},
      {VolumeFormat::VtkXmlImage, "VTK XML image", {".vti"}},
      {VolumeFormat::VtkLegacy, "VTK legacy structured points", {".vtk"}},
      {VolumeFormat::Dicom, "DICOM", {".dcm"}},
  };
  return formats;
}

const char* formatName(VolumeFormat format) {
  if (format == VolumeFormat::Generated) {
    return "generated";
  }
  for (const auto& f : volumeFormats()) {
    if (f.format == format) {
      return f.name;
    }
  }
  return "unknown";
}

VolumeFormat detectFormat(const std::string& path) {
  if (path.rfind("generated:", 0) == 0) {
    return VolumeFormat::Generated;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return VolumeFormat::Dicom;
  }
  const std::string p = lower(path);
  for (const auto& f : volumeFormats()) {
    for (const char* ext : f.extensions) {
      if (endsWith(p, ext)) {
        return f.format;
      }
    }
  }
  return VolumeFormat::Unknown;
}

std::vector<std::string> fileDialogFilters() {
  std::string all;
  std::vector<std::string> each;
  for (const auto& f : volumeFormats()) {
    std::string patterns;
    for (const char* ext : f.extensions) {
      patterns += (patterns.empty() ? "*" : " *") + std::string(ext);
    }
    all += (all.empty() ? "" : " ") + patterns;
    each.push_back(std::string(f.name) + " (" + patterns + ")");
  }
  std::vector<std::string> filters{"All volumes (" + all + ")"};
  filters.insert(filters.end(), each.begin(), each.end());
  filters.emplace_back("All files (*)");
  return filters;
}

} // namespace voxlab
