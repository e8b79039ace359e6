#include "NiceTicks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace voxlab {

double niceStepAtLeast(double minStep) {
  if (!(minStep > 0.0) || !std::isfinite(minStep)) return 0.0;
  double power = std::pow(10.0, std::floor(std::log10(minStep)));
  // log10 may land a hair off a power of ten: step back or forward so 1 <= minStep / power < 10.
  while (power > minStep * (1.0 + 1e-12)) power /= 10.0;
  while (power * 10.0 <= minStep * (1.0 - 1e-12)) power *= 10.0;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= minStep * (1.0 - 1e-12)) return m * power;
  }
  return 10.0 * power;
}

std::vector<double> ticksOfStep(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(step) || hi < lo) return out;
  const double tolerance = 1e-9;
  const double first = std::ceil(lo / step - tolerance);
  const double last = std::floor(hi / step + tolerance);
  if (last - first + 1 > kMaxTicks) return out;
  for (double k = first; k <= last; k += 1.0) {
    const double v = k * step;
    out.push_back(std::abs(v) < tolerance * step ? 0.0 : v); // no -0 and no 1e-17 for zero
  }
  return out;
}

std::string tickLabel(double value, double step) {
  int decimals = 0;
  if (step > 0.0 && std::isfinite(step)) {
    // Enough decimals that the step shows: 0.25 needs 2, 0.2 needs 1, 5 needs 0.
    while (decimals < 12) {
      const double scaled = step * std::pow(10.0, decimals);
      if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
      ++decimals;
    }
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  // "-0", "-0.0": zero has no sign.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::vector<Tick> fitTicks(double lo, double hi, double length, const std::function<double(const std::string&)>& labelWidth,
                           double gap) {
  std::vector<Tick> out;
  if (!(length > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || !labelWidth) return out;
  const double perPixel = (hi - lo) / length;
  // Start with ticks at least 2 px apart and coarsen until the labels fit.
  double step = niceStepAtLeast(2.0 * perPixel);
  for (int attempt = 0; attempt < 64 && step > 0.0; ++attempt, step = niceStepAtLeast(step * 1.5)) {
    const std::vector<double> values = ticksOfStep(lo, hi, step);
    if (values.empty()) {
      if (step > hi - lo) break; // coarser steps hold no tick either
      continue;
    }
    std::vector<Tick> ticks;
    bool fits = true;
    for (double v : values) {
      Tick t{v, tickLabel(v, step), (v - lo) / perPixel, 0.0};
      const double w = labelWidth(t.label);
      if (w > length) {
        fits = false;
        break;
      }
      t.labelStart = std::clamp(t.position - 0.5 * w, 0.0, length - w);
      // The previous label ends at its start plus its width; this one must begin `gap` later.
      if (!ticks.empty() && t.labelStart < ticks.back().labelStart + labelWidth(ticks.back().label) + gap) {
        fits = false;
        break;
      }
      ticks.push_back(std::move(t));
    }
    if (fits) return ticks;
  }
  return out;
}

} // namespace voxlab
