#pragma once
// What the integrators share: the ray's accumulated colour, the frame's and each side's
// prepared data (derived volumes, per-step tables, shading), the segment function type the
// ray caster picks once per side, and the gradient and shading steps every shaded mode takes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/BrickGrid.h"
#include "core/BrickedVolume.h"
#include "core/GradientVolume.h"
#include "core/PreIntegration.h"
#include "core/Ray.h"
#include "core/RenderParams.h"
#include "core/RenderPlan.h"
#include "core/Sampler.h"
#include "core/Shading.h"

namespace voxlab::core {

struct Accum {
  float r = 0, g = 0, b = 0, a = 0; // premultiplied
  void under(float cr, float cg, float cb, float ca) { // add a premultiplied colour behind
    const float w = 1.0f - a;
    r += w * cr;
    g += w * cg;
    b += w * cb;
    a += w * ca;
  }
};

struct FrameContext {
  const GradientVolume* gradients = nullptr;
  const BrickGrid* bricks = nullptr;
  Mat3 normalFromIndex;
  float normalFromIndexF[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}; // the same in float, for the sample loop
  void setNormalFromIndex(const Mat3& m) {
    normalFromIndex = m;
    for (int i = 0; i < 9; ++i) normalFromIndexF[i] = static_cast<float>(m.m[i]);
  }
  double step = 1.0;
  double unitDistance = 1.0;
  bool opacityCorrection = true;
  bool filterDerivative = false; // normals from the sampler's own derivative (GradientFilter)
  bool shadeAtVoxels = false;    // light the cell's corners and interpolate (RenderParams)
  float adaptiveStep = 0.0f;     // the opacity change that splits a step (RenderParams), 0: off
  // Towards the light: VTK's default light is a directional headlight, so one direction for
  // the frame, the camera axis reversed (the view direction is taken as the same, H = L).
  float toLight[3] = {0, 0, 1};
  Vec3 sliceCenter;     // world: the volume centre
  Vec3 sliceNormal;     // world: the view direction
  int dims[3] = {1, 1, 1};
};

struct SideContext {
  const SideParams* params = nullptr;
  TransferTable stepTable;           // opacity per sample step
  PreIntegrationTable preIntegrated; // composite with RenderParams::preIntegration
  std::vector<std::uint8_t> visible; // per brick: can this side see anything in it
  std::vector<std::uint8_t> fineVisible; // the same per 4^3-cell block of BrickGrid's fine level
  std::vector<std::uint8_t> macroVisible; // and per 32^3-cell block of its macro level
  // Levoy: per 4^3-cell block the largest half-width (value units) any sample in it can have,
  // so a lane farther from the apex value than its block's bound needs no gradient.
  std::vector<float> levoyFineHalf;
  // The front side's visibility per 2^3-cell block and its 8 cells (composite and Levoy on the
  // packet path; RayCaster::buildMicroLevel), and that level's blocks per axis.
  std::vector<std::uint16_t> microVisible;
  int microDims[3] = {0, 0, 0};
  // With microVisible: per 4^3-cell block and direction octant, the side of the empty cube ahead
  // (octantCubes over the blocks none of whose 2^3 blocks can be seen; an eighth of a byte a
  // voxel), so a packet leaving a surface jumps at once instead of by growing Chebyshev cubes.
  std::vector<std::uint8_t> octantCubes;
  std::uint64_t visibilityKey = 0;        // what the tables were built for
  bool everyFineVisible = false;          // no 4^3 block is empty: nothing to skip
  bool skip = false;
  // The opacity at which this side's rays stop: the plan's earlyTermination decides whether
  // there is one (otherwise above any opacity a ray can reach).
  float terminationAlpha = 2.0f;
  float maxGradient = 0.0f;
  std::vector<float> levoyStepAlpha; // opacity-per-unit -> opacity-per-step, 0..1 in kLevoyLut
  HeadlightShader shader;            // set up only when the side shades
  static constexpr int kLevoyLut = 1024;
  // stepTable for the SIMD kernels, an entry in two words: its opacity (a float's bits) and its
  // colour packed as three 10-bit channels (1/1023 steps stay below an 8-bit pixel's half
  // step), so one 64-bit gather reads both.
  std::vector<std::uint32_t> planeARgb;
};

// How a side's integrator takes its samples: one point per step, pre-integrated segments, or
// the adaptive step (RenderPlan's preIntegrated and adaptiveStep).
enum class SegmentRule { Point, PreIntegrated, Adaptive };
inline SegmentRule segmentRule(const SidePlan& s) {
  return s.preIntegrated ? SegmentRule::PreIntegrated : s.adaptiveStep ? SegmentRule::Adaptive : SegmentRule::Point;
}

using SegmentFn = void (*)(const void* sampler, const FrameContext&, const SideContext&,
                           const Ray&, double t0, double t1, Accum&);


namespace detail {

// Trilinearly interpolated gradients for every filter but nearest (the cubic filters too: the
// accuracy study varies the gradient estimator separately), or the sampler's own derivative.
template <class S>
[[gnu::always_inline]] inline Gradient gradientAt(const FrameContext& f, const S& s, const Cell& c) {
  if (f.filterDerivative) return s.derivative(c);
  return f.gradients->sampleCell(c);
}
template <typename T>
[[gnu::always_inline]] inline Gradient gradientAt(const FrameContext& f, const NearestSampler<T>&, const Cell& c) {
  return f.gradients->at(c.i, c.j, c.k); // no derivative: central differences at the voxel
}

template <class S, bool Shade>
[[gnu::always_inline]] inline Rgb shaded(const S& s, const FrameContext& f, const SideContext& sc,
                                         const Ray& ray, const Cell& cell, Rgb c) {
  if constexpr (Shade) {
    // The corners' light, trilinearly weighted (nearest has one voxel: its normal's light).
    if (!std::is_same_v<S, NearestSampler<typename S::Scalar>> && f.shadeAtVoxels) {
      const float* m = f.normalFromIndexF;
      float lit = 0.0f, added = 0.0f;
      Gradient corner[8];
      f.gradients->corners(cell, corner); // the same cell as trilinear sampling, apron included
      for (int k = 0; k < 8; ++k) {
        const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
        const float w = (dx ? cell.fx : 1.0f - cell.fx) * (dy ? cell.fy : 1.0f - cell.fy) * (dz ? cell.fz : 1.0f - cell.fz);
        if (w == 0.0f) continue;
        const Gradient& gi = corner[k];
        const float n[3] = {m[0] * gi.x + m[1] * gi.y + m[2] * gi.z, m[3] * gi.x + m[4] * gi.y + m[5] * gi.z,
                            m[6] * gi.x + m[7] * gi.y + m[8] * gi.z};
        float fk, sk;
        sc.shader.factors(n, f.toLight, fk, sk);
        lit += w * fk;
        added += w * sk;
      }
      (void)ray;
      return HeadlightShader::apply(c, lit, added);
    }
    const Gradient gi = gradientAt(f, s, cell);
    const float* m = f.normalFromIndexF;
    const float n[3] = {m[0] * gi.x + m[1] * gi.y + m[2] * gi.z, m[3] * gi.x + m[4] * gi.y + m[5] * gi.z,
                        m[6] * gi.x + m[7] * gi.y + m[8] * gi.z};
    (void)ray;
    return sc.shader.shade(n, f.toLight, c); // directional headlight along the camera axis
  } else {
    (void)s, (void)f, (void)sc, (void)ray, (void)cell;
    return c;
  }
}

template <class S> float worldGradient(const S& s, const FrameContext& f, const Cell& cell) {
  const Gradient gi = gradientAt(f, s, cell);
  const float* m = f.normalFromIndexF;
  const float x = m[0] * gi.x + m[1] * gi.y + m[2] * gi.z, y = m[3] * gi.x + m[4] * gi.y + m[5] * gi.z;
  const float z = m[6] * gi.x + m[7] * gi.y + m[8] * gi.z;
  return safeLength(x * x + y * y + z * z, x, y, z);
}

// Samplers whose cells the projections test against the fine block ranges first.
template <class S> struct IsBricked : std::false_type {};
template <typename T> struct IsBricked<BrickedSampler<T>> : std::true_type {};

} // namespace detail

} // namespace voxlab::core
