#include "core/TransferTable.h"

#include <algorithm>
#include <cmath>

namespace voxlab::core {

TransferTable::TransferTable(double lo, double hi, std::vector<Rgba> entries)
    : lo_(lo), hi_(hi), entries_(std::move(entries)) {
  if (entries_.empty()) {
    entries_.push_back(Rgba{});
  }
  last_ = static_cast<float>(entries_.size() - 1);
  // Values are scaled by pre (a power of two: exact) before the offset, so that neither the
  // offset v - lo (ranges near +-3.4e38) nor the scale (ranges of denormals) overflows float.
  const double width = hi - lo;
  if (hi > lo && std::isfinite(width)) {
    if (width > 1e37) pre_ = 0x1p-32f;
    else if (static_cast<double>(last_) / width > 1e37) pre_ = 0x1p+96f;
  }
  loF_ = static_cast<float>(lo * pre_);
  scale_ = hi > lo ? static_cast<float>(last_ / (width * pre_)) : 0.0f;
  countVisible();
}

void TransferTable::countVisible() {
  visibleBefore_.assign(entries_.size() + 1, 0);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    visibleBefore_[i + 1] = visibleBefore_[i] + (entries_[i].a > 0.0f ? 1u : 0u);
  }
}

bool TransferTable::anyOpacity(float vlo, float vhi) const {
  if (!(vlo <= vhi)) return entries_.front().a > 0.0f; // NaN-only brick
  const std::size_t i = entryIndex(vlo, false), e = entryIndex(vhi, true);
  return visibleBefore_[e + 1] > visibleBefore_[i];
}

std::size_t TransferTable::entryIndex(float v, bool up) const {
  float x = (v * pre_ - loF_) * scale_;
  x = std::clamp(x, 0.0f, last_);
  return static_cast<std::size_t>(up ? std::ceil(x) : std::floor(x));
}

TransferTable TransferTable::correctedForStep(double step, double unitDistance) const {
  TransferTable t = *this;
  const double exponent = unitDistance > 0.0 ? step / unitDistance : 1.0;
  for (Rgba& e : t.entries_) {
    const double a = std::clamp(static_cast<double>(e.a), 0.0, 1.0);
    e.a = a >= 1.0 ? 1.0f : static_cast<float>(1.0 - std::pow(1.0 - a, exponent));
  }
  t.countVisible();
  return t;
}

float TransferTable::maxOpacity(float vlo, float vhi) const {
  if (!(vlo <= vhi)) { // NaN-only brick
    return entries_.front().a;
  }
  float m = 0.0f;
  for (std::size_t i = entryIndex(vlo, false), e = entryIndex(vhi, true); i <= e; ++i) {
    m = std::max(m, entries_[i].a);
  }
  return m;
}

} // namespace voxlab::core
