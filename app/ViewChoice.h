#pragma once
// Which way a freshly opened volume faces the camera (no Qt, no rendering).
#include "vtk/ComparisonScene.h"

namespace voxlab {

struct VolumeInfo;

// Medical volumes (CT, MR) from the front, anything else down z; but a thin volume (its smallest
// extent in world units under an eighth of its largest, e.g. a 3-slice series) faces its largest
// side: it is looked at along its thin axis instead of showing itself edge-on as a strip.
ViewOrientation initialOrientation(const VolumeInfo& info);

} // namespace voxlab
