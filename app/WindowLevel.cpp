#include "WindowLevel.h"

#include "VolumeInfo.h"

#include <algorithm>
#include <cmath>

namespace voxlab {

bool isCtLike(const VolumeInfo& info) {
  return info.range[0] < kCtAirBelow && (info.scalarType == "short" || info.modality == "CT");
}

const std::vector<NamedWindow>& ctWindows() {
  static const std::vector<NamedWindow> windows{
      {"soft-tissue", "Soft tissue", {400, 40}},
      {"bone", "Bone", {1800, 400}},
      {"lung", "Lung", {1500, -600}},
      {"brain", "Brain", {80, 40}},
  };
  return windows;
}

double histogramPercentile(const VolumeInfo& info, double fraction, std::size_t firstBin) {
  const auto& h = info.histogram;
  double total = 0;
  for (std::size_t b = firstBin; b < h.counts.size(); ++b) total += static_cast<double>(h.counts[b]);
  if (total <= 0) return fraction < 0.5 ? info.range[0] : info.range[1];
  const double target = std::clamp(fraction, 0.0, 1.0) * total;
  double below = 0;
  for (std::size_t b = firstBin; b < h.counts.size(); ++b) {
    const double c = static_cast<double>(h.counts[b]);
    if (c > 0 && below + c >= target) {
      const double within = (target - below) / c;
      return h.minValue + (static_cast<double>(b) + within) * h.binWidth();
    }
    below += c;
  }
  return h.maxValue;
}

WindowLevel clampWindow(const WindowLevel& w, double lo, double hi) {
  double range = hi - lo;
  if (!(range > 0) || !std::isfinite(range)) range = 1.0;
  WindowLevel c = w;
  if (!std::isfinite(c.width)) c.width = range;
  if (!std::isfinite(c.level)) c.level = lo + 0.5 * range;
  c.width = std::clamp(c.width, kMinWidthShare * range, 2.0 * range);
  c.level = std::clamp(c.level, lo - 0.5 * range, lo + 1.5 * range);
  return c;
}

WindowLevel defaultWindow(const VolumeInfo& info) {
  const double lo = info.range[0], hi = info.range[1];
  if (info.hasWindow && info.windowWidth > 0) return clampWindow({info.windowWidth, info.windowLevel}, lo, hi);
  if (isCtLike(info)) return clampWindow(ctWindows().front().window, lo, hi);
  const double p0 = histogramPercentile(info, kLowPercentile), p1 = histogramPercentile(info, kHighPercentile);
  if (p1 > p0) return clampWindow({p1 - p0, 0.5 * (p0 + p1)}, lo, hi);
  return clampWindow({hi - lo, 0.5 * (lo + hi)}, lo, hi);
}

std::size_t firstForegroundBin(const VolumeInfo& info) {
  const auto& h = info.histogram;
  const double width = h.binWidth();
  if (h.counts.empty() || !(width > 0)) return 0;
  if (isCtLike(info)) { // the first bin whose centre is not air
    const double fromAir = (kCtAirBelow - h.minValue) / width - 0.5;
    return static_cast<std::size_t>(std::clamp(std::ceil(fromAir), 0.0, static_cast<double>(h.counts.size() - 1)));
  }
  double total = 0;
  for (auto c : h.counts) total += static_cast<double>(c);
  return total > 0 && static_cast<double>(h.counts.front()) > kBackgroundShare * total ? 1 : 0;
}

WindowLevel projectionWindow(const VolumeInfo& info) {
  const double lo = info.range[0], hi = info.range[1];
  if (info.hasWindow && info.windowWidth > 0) return clampWindow({info.windowWidth, info.windowLevel}, lo, hi);
  const std::size_t first = firstForegroundBin(info);
  const double p0 = histogramPercentile(info, kProjectionLowPercentile, first);
  const double p1 = histogramPercentile(info, kProjectionHighPercentile, first);
  if (p1 > p0) return clampWindow({p1 - p0, 0.5 * (p0 + p1)}, lo, hi);
  return clampWindow({hi - lo, 0.5 * (lo + hi)}, lo, hi);
}

WindowLevel dragWindow(const WindowLevel& start, double dx, double dyUp, double lo, double hi) {
  double range = hi - lo;
  if (!(range > 0) || !std::isfinite(range)) range = 1.0;
  const double perPixel = range / kDragPixelsPerRange;
  return clampWindow({start.width + dx * perPixel, start.level + dyUp * perPixel}, lo, hi);
}

} // namespace voxlab
