#include "LevoyFit.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace voxlab {

LevoyTriangleFit fitLevoyTriangle(const GradientHistogram& h) {
  LevoyTriangleFit fit;
  const int nv = h.valueBins, ng = h.gradientBins;
  if (h.empty() || nv < 3 || ng < 1 || !(h.valueHi > h.valueLo)) return fit;
  std::vector<double> counts(static_cast<std::size_t>(nv), 0.0), gradientSum(counts.size(), 0.0);
  const double gradientBin = h.gradientMax / ng;
  double total = 0;
  for (int g = 0; g < ng; ++g) {
    for (int v = 0; v < nv; ++v) {
      const double c = h.at(v, g);
      counts[static_cast<std::size_t>(v)] += c;
      gradientSum[static_cast<std::size_t>(v)] += c * (g + 0.5) * gradientBin;
      total += c;
    }
  }
  if (!(total > 0)) return fit;
  // Local maxima of the box-filtered histogram, largest first.
  std::vector<double> smooth(counts.size(), 0.0);
  for (int v = 0; v < nv; ++v) {
    const int a = std::max(0, v - 1), b = std::min(nv - 1, v + 1);
    for (int u = a; u <= b; ++u) smooth[static_cast<std::size_t>(v)] += counts[static_cast<std::size_t>(u)];
    smooth[static_cast<std::size_t>(v)] /= (b - a + 1);
  }
  std::vector<std::pair<double, int>> peaks;
  for (int v = 0; v < nv; ++v) {
    const double s = smooth[static_cast<std::size_t>(v)];
    const bool left = v == 0 || s > smooth[static_cast<std::size_t>(v - 1)];
    const bool right = v == nv - 1 || s >= smooth[static_cast<std::size_t>(v + 1)];
    if (s > 0 && left && right) peaks.push_back({s, v});
  }
  std::sort(peaks.begin(), peaks.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  const int separation = std::max(2, static_cast<int>(std::ceil(kMinModeSeparation * nv)));
  int first = -1, second = -1;
  for (const auto& [s, v] : peaks) {
    if (first < 0) {
      first = v;
    } else if (std::abs(v - first) >= separation) {
      second = v;
      break;
    }
  }
  if (second < 0) return fit;
  const int lo = std::min(first, second), hi = std::max(first, second);
  const double width = (h.valueHi - h.valueLo) / nv;
  auto centre = [&](int v) { return h.valueLo + (v + 0.5) * width; };
  int best = -1;
  double bestMean = 0;
  for (int v = lo + 1; v < hi; ++v) {
    const double c = counts[static_cast<std::size_t>(v)];
    if (c < kMinBinShare * total) continue;
    const double mean = gradientSum[static_cast<std::size_t>(v)] / c;
    if (best < 0 || mean > bestMean) {
      best = v;
      bestMean = mean;
    }
  }
  fit.found = true;
  fit.modes[0] = centre(lo);
  fit.modes[1] = centre(hi);
  fit.apex = best >= 0 ? centre(best) : 0.5 * (fit.modes[0] + fit.modes[1]);
  const double step = fit.modes[1] - fit.modes[0];
  fit.radiusFraction = std::clamp(kRadiusShareOfStep * step / (h.valueHi - h.valueLo), 1e-3, 1.0);
  return fit;
}

} // namespace voxlab
