#include "VoxelReadout.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace voxlab {

SliceGeometry sliceGeometryOf(vtkImageData* image) {
  if (!image) return {};
  int d[3];
  double s[3], o[3];
  image->GetDimensions(d);
  image->GetSpacing(s);
  image->GetOrigin(o);
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (vtkMatrix3x3* m = image->GetDirectionMatrix()) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) direction[static_cast<std::size_t>(3 * r + c)] = m->GetElement(r, c);
  }
  // Index 0 is the extent's first voxel, wherever the extent starts (VTK places voxel e at
  // origin + D * (e .* spacing)).
  int e[6];
  image->GetExtent(e);
  Vec3 first{o[0], o[1], o[2]};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) first[static_cast<std::size_t>(r)] += direction[static_cast<std::size_t>(3 * r + c)] * e[2 * c] * s[c];
  return SliceGeometry({d[0], d[1], d[2]}, {s[0], s[1], s[2]}, first, direction);
}

double voxelValue(vtkImageData* image, const Index3& ijk) {
  if (!image || !image->GetPointData()->GetScalars()) return std::numeric_limits<double>::quiet_NaN();
  int d[3];
  image->GetDimensions(d);
  for (int a = 0; a < 3; ++a) {
    if (ijk[static_cast<std::size_t>(a)] < 0 || ijk[static_cast<std::size_t>(a)] >= d[a])
      return std::numeric_limits<double>::quiet_NaN();
  }
  // Extents may start anywhere; the voxel counts from the first one.
  int e[6];
  image->GetExtent(e);
  return image->GetScalarComponentAsDouble(e[0] + ijk[0], e[2] + ijk[1], e[4] + ijk[2], 0);
}

VoxelReadout readVoxel(vtkImageData* image, const SliceGeometry& g, const Index3& ijk, bool hounsfield) {
  VoxelReadout r;
  r.voxel = ijk;
  r.world = g.indexToWorld(ijk);
  r.value = voxelValue(image, ijk);
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  r.integral = scalars && scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE;
  r.hounsfield = hounsfield;
  return r;
}

std::string formatReadout(const VoxelReadout& r) {
  char where[160];
  std::snprintf(where, sizeof where, "voxel (%d, %d, %d) · (%.2f, %.2f, %.2f) mm", r.voxel[0], r.voxel[1],
                r.voxel[2], r.world[0], r.world[1], r.world[2]);
  if (std::isnan(r.value)) return std::string(where) + " · outside the volume";
  char value[64];
  if (r.integral) {
    std::snprintf(value, sizeof value, "%.0f", r.value);
  } else {
    std::snprintf(value, sizeof value, "%.6g", r.value);
  }
  return std::string(where) + " · " + value + (r.hounsfield ? " HU" : "");
}

} // namespace voxlab
