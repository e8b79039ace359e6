#pragma once
// Compositing with an adaptive step (issue 12 item 3, RenderParams::adaptiveStep): the midpoint
// grid of the fixed step, but a sample whose opacity differs from a neighbour's by more than the
// threshold stands for its step through up to kMaxSplit evenly spaced sub-samples, each with the
// opacity of its shorter length. So the step is finer only where the classified opacity changes
// fast (a boundary the transfer function makes sharp), and the samples elsewhere are the fixed
// step's. Scalar path, no empty-space skipping (a split reads between the grid's samples).
#include "core/SampleGrid.h"
#include "core/integrators/CompositeMarch.h"
#include "core/integrators/FrameContext.h"

#include <algorithm>
#include <cmath>

namespace voxlab::core {

template <class S, bool Shade>
void adaptiveCompositeSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray, double t0,
                              double t1, Accum& acc) {
  constexpr int kMaxSplit = 8;
  const S& s = *static_cast<const S*>(sp);
  const SideParams& side = *sc.params;
  const detail::MidpointGrid grid(t0, t1, f.step, ray.sampleOffset);
  const long long count = grid.count();
  if (count <= 0) return;
  const float threshold = f.adaptiveStep;
  const double unit = f.unitDistance > 0.0 ? f.unitDistance : 1.0;
  auto valueAt = [&](double t, Cell& cell) {
    const Vec3 p = ray.at(t);
    cell = s.locate(p.x, p.y, p.z);
    return s.value(cell);
  };
  // Per-step opacity of a value (the table's, corrected for the fixed step): the measure of change.
  auto stepAlpha = [&](float v) { return std::isnan(v) ? 0.0f : sc.stepTable.lookup(v).a; };
  // One sample composited for an interval `length` long: a whole step takes the step table's
  // opacity (as compositeSegment does), anything shorter its own length's.
  auto add = [&](float v, const Cell& cell, double length) {
    if (std::isnan(v)) return true; // NaN voxels are transparent
    const bool whole = length == grid.dt;
    const Rgba& e = whole ? sc.stepTable.lookup(v) : side.transfer.lookup(v);
    const float alpha = whole ? e.a : intervalOpacity(e.a, length / unit);
    if (!(alpha > 0.0f)) return true;
    Rgb c{e.r, e.g, e.b};
    c = detail::shaded<S, Shade>(s, f, sc, ray, cell, c);
    acc.under(c.r * alpha, c.g * alpha, c.b * alpha, alpha);
    return acc.a < sc.terminationAlpha;
  };
  Cell cell, nextCell;
  float v = valueAt(grid.at(0), cell);
  float a = stepAlpha(v), previousAlpha = a;
  for (long long k = 0; k < count; ++k) {
    const bool last = k == count - 1;
    float next = 0.0f, nextAlpha = a;
    if (!last) {
      next = valueAt(grid.at(k + 1), nextCell);
      nextAlpha = stepAlpha(next);
    }
    const bool tail = k == grid.n; // the shorter last interval keeps one sample
    const double length = tail ? grid.rest : grid.dt;
    const float change = std::max(std::fabs(nextAlpha - a), std::fabs(a - previousAlpha));
    const float ratio = threshold > 0.0f ? change / threshold : 0.0f;
    const int split = tail || !(ratio > 1.0f) ? 1 : !(ratio < kMaxSplit) ? kMaxSplit : static_cast<int>(std::ceil(ratio));
    if (split == 1) {
      if (!add(v, cell, length)) return;
    } else {
      const double begin = grid.at(k) - grid.offset * grid.dt; // the step this sample stands for
      for (int j = 0; j < split; ++j) {
        Cell sub;
        const float w = valueAt(begin + (j + 0.5) * grid.dt / split, sub);
        if (!add(w, sub, grid.dt / split)) return;
      }
    }
    previousAlpha = a;
    v = next;
    a = nextAlpha;
    cell = nextCell;
  }
}

} // namespace voxlab::core
