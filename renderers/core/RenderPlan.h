#pragma once
// What a frame computes, decided once from the scene: which derived data (gradient volume,
// min/max bricks), which per-sample work (shading, plane test), early termination. Printable
// (`voxlab render --print-plan`) and tested, so "MIP, no shading, so no gradients" is a fact
// that can be checked.
#include <string>

#include "core/RenderParams.h"

namespace voxlab::core {

struct SidePlan {
  RenderMode mode = RenderMode::Composite;
  bool shading = false;          // Phong evaluated for contributing samples
  bool litAtVoxels = false;      // shading lights the cell's 8 corner normals (RenderParams::shadeAtVoxels)
  bool gradients = false;        // this side reads the gradient volume
  bool earlyTermination = false; // the ray stops at RenderParams::earlyTerminationAlpha
  bool emptySpaceSkipping = false;
  bool preIntegrated = false; // composite through the pre-integrated table, Levoy through its closed form
  bool adaptiveStep = false;  // composite splits steps where the opacity changes fast
};

struct RenderPlan {
  SidePlan front;
  SidePlan back;
  bool cutPlane = false; // rays are split at the plane; otherwise `back` is unused
  bool cutPlaneClips = false; // the plane had a side that shows nothing: it clips instead (CutPlaneFold.h)
  bool gradientVolume = false;
  bool brickGrid = false;
  Interpolation interpolation = Interpolation::Trilinear;
  GradientFilter gradientFilter = GradientFilter::Central;
  bool opacityCorrection = true;
  bool jitter = false;
  float adaptiveThreshold = 0.0f; // RenderParams::adaptiveStep, for the description
  double step = 1.0;
  float earlyTerminationAlpha = 0.99f;
  // Filled in by RayCaster::prepare when a side pre-integrates: how long its table's last
  // build took (it is rebuilt only when the transfer function, step or correction change).
  double preIntegrationBuildMs = -1.0;

  std::string describe() const; // one line per decision
};

// Shading only matters where a surface or a transfer function is lit.
bool modeCanShade(RenderMode mode);
RenderPlan makePlan(const RenderParams& params);

} // namespace voxlab::core
