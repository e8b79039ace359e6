#pragma once
// Where a segment [t0, t1] of a ray is sampled, written once for the scalar integrators, the
// packet kernels' set-up and the tests: compositing takes midpoints of whole steps, the
// projections and the iso search take the step boundaries; both then take one more sample for
// what is left past the last whole step, when anything is left (the tail rule below).
#include <algorithm>
#include <cmath>

namespace voxlab::core::detail {

// Number of whole steps in [t0, t1] (at least 0).
inline long long stepsIn(double t0, double t1, double dt) {
  const double n = std::floor((t1 - t0) / dt);
  return n > 0 ? static_cast<long long>(n) : 0;
}

// The tail rule: a remainder shorter than a billionth of a step is rounding, not a sample.
inline bool leavesRemainder(double rest, double step) { return rest > 1e-9 * step; }

// Midpoint-rule sample positions over [t0, t1]: sample k < n stands for the full step
// [t0 + k dt, t0 + (k+1) dt]; when a remainder is left, sample n sits in its middle.
// With a sample offset other than 0.5 (jitter) sample k < n sits at t0 + (k + offset) dt.
struct MidpointGrid {
  double t0, dt, rest, offset;
  long long n;
  bool tail;
  MidpointGrid(double a, double b, double step, double sampleOffset = 0.5)
      : t0(a), dt(step), rest(0), offset(sampleOffset), n(stepsIn(a, b, step)), tail(false) {
    rest = (b - a) - static_cast<double>(n) * step;
    tail = leavesRemainder(rest, step);
  }
  long long count() const { return tail ? n + 1 : n; }
  double at(long long k) const {
    return k < n ? t0 + (static_cast<double>(k) + offset) * dt : t0 + static_cast<double>(n) * dt + 0.5 * rest;
  }
  double tailStart() const { return t0 + static_cast<double>(n) * dt; } // where the remainder begins
  long long firstAtOrAfter(double t) const { // smallest k with at(k) >= t
    long long k = static_cast<long long>(std::ceil((t - t0) / dt - offset));
    k = std::clamp(k, 0LL, count());
    while (k > 0 && at(k - 1) >= t) --k;
    while (k < count() && at(k) < t) ++k;
    return k;
  }
};

// Step-boundary sample positions over [t0, t1]: t0 + k dt for k = 0..n, and t1 itself when a
// remainder is left.
struct EndpointGrid {
  double t0, t1, dt;
  long long n;
  bool tail;
  EndpointGrid(double a, double b, double step)
      : t0(a), t1(b), dt(step), n(stepsIn(a, b, step)),
        tail(leavesRemainder(b - (a + static_cast<double>(n) * step), step)) {}
  long long last() const { return tail ? n + 1 : n; } // index of the last sample
  double at(long long k) const { return k <= n ? t0 + static_cast<double>(k) * dt : t1; }
};

} // namespace voxlab::core::detail
