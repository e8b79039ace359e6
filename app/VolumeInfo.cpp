#include "VolumeInfo.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <cstdint>
#include <sstream>
#include <vector>

namespace voxlab {
namespace {
template <typename T> void rangeAndHistogram(const T* data, std::size_t n, VolumeInfo& info, int bins) {
  core::valueRange(data, n, info.range[0], info.range[1]);
  info.histogram = core::computeHistogram(data, n, info.range[0], info.range[1], bins);
}
} // namespace

void describeImage(vtkImageData* image, VolumeInfo& info, int bins) {
  image->GetDimensions(info.dims);
  image->GetSpacing(info.spacing);
  image->GetOrigin(info.origin);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars) {
    info.scalarType = "none";
    info.components = 0;
    return;
  }
  info.scalarType = scalars->GetDataTypeAsString();
  info.components = scalars->GetNumberOfComponents();
  const auto n = static_cast<std::size_t>(scalars->GetNumberOfTuples());
  void* p = scalars->GetVoidPointer(0);
  if (info.components != 1) {
    std::vector<double> first(n);
    for (std::size_t i = 0; i < n; ++i) {
      first[i] = scalars->GetComponent(static_cast<vtkIdType>(i), 0);
    }
    rangeAndHistogram(first.data(), n, info, bins);
    return;
  }
  switch (scalars->GetDataType()) {
  case VTK_SIGNED_CHAR: rangeAndHistogram(static_cast<const std::int8_t*>(p), n, info, bins); break;
  case VTK_CHAR:
  case VTK_UNSIGNED_CHAR: rangeAndHistogram(static_cast<const std::uint8_t*>(p), n, info, bins); break;
  case VTK_SHORT: rangeAndHistogram(static_cast<const std::int16_t*>(p), n, info, bins); break;
  case VTK_UNSIGNED_SHORT: rangeAndHistogram(static_cast<const std::uint16_t*>(p), n, info, bins); break;
  case VTK_INT: rangeAndHistogram(static_cast<const std::int32_t*>(p), n, info, bins); break;
  case VTK_UNSIGNED_INT: rangeAndHistogram(static_cast<const std::uint32_t*>(p), n, info, bins); break;
  case VTK_FLOAT: rangeAndHistogram(static_cast<const float*>(p), n, info, bins); break;
  case VTK_DOUBLE: rangeAndHistogram(static_cast<const double*>(p), n, info, bins); break;
  default: {
    std::vector<double> copy(n);
    for (std::size_t i = 0; i < n; ++i) {
      copy[i] = scalars->GetTuple1(static_cast<vtkIdType>(i));
    }
    rangeAndHistogram(copy.data(), n, info, bins);
  }
  }
}

std::string formatInfo(const VolumeInfo& info, const std::string& source) {
  std::ostringstream s;
  s << "source:      " << source << "\n"
    << "format:      " << info.format << "\n"
    << "dimensions:  " << info.dims[0] << " x " << info.dims[1] << " x " << info.dims[2] << "  ("
    << info.voxelCount() << " voxels)\n"
    << "spacing:     " << info.spacing[0] << " " << info.spacing[1] << " " << info.spacing[2] << "\n"
    << "origin:      " << info.origin[0] << " " << info.origin[1] << " " << info.origin[2] << "\n"
    << "scalar type: " << info.scalarType << (info.components > 1 ? " x" + std::to_string(info.components) : "")
    << "\n"
    << "value range: " << info.range[0] << " .. " << info.range[1] << "\n";
  if (info.histogram.nonFinite > 0) {
    s << "non-finite:  " << info.histogram.nonFinite << " voxels (NaN or Inf)\n";
  }
  if (!info.modality.empty()) {
    s << "modality:    " << info.modality << "\n";
  }
  if (info.hasWindow) {
    s << "window:      level " << info.windowLevel << ", width " << info.windowWidth << "\n";
  }
  if (!info.note.empty()) {
    s << "note:        " << info.note << "\n";
  }
  return s.str();
}

} // namespace voxlab
