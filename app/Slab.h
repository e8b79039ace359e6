#pragma once
// A slab (issue 11, item 3): the part of the volume within half a thickness of the cutting
// plane, for thick-slab MIP (angiography) and MinIP (airways). It is two clipping planes with
// opposite normals, which every mapper honours through vtkAbstractMapper's clipping planes. It
// follows the cutting plane (position and normal) whether or not the plane also cuts. No Qt.
#include <array>
#include <vector>

#include "SideSettings.h"

namespace voxlab {

struct VolumeInfo;

// Thickness in world units (millimetres for medical data).
constexpr double kMinSlabThickness = 0.5;
constexpr double kDefaultCtSlabThickness = 10.0; // a usual thick-slab MIP of CT angiography
constexpr double kDefaultSlabShare = 0.1;        // of the smallest extent, for data that is not CT

struct SlabSettings {
  bool enabled = false;
  double thickness = kDefaultCtSlabThickness;
  bool operator==(const SlabSettings& o) const { return enabled == o.enabled && thickness == o.thickness; }
  bool operator!=(const SlabSettings& o) const { return !(*this == o); }
};

// The volume's extent, the largest thickness that still clips: the length of its diagonal
// (any plane direction), at least kMinSlabThickness.
double maxSlabThickness(const VolumeInfo& info);
// The thickness a slab starts with on this data: kDefaultCtSlabThickness for CT, else
// kDefaultSlabShare of the smallest extent; within [kMinSlabThickness, maxSlabThickness].
double defaultSlabThickness(const VolumeInfo& info);
double clampSlabThickness(double thickness, const VolumeInfo& info);

// A clipping plane as VTK takes it: origin (x, y, z) then normal (x, y, z); the half-space
// the normal points into is kept.
using ClipPlane = std::array<double, 6>;
// The slab's two planes: at the cutting plane's point +- thickness/2 along its normal, normals
// facing each other. Empty when the slab is off.
std::vector<ClipPlane> slabPlanes(const CutPlaneSettings& plane, const SlabSettings& slab, const VolumeInfo& info);
// The cutting plane's point: the volume centre moved `offset` along the normal.
std::array<double, 3> planePoint(const CutPlaneSettings& plane, const VolumeInfo& info);

} // namespace voxlab
