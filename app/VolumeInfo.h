#pragma once
// What the info panel and `voxlab info` show about a loaded volume.
#include <string>

#include "io/CheckedSize.h"
#include "core/Histogram.h"

class vtkImageData;

namespace voxlab {

struct VolumeInfo {
  int dims[3] = {0, 0, 0};
  double spacing[3] = {1, 1, 1};
  double origin[3] = {0, 0, 0};
  std::string scalarType; // VTK's name: "short", "unsigned char", "float"
  int components = 1;
  double range[2] = {0, 0}; // finite minimum and maximum
  core::Histogram histogram;
  std::string format;   // "MetaImage", "DICOM", ...
  std::string modality; // "CT", "MR" or empty when the file does not say
  bool hasWindow = false;
  double windowLevel = 0.0;
  double windowWidth = 0.0;
  std::string note; // e.g. "series 2 of 3", "component 0 of 3 shown"

  // 0 when the dimensions are not positive or their product would overflow.
  long long voxelCount() const {
    const VolumeSize s = volumeSize({dims[0], dims[1], dims[2]});
    return s.ok ? static_cast<long long>(s.voxels) : 0;
  }
};

// Fills geometry, scalar type, range and a histogram of `bins` bins from the image.
void describeImage(vtkImageData* image, VolumeInfo& info, int bins = 256);

// Multi-line human-readable text (the `voxlab info` output).
std::string formatInfo(const VolumeInfo& info, const std::string& source);

} // namespace voxlab
