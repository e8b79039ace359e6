#pragma once
// Front-to-back compositing along the midpoint grid (the scalar integrators): the march that
// the 1D transfer function and Levoy's weighting share, and the shorter last interval's opacity.
#include "core/BrickWalk.h"
#include "core/SampleGrid.h"
#include "core/integrators/FrameContext.h"

namespace voxlab::core {

// Front-to-back compositing along the midpoint grid of [t0, t1], shared by the 1D transfer
// function and Levoy's weighting: classify(v, cell, last, colour, alpha) gives a sample's
// colour and its opacity for its interval (the shorter last one included) and returns false
// when it contributes nothing. Invisible bricks are stepped over; the samples taken are the
// same as without skipping, so is the image.
template <class S, bool Shade, class Classify>
[[gnu::always_inline]] inline void compositeMarch(const S& s, const FrameContext& f, const SideContext& sc,
                                                  const Ray& ray, const detail::MidpointGrid& grid,
                                                  double t0, double t1, Accum& acc, Classify&& classify) {
  const std::uint8_t* fineVisible = sc.skip && !sc.fineVisible.empty() ? sc.fineVisible.data() : nullptr;
  // Sample k < n sits at o + k d: float is plenty (1e-5 voxel at 500 voxels) and saves the
  // conversions; the shorter last interval's sample is placed in double.
  const Vec3 o = ray.at(grid.at(0)), d = ray.direction * grid.dt;
  const float ox = static_cast<float>(o.x), oy = static_cast<float>(o.y), oz = static_cast<float>(o.z);
  const float dx = static_cast<float>(d.x), dy = static_cast<float>(d.y), dz = static_cast<float>(d.z);
  auto march = [&](long long kb, long long ke) __attribute__((always_inline)) {
    for (long long k = kb; k < ke; ++k) {
      Cell cell;
      if (k < grid.n) {
        const float kf = static_cast<float>(k);
        cell = s.locate(ox + kf * dx, oy + kf * dy, oz + kf * dz);
      } else {
        const Vec3 p = ray.at(grid.at(k));
        cell = s.locate(p.x, p.y, p.z);
      }
      if constexpr (detail::IsBricked<S>::value) { // a cell in an invisible 4^3 block adds nothing
        if (fineVisible && !fineVisible[f.bricks->fineIndex(cell.i, cell.j, cell.k)]) continue;
      }
      const float v = s.value(cell);
      if constexpr (S::kMayBeNaN) {
        if (std::isnan(v)) continue; // NaN voxels are transparent
      }
      Rgb c;
      float alpha = 0.0f;
      if (!classify(v, cell, k == grid.n, c, alpha)) continue; // shading only where it counts
      c = detail::shaded<S, Shade>(s, f, sc, ray, cell, c);
      acc.under(c.r * alpha, c.g * alpha, c.b * alpha, alpha);
      if (acc.a >= sc.terminationAlpha) return false;
    }
    return true;
  };
  if (!sc.skip) {
    march(0, grid.count());
    return;
  }
  detail::walkBricks(*f.bricks, ray, t0, t1, [&](std::size_t b, double ta, double tb) {
    return !sc.visible[b] || march(grid.firstAtOrAfter(ta), grid.firstAtOrAfter(tb));
  });
}

// Opacity of a shorter last interval: per-unit opacity a over `exponent` = length / unit.
inline float intervalOpacity(float a, double exponent) {
  return static_cast<float>(1.0 - std::pow(1.0 - std::min(1.0f, a), exponent));
}

} // namespace voxlab::core
