#include "SideSettings.h"

#include <algorithm>
#include <cmath>

namespace voxlab {
namespace {
constexpr float kMinRadiusFraction = 1e-3f; // a zero-width triangle would select nothing

bool sameFloat(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }
} // namespace

bool CutPlaneSettings::setNormal(double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  if (!(len > 0.0) || !std::isfinite(len)) return false;
  constexpr double kUnitTolerance = 1e-12; // a saved unit normal reads back bit for bit
  const double scale = std::fabs(len - 1.0) < kUnitTolerance ? 1.0 : len;
  normal[0] = x / scale;
  normal[1] = y / scale;
  normal[2] = z / scale;
  return true;
}

bool CutPlaneSettings::operator==(const CutPlaneSettings& o) const {
  return enabled == o.enabled && offset == o.offset && std::equal(normal, normal + 3, o.normal);
}

bool CropBox::fits(const double volume[6]) const {
  for (int a = 0; a < 3; ++a) {
    const double lo = volume[2 * a], hi = volume[2 * a + 1];
    // A box saved from this volume reads back within a rounding error of its bounds.
    const double slack = 1e-6 * std::max({1.0, std::fabs(lo), std::fabs(hi)});
    // Empty along an axis only where the volume is (a single slice).
    if (!(bounds[2 * a] < bounds[2 * a + 1]) && !(bounds[2 * a] == bounds[2 * a + 1] && lo == hi)) return false;
    if (bounds[2 * a] < lo - slack || bounds[2 * a + 1] > hi + slack) return false;
  }
  return true;
}

void CropBox::reset(const double volume[6]) { std::copy(volume, volume + 6, bounds); }

bool CropBox::operator==(const CropBox& o) const {
  return enabled == o.enabled && std::equal(bounds, bounds + 6, o.bounds);
}

void setLevoyApex(SideLook& look, double value, double lo, double hi) {
  look.levoyBase = static_cast<float>(std::clamp(value, std::min(lo, hi), std::max(lo, hi)));
}

void setLevoyRadius(SideLook& look, double fraction) {
  look.levoyRadiusFraction = std::clamp(static_cast<float>(fraction), kMinRadiusFraction, 1.0f);
}

void setLevoyColor(SideLook& look, const Rgb& color, double opacity) {
  look.levoyColor = Rgb{std::clamp(color[0], 0.0f, 1.0f), std::clamp(color[1], 0.0f, 1.0f),
                        std::clamp(color[2], 0.0f, 1.0f)};
  look.levoyOpacity = std::clamp(static_cast<float>(opacity), 0.0f, 1.0f);
}

bool operator==(const SideLook& a, const SideLook& b) {
  return sameFloat(a.isoValue, b.isoValue) && a.isoColor == b.isoColor && sameFloat(a.levoyBase, b.levoyBase) &&
         a.levoyRadiusFraction == b.levoyRadiusFraction && a.levoyColor == b.levoyColor &&
         a.levoyOpacity == b.levoyOpacity;
}

bool operator==(const SideSettings& a, const SideSettings& b) {
  return a.mapper == b.mapper && a.mode == b.mode && a.shading == b.shading &&
         a.linearInterpolation == b.linearInterpolation && a.stepVoxels == b.stepVoxels &&
         a.interactive == b.interactive && a.interactiveImageFactor == b.interactiveImageFactor &&
         a.interactiveStepFactor == b.interactiveStepFactor && a.threads == b.threads && a.front == b.front &&
         a.backMode == b.backMode && a.back == b.back && a.frontTransfer == b.frontTransfer &&
         a.backTransfer == b.backTransfer;
}

} // namespace voxlab
