#include "core/LevoyIntegral.h"

#include <algorithm>
#include <cmath>

namespace voxlab::core {

namespace {
// Below this segment width (in half-widths) the mean is tau at the midpoint: the difference of
// cumulatives would lose every digit there.
constexpr double kNarrow = 1e-6;

double clampApex(double a) { return std::clamp(a, 0.0, 1.0); }

double h(double t, double a) { // H(t) above, with its limits at A -> 0 and A t -> 1
  if (a < 1e-12) return 0.0;
  const double u = 1.0 - a * t;
  const double ulnu = u > 0.0 ? u * std::log(u) : 0.0;
  return ulnu / a + t;
}

double tau(double x, double a) {
  const double t = 1.0 - std::fabs(x);
  if (!(t > 0.0)) return 0.0;
  const double u = 1.0 - a * t;
  return u > 0.0 ? -std::log(u) : HUGE_VAL;
}
} // namespace

double LevoyIntegral::cumulative(double x, double apex) {
  const double a = clampApex(apex);
  if (x <= -1.0) return 0.0;
  if (x <= 0.0) return h(1.0 + x, a);
  const double whole = h(1.0, a);
  if (x >= 1.0) return 2.0 * whole;
  return 2.0 * whole - h(1.0 - x, a);
}

double LevoyIntegral::meanExtinction(double xFront, double xBack, double apex) {
  const double a = clampApex(apex);
  if (std::fabs(xBack - xFront) < kNarrow) return tau(0.5 * (xFront + xBack), a);
  return (cumulative(xBack, a) - cumulative(xFront, a)) / (xBack - xFront);
}

float LevoyIntegral::segmentOpacity(float front, float back, float base, float halfWidth, float apex, double exponent) {
  if (!(halfWidth > 0.0f) || !(apex > 0.0f)) return 0.0f;
  // In half-widths, clamped to +-2 (outside +-1 the integrand is 0, so the mean is unchanged
  // once both ends are clamped consistently; clamping keeps huge values finite).
  auto x = [&](float v) {
    const double d = (static_cast<double>(v) - base) / halfWidth;
    return std::clamp(d, -2.0, 2.0);
  };
  const double xf = x(front), xb = x(back);
  double mean = meanExtinction(xf, xb, apex);
  if (std::fabs(xb - xf) >= kNarrow) {
    // Clamping shortened the segment in x: the mean must stay over the true width.
    const double trueWidth = std::fabs((static_cast<double>(back) - front) / halfWidth);
    if (trueWidth > std::fabs(xb - xf)) mean *= std::fabs(xb - xf) / trueWidth;
  }
  if (!std::isfinite(mean)) return 1.0f;
  return static_cast<float>(1.0 - std::exp(-mean * exponent));
}

} // namespace voxlab::core
