#include "AccuracyVariants.h"

#include "core/RenderParams.h"
#include "vtk/BuiltinMappers.h"

#include <sstream>

namespace voxlab {

namespace {
// VTK's mapper `id` at step s (they interpolate linearly from the property).
AccuracyVariant vtkVariant(const std::string& id, core::RenderMode m, double s) {
  AccuracyVariant x;
  x.mapper = id;
  x.stepVoxels = s;
  x.technique.mode = m;
  std::ostringstream n;
  n << id << " step " << s;
  x.name = n.str();
  return x;
}

template <class Ours> std::vector<AccuracyVariant> lightVariants(core::RenderMode m, const Ours& ours) {
  const core::Interpolation lin = core::Interpolation::Trilinear;
  std::vector<AccuracyVariant> v{ours(lin, 2.0), ours(lin, 1.0), ours(lin, 0.5),
                                 ours(core::Interpolation::CatmullRom, 1.0)};
  AccuracyVariant k = ours(lin, 1.0, "image / 2");
  k.coarsen = 2;
  v.push_back(k);
  if (m == core::RenderMode::Composite) { // the light and the termination that beat fixed-point
    for (double s : {1.0, 0.5}) {
      AccuracyVariant lit = ours(lin, s, "lit at voxels");
      lit.technique.shadeAtVoxels = true;
      v.push_back(lit);
      lit = ours(lin, s, "lit at voxels early termination 0.999");
      lit.technique.shadeAtVoxels = true;
      lit.technique.earlyTerminationAlpha = 0.999f;
      v.push_back(lit);
    }
  }
  if (m == core::RenderMode::Levoy) return v; // VTK has no Levoy weighting to compare
  if (m != core::RenderMode::Isosurface)
    for (double s : {2.0, 1.0, 0.5}) v.push_back(vtkVariant(mapper_id::kFixedPoint, m, s));
  v.push_back(vtkVariant(mapper_id::kGpu, m, 1.0));
  return v;
}
} // namespace

std::vector<AccuracyVariant> accuracyVariants(const std::string& mode, bool quick, bool light) {
  core::RenderMode m = core::RenderMode::Composite;
  core::parseMode(mode, m);
  std::vector<AccuracyVariant> v;
  auto ours = [&](core::Interpolation interp, double step, const std::string& extra = std::string()) {
    AccuracyVariant x;
    x.mapper = mapper_id::kVoxlab;
    x.interpolation = core::interpolationName(interp);
    x.stepVoxels = step;
    x.technique.mode = m;
    x.technique.interpolation = interp;
    std::ostringstream n;
    n << x.interpolation << " step " << step << (extra.empty() ? "" : " " + extra);
    x.name = n.str();
    return x;
  };
  if (light) return lightVariants(m, ours);
  const std::vector<double> steps = quick ? std::vector<double>{2, 0.5} : std::vector<double>{2, 1, 0.5, 0.25};
  std::vector<core::Interpolation> filters{core::Interpolation::Nearest, core::Interpolation::Trilinear,
                                           core::Interpolation::CatmullRom};
  if (!quick && m != core::RenderMode::Isosurface) filters.push_back(core::Interpolation::CubicBSpline);
  for (core::Interpolation f : filters)
    for (double s : steps) v.push_back(ours(f, s));
  // A MIP's largest value sits at a voxel far more often than between them, and nearest reads
  // voxels: between its quick steps 2 and 0.5 lies the point that matters (the CT's MIP).
  if (quick && (m == core::RenderMode::Mip || m == core::RenderMode::MinIp))
    v.push_back(ours(core::Interpolation::Nearest, 1));
  // The other knobs, one at a time, at trilinear and a one-voxel step.
  const core::Interpolation lin = core::Interpolation::Trilinear;
  if (m == core::RenderMode::Composite) {
    AccuracyVariant a = ours(lin, 1, "no opacity correction");
    a.technique.opacityCorrection = false;
    v.push_back(a);
    AccuracyVariant b = ours(lin, 1, "jittered");
    b.technique.jitter = true;
    v.push_back(b);
    for (double s : {2.0, 1.0}) { // issue 12 item 3: the segment table, its build in the time
      AccuracyVariant pre = ours(lin, s, "pre-integrated");
      pre.technique.preIntegration = true;
      v.push_back(pre);
    }
    for (float et : {0.95f, 0.999f}) {
      AccuracyVariant c = ours(lin, 1, "early termination " + std::to_string(et).substr(0, 5));
      c.technique.earlyTerminationAlpha = et;
      v.push_back(c);
    }
  }
  if (m == core::RenderMode::Composite && !quick) { // finer only where the opacity changes fast
    AccuracyVariant a = ours(lin, 1, "adaptive 0.02");
    a.technique.adaptiveStep = 0.02f;
    v.push_back(a);
  }
  if (m == core::RenderMode::Levoy) { // the triangle's closed-form integral per segment
    for (double s : {2.0, 1.0}) {
      AccuracyVariant pre = ours(lin, s, "pre-integrated");
      pre.technique.preIntegration = true;
      v.push_back(pre);
    }
  }
  if (m == core::RenderMode::Isosurface) {
    for (double s : {2.0, 1.0}) {
      AccuracyVariant a = ours(lin, s, "no hit refinement");
      a.technique.refineIsoHit = false;
      v.push_back(a);
    }
  }
  // MIP (and MinIP) has no knob beyond the filter, the step and the image size: one sample's
  // colour and opacity, unlit (the study turns shading off), is not integrated along the ray
  // (no opacity correction, pre-integration or jitter) and never ends early.
  if (m != core::RenderMode::Mip && m != core::RenderMode::MinIp) {
    AccuracyVariant g = ours(lin, 1, "Sobel gradients");
    g.technique.gradientFilter = core::GradientFilter::Sobel;
    v.push_back(g);
    // Light at the voxels, interpolated, as VTK's fixed-point mapper does (issue 12 item 1).
    for (double s : {1.0, 0.5}) {
      AccuracyVariant sv = ours(lin, s, "lit at voxels");
      sv.technique.shadeAtVoxels = true;
      v.push_back(sv);
    }
    if (m == core::RenderMode::Composite) {
      // Lit at the voxels and run on to 0.999: where the opacity is low (the MRI) the last
      // percent a ray sees before 0.99 is what fixed-point's longer rays keep.
      AccuracyVariant se = ours(lin, 1, "lit at voxels early termination 0.999");
      se.technique.shadeAtVoxels = true;
      se.technique.earlyTerminationAlpha = 0.999f;
      v.push_back(se);
    }
    // Normals from the reconstruction filter's own derivative, trilinear's and Catmull-Rom's.
    for (core::Interpolation f : {lin, core::Interpolation::CatmullRom}) {
      AccuracyVariant d = ours(f, 1, "filter-derivative normals");
      d.technique.gradientFilter = core::GradientFilter::FilterDerivative;
      v.push_back(d);
    }
  }
  AccuracyVariant k = ours(lin, 1, "image / 2");
  k.coarsen = 2;
  v.push_back(k);
  // VTK's mappers at their sample distances (they interpolate linearly from the property). They
  // have no Levoy weighting (fixed-point's gradient opacity classifies another picture).
  if (m == core::RenderMode::Levoy) return v;
  auto vtk = [&](const std::string& id, double s) { return vtkVariant(id, m, s); };
  for (double s : steps) {
    if (m != core::RenderMode::Isosurface) v.push_back(vtk(mapper_id::kFixedPoint, s));
  }
  for (double s : quick ? std::vector<double>{1} : std::vector<double>{2, 1, 0.5}) v.push_back(vtk(mapper_id::kGpu, s));
  return v;
}

} // namespace voxlab
