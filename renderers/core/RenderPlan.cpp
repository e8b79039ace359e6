#include "core/RenderPlan.h"

#include <sstream>

namespace voxlab::core {

const char* modeName(RenderMode mode) {
  switch (mode) {
  case RenderMode::Slicer: return "slicer";
  case RenderMode::Mip: return "mip";
  case RenderMode::MinIp: return "minip";
  case RenderMode::Composite: return "composite";
  case RenderMode::Isosurface: return "iso";
  case RenderMode::Levoy: return "levoy";
  }
  return "?";
}

bool parseMode(const std::string& name, RenderMode& mode) {
  for (RenderMode m : {RenderMode::Slicer, RenderMode::Mip, RenderMode::MinIp,
                       RenderMode::Composite, RenderMode::Isosurface, RenderMode::Levoy}) {
    if (name == modeName(m)) {
      mode = m;
      return true;
    }
  }
  return false;
}

const char* interpolationName(Interpolation i) {
  switch (i) {
  case Interpolation::Nearest: return "nearest";
  case Interpolation::Trilinear: return "linear";
  case Interpolation::CubicBSpline: return "bspline";
  case Interpolation::CatmullRom: return "catmull-rom";
  }
  return "?";
}

bool parseInterpolation(const std::string& name, Interpolation& i) {
  for (Interpolation c : {Interpolation::Nearest, Interpolation::Trilinear, Interpolation::CubicBSpline,
                          Interpolation::CatmullRom}) {
    if (name == interpolationName(c)) {
      i = c;
      return true;
    }
  }
  return false;
}

const char* gradientFilterName(GradientFilter g) {
  return g == GradientFilter::Sobel ? "sobel" : g == GradientFilter::FilterDerivative ? "derivative" : "central";
}

bool parseGradientFilter(const std::string& name, GradientFilter& g) {
  for (GradientFilter f : {GradientFilter::Central, GradientFilter::Sobel, GradientFilter::FilterDerivative}) {
    if (name == gradientFilterName(f)) {
      g = f;
      return true;
    }
  }
  return false;
}

bool modeCanShade(RenderMode mode) {
  return mode == RenderMode::Composite || mode == RenderMode::Isosurface ||
         mode == RenderMode::Levoy;
}

namespace {
SidePlan planSide(const SideParams& s, const RenderParams& p) {
  SidePlan out;
  out.mode = s.mode;
  out.shading = s.lighting.shade && modeCanShade(s.mode);
  out.litAtVoxels = out.shading && p.shadeAtVoxels && p.interpolation != Interpolation::Nearest;
  out.gradients = out.shading || s.mode == RenderMode::Levoy;
  out.earlyTermination = s.mode == RenderMode::Composite || s.mode == RenderMode::Levoy;
  // Brick ranges bound nearest and trilinear samples only (cubic taps reach past the cell).
  const bool bounded = p.interpolation == Interpolation::Nearest || p.interpolation == Interpolation::Trilinear;
  out.preIntegrated = p.preIntegration && (s.mode == RenderMode::Composite || s.mode == RenderMode::Levoy);
  out.adaptiveStep = p.adaptiveStep > 0.0f && p.opacityCorrection && s.mode == RenderMode::Composite && !out.preIntegrated;
  out.emptySpaceSkipping =
      p.skipEmptySpace && bounded && s.mode != RenderMode::Slicer && !out.preIntegrated && !out.adaptiveStep;
  return out;
}

void describeSide(std::ostringstream& o, const char* name, const SidePlan& s, float terminationAlpha) {
  o << name << ": " << modeName(s.mode)
    << (s.shading ? (s.litAtVoxels ? ", Phong shading lit at the cell's 8 voxels" : ", Phong shading") : ", no shading")
    << (s.gradients ? ", reads gradients" : ", no gradients");
  if (s.earlyTermination) o << ", early ray termination at opacity " << terminationAlpha;
  else o << ", no early termination";
  o
    << (s.emptySpaceSkipping ? ", skips empty bricks" : "") << (s.adaptiveStep ? ", adaptive step" : "")
    << (s.preIntegrated ? (s.mode == RenderMode::Levoy ? ", pre-integrated triangle (closed form per segment)"
                                                        : ", pre-integrated transfer function (256x256 segment table)")
                        : "")
    << "\n";
}
} // namespace

RenderPlan makePlan(const RenderParams& p) {
  RenderPlan plan;
  plan.cutPlane = p.plane.enabled;
  plan.front = planSide(p.front, p);
  plan.back = plan.cutPlane ? planSide(p.back, p) : SidePlan{};
  plan.gradientVolume = plan.front.gradients || (plan.cutPlane && plan.back.gradients);
  plan.brickGrid = plan.front.emptySpaceSkipping || (plan.cutPlane && plan.back.emptySpaceSkipping);
  plan.interpolation = p.interpolation;
  plan.gradientFilter = p.gradientFilter;
  plan.opacityCorrection = p.opacityCorrection;
  plan.jitter = p.jitter;
  plan.adaptiveThreshold = p.adaptiveStep;
  plan.step = p.step;
  plan.earlyTerminationAlpha = p.earlyTerminationAlpha;
  return plan;
}

std::string RenderPlan::describe() const {
  std::ostringstream o;
  describeSide(o, cutPlane ? "front of plane" : "volume", front, earlyTerminationAlpha);
  if (cutPlane) {
    describeSide(o, "behind plane", back, earlyTerminationAlpha);
  } else {
    o << (cutPlaneClips ? "cutting plane: one side shows nothing, so the plane clips the rays there (no plane test)\n"
                        : "cutting plane: off, no plane test\n");
  }
  if (preIntegrationBuildMs >= 0.0)
    o << "pre-integration table: 256x256, last built in " << preIntegrationBuildMs << " ms\n";
  o << "gradient volume: "
    << (gradientVolume ? (gradientFilter == GradientFilter::Sobel              ? "built (Sobel)"
                          : gradientFilter == GradientFilter::FilterDerivative ? "built (central differences, for bounds; normals from the reconstruction filter's derivative per sample)"
                                                                               : "built (central differences)")
                       : "not built")
    << "\n"
    << "min/max bricks: " << (brickGrid ? "built" : "not built") << "\n"
    << "interpolation: " << (interpolation == Interpolation::Trilinear ? "trilinear" : interpolationName(interpolation))
    << ", step " << step << " world units\n";
  if (front.adaptiveStep || back.adaptiveStep) {
    o << "adaptive step: a step is split into up to 8 samples where its opacity differs from a neighbour's by more than "
      << adaptiveThreshold << "\n";
  }
  if (!opacityCorrection || jitter) {
    o << "accuracy knobs:" << (opacityCorrection ? "" : " no opacity correction") << (jitter ? " jittered samples" : "")
      << "\n";
  }
  return o.str();
}

} // namespace voxlab::core
