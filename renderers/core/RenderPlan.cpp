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

bool modeCanShade(RenderMode mode) {
  return mode == RenderMode::Composite || mode == RenderMode::Isosurface ||
         mode == RenderMode::Levoy;
}

namespace {
SidePlan planSide(const SideParams& s, const RenderParams& p) {
  SidePlan out;
  out.mode = s.mode;
  out.shading = s.lighting.shade && modeCanShade(s.mode);
  out.gradients = out.shading || s.mode == RenderMode::Levoy;
  out.earlyTermination = s.mode == RenderMode::Composite || s.mode == RenderMode::Levoy;
  out.emptySpaceSkipping = p.skipEmptySpace && s.mode != RenderMode::Slicer;
  return out;
}

void describeSide(std::ostringstream& o, const char* name, const SidePlan& s) {
  o << name << ": " << modeName(s.mode) << (s.shading ? ", Phong shading" : ", no shading")
    << (s.gradients ? ", reads gradients" : ", no gradients")
    << (s.earlyTermination ? ", early ray termination" : ", no early termination")
    << (s.emptySpaceSkipping ? ", skips empty bricks" : "") << "\n";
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
  plan.step = p.step;
  return plan;
}

std::string RenderPlan::describe() const {
  std::ostringstream o;
  describeSide(o, cutPlane ? "front of plane" : "volume", front);
  if (cutPlane) {
    describeSide(o, "behind plane", back);
  } else {
    o << "cutting plane: off, no plane test\n";
  }
  o << "gradient volume: " << (gradientVolume ? "built (central differences)" : "not built") << "\n"
    << "min/max bricks: " << (brickGrid ? "built" : "not built") << "\n"
    << "interpolation: " << (interpolation == Interpolation::Trilinear ? "trilinear" : "nearest")
    << ", step " << step << " world units\n";
  return o.str();
}

} // namespace voxlab::core
