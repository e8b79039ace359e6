#pragma once
// A cutting plane one of whose sides shows nothing (a composite side whose transfer function
// has no opacity anywhere, a Levoy side of zero opacity) only removes that half of the volume:
// it is a clipping plane. foldCutPlane turns it into one of the frame's clip planes and the
// side that shows something into the whole volume's, so the frame takes the packet path (the
// plane splits rays only on the scalar path) with the same samples: the kept segment's grid
// starts where the split one did.
#include "core/Ray.h"
#include "core/RenderParams.h"

namespace voxlab::core {

// Whether `side` can show anything at all, whatever the data.
bool sideShowsNothing(const SideParams& side);

// When the plane is on and one side shows nothing: adds the kept half-space to `geometry`'s
// clip planes, moves the kept side into `params.front` and turns the plane off; true then.
// False (and nothing changed) otherwise, or when the index transform is projective or the clip
// region has no room for another plane.
bool foldCutPlane(RenderParams& params, FrameGeometry& geometry);

} // namespace voxlab::core
