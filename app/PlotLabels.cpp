#include "PlotLabels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voxlab {

LabelBox markerBox(double x, double y, double r) { return {x - r, y - r, 2 * r, 2 * r}; }

namespace {

constexpr double kPi = 3.14159265358979323846;

// The box of size w x h whose edge nearest the point lies `d` away from it in direction `angle`
// (radians, y down): centred on the ray through its middle, pushed out by its half extent.
LabelBox around(double px, double py, double w, double h, double d, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  // How far the centre sits from the point so the box's near side is d away along the ray.
  const double reach = d + std::min(std::fabs(c) > 1e-9 ? 0.5 * w / std::fabs(c) : 1e300,
                                    std::fabs(s) > 1e-9 ? 0.5 * h / std::fabs(s) : 1e300);
  const double cx = px + c * reach, cy = py + s * reach;
  return {cx - 0.5 * w, cy - 0.5 * h, w, h};
}

LabelBox grown(const LabelBox& b, double g) { return {b.x - g, b.y - g, b.w + 2 * g, b.h + 2 * g}; }

bool hitsAny(const LabelBox& b, const std::vector<LabelBox>& boxes) {
  for (const LabelBox& o : boxes)
    if (b.intersects(o)) return true;
  return false;
}

} // namespace

std::vector<LabelPlacement> placeLabels(const std::vector<LabelRequest>& labels, const LabelBox& bounds,
                                        const std::vector<LabelBox>& obstacles, const std::vector<LabelBox>& avoid,
                                        const LabelLayoutOptions& o) {
  std::vector<LabelPlacement> out;
  std::vector<LabelBox> placed; // grown by the gap
  for (const LabelRequest& r : labels) {
    auto free = [&](const LabelBox& b, bool soft) {
      return b.inside(bounds) && !hitsAny(b, placed) && !hitsAny(b, obstacles) && (!soft || !hitsAny(b, avoid));
    };
    // Candidates nearest first: the 8 places around the marker, then rings of 16.
    std::vector<LabelBox> candidates;
    const double d0 = o.markerRadius + o.gap;
    // Upper right first, as a reader looks for a point's label; then right, lower right, the
    // left side, above and below.
    for (int k : {-1, 0, 1, -3, 4, 3, -2, 2}) candidates.push_back(around(r.x, r.y, r.w, r.h, d0, k * kPi / 4));
    const std::size_t nearCount = candidates.size();
    const double ringStep = std::max(4.0, std::min(r.w, r.h));
    for (int ring = 1; ring <= o.rings; ++ring)
      for (int k = 0; k < 16; ++k)
        candidates.push_back(around(r.x, r.y, r.w, r.h, d0 + ring * ringStep, (k + 0.5 * (ring % 2)) * kPi / 8));
    LabelPlacement p;
    bool found = false;
    for (bool soft : {true, false}) {
      for (std::size_t i = 0; i < candidates.size() && !found; ++i) {
        if (free(candidates[i], soft)) {
          p.box = candidates[i];
          p.leader = i >= nearCount;
          found = true;
        }
      }
      if (found) break;
    }
    if (!found) { // anywhere in the bounds, nearest to the point
      double best = std::numeric_limits<double>::infinity();
      for (double y = bounds.y; y + r.h <= bounds.y + bounds.h; y += 2)
        for (double x = bounds.x; x + r.w <= bounds.x + bounds.w; x += 2) {
          const LabelBox b{x, y, r.w, r.h};
          const double dx = x + 0.5 * r.w - r.x, dy = y + 0.5 * r.h - r.y, d = dx * dx + dy * dy;
          if (d < best && free(b, false)) {
            best = d;
            p.box = b;
            found = true;
          }
        }
      p.leader = found;
    }
    if (!found) { // the bounds are full: beside the point, clamped into the bounds
      p.box = candidates.front();
      p.box.x = std::max(bounds.x, std::min(p.box.x, bounds.x + bounds.w - p.box.w));
      p.box.y = std::max(bounds.y, std::min(p.box.y, bounds.y + bounds.h - p.box.h));
      p.overlaps = true;
    }
    placed.push_back(grown(p.box, o.gap));
    out.push_back(p);
  }
  return out;
}

} // namespace voxlab
