#pragma once
// The value under the cursor of the slice views, without Qt: the geometry of a vtkImageData
// (spacing, origin and its direction matrix), the value of one voxel, and the status-bar line
// "voxel (i, j, k) · (x, y, z) mm · value" (the value with "HU" for CT-like data).
#include <string>

#include "SliceGeometry.h"

class vtkImageData;

namespace voxlab {

SliceGeometry sliceGeometryOf(vtkImageData* image); // one voxel at the origin for null

// The first component at the voxel; NaN outside the volume or without scalars.
double voxelValue(vtkImageData* image, const Index3& ijk);

struct VoxelReadout {
  Index3 voxel{0, 0, 0};
  Vec3 world{0, 0, 0};
  double value = 0.0;
  bool integral = false;   // integer data: the value without decimals
  bool hounsfield = false; // CT-like data (isCtLike): the value in HU
};
VoxelReadout readVoxel(vtkImageData* image, const SliceGeometry& g, const Index3& ijk, bool hounsfield);

// "voxel (12, 7, 3) · (10.50, -3.00, 4.20) mm · 0.707107"; integers as integers, other values
// with 6 significant digits, "-1000 HU" for CT; "outside the volume" when the value is NaN.
std::string formatReadout(const VoxelReadout& r);

} // namespace voxlab
