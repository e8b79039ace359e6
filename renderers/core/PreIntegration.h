#pragma once
// Pre-integrated transfer functions (Engel, Kraus & Ertl 2001), issue 12 item 3: the colour and
// opacity of a whole ray segment between two samples whose value runs linearly from the front
// sample's to the back sample's, looked up in a 2D table instead of classifying one point per
// step. Thin features between samples (a sharp peak of the transfer function that the values
// sweep through) are then integrated instead of missed. Composite mode, scalar path.
#include <cstdint>
#include <vector>

#include "core/TransferTable.h"

namespace voxlab::core {

class PreIntegrationTable {
public:
  static constexpr int kSize = 256; // entries per axis (front value x back value)

  // The table for segments `length` world units long over `t` (opacities per `unitDistance`;
  // without opacity correction a segment takes the table's opacity whatever its length, as
  // the 1D path does). Each entry integrates front to back over 1 + 2 |i - j| sub-steps, two
  // per table bin the segment's values cross, each with its own Beer-Lambert opacity.
  // Rebuilt only when the table, the length or the correction changed; returns whether it was.
  bool build(const TransferTable& t, double length, double unitDistance, bool opacityCorrection);
  // Premultiplied colour and opacity of a segment from `front` to `back` (bilinear in the
  // table; values clamp to the table's range).
  Rgba lookup(float front, float back) const {
    const float x = clampIndex((front - lo_) * scale_), y = clampIndex((back - lo_) * scale_);
    const int i = static_cast<int>(x), j = static_cast<int>(y);
    const int i1 = i + (i < kSize - 1), j1 = j + (j < kSize - 1);
    const float fx = x - static_cast<float>(i), fy = y - static_cast<float>(j);
    const Rgba& a = at(i, j);
    const Rgba& b = at(i1, j);
    const Rgba& c = at(i, j1);
    const Rgba& d = at(i1, j1);
    auto l = [](float p, float q, float t) { return p + t * (q - p); };
    return {l(l(a.r, b.r, fx), l(c.r, d.r, fx), fy), l(l(a.g, b.g, fx), l(c.g, d.g, fx), fy),
            l(l(a.b, b.b, fx), l(c.b, d.b, fx), fy), l(l(a.a, b.a, fx), l(c.a, d.a, fx), fy)};
  }
  const Rgba& at(int front, int back) const { return e_[static_cast<std::size_t>(back) * kSize + front]; }
  bool empty() const { return e_.empty(); }
  double lastBuildMs() const { return buildMs_; } // of the last build that ran
  int builds() const { return builds_; }
  double value(int i) const { return lo_ + (hi_ - lo_) * i / (kSize - 1); } // entry i's value

private:
  static float clampIndex(float x) { return x > 0.0f ? (x < kSize - 1.0f ? x : kSize - 1.0f) : 0.0f; }
  std::vector<Rgba> e_;
  double lo_ = 0, hi_ = 1;
  float scale_ = 0;
  std::uint64_t key_ = 0;
  double buildMs_ = 0;
  int builds_ = 0;
};

} // namespace voxlab::core
