#pragma once
// A converged image of a frame, used as ground truth by the accuracy study: every ray in double
// precision with a step a fraction of the frame's, supersampled pixels (box filter), the field
// reconstructed by Catmull-Rom (or the exact analytic field of a generated volume), exact
// opacity correction, the transfer table interpolated linearly, gradients as derivatives of the
// reconstructed field, Blinn-Phong with the exact half vector, iso hits bisected to 1e-12, no
// empty-space skipping and early termination only at 1 - 1e-6. Slow by design: rows run on all
// cores, with progress and cancel.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/Ray.h"
#include "core/RenderParams.h"
#include "core/Volume.h"

namespace voxlab::core {

struct ReferenceOptions {
  int supersample = 3;      // rays per pixel along each image axis
  double stepScale = 0.125; // reference step = the frame's step * stepScale
  // The exact field at an index-space position, when it is known (generated volumes); empty:
  // Catmull-Rom of the voxels, in double.
  std::function<double(double, double, double)> field;
  // Called on the calling thread about once per finished row with the fraction done; return
  // false to cancel (the image is then incomplete and the call returns false).
  std::function<bool(double)> progress;
  int threads = 0; // 0: all cores
};

// Renders pixels [x0, x1) x [y0, y1) of the frame (relative to the geometry's origin) into
// premultiplied RGBA8 at image[(y * stride + x) * 4], as RayCaster::renderTile does.
// `levoyMaxGradient` is the largest world gradient magnitude Levoy's triangle scales with
// (RayCaster::levoyMaxGradient(), so both images use the same one). Returns false on cancel.
template <typename T>
bool renderReference(const VolumeView<T>& volume, const RenderParams& params, const FrameGeometry& geometry,
                     float levoyMaxGradient, int x0, int y0, int x1, int y1, const ReferenceOptions& options,
                     std::uint8_t* image, int stride);

} // namespace voxlab::core
