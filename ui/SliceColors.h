#pragma once
// The colour of each slice view, as 3D Slicer has them (axial red, coronal green, sagittal
// yellow): its crosshair line in the other views, its title and its line in the 3D view.
#include <array>

#include "SliceGeometry.h"

namespace voxlab {

inline std::array<double, 3> sliceColor(SliceOrientation o) {
  switch (o) {
  case SliceOrientation::Axial: return {0.95, 0.35, 0.35};
  case SliceOrientation::Coronal: return {0.40, 0.85, 0.40};
  case SliceOrientation::Sagittal: return {0.95, 0.85, 0.30};
  }
  return {1, 1, 1};
}

// The view whose slices are normal to index axis `axis` (the one whose line runs across it).
inline SliceOrientation orientationSlicing(const SliceGeometry& g, int axis) {
  for (SliceOrientation o : kSliceOrientations) {
    if (g.frame(o).sliceAxis == axis) return o;
  }
  return SliceOrientation::Axial;
}

} // namespace voxlab
