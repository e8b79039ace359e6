#pragma once
// A 1D transfer function sampled into a table over [lo, hi]: colour and opacity per entry.
// Opacities are per `unitDistance` of world length (VTK's scalar opacity unit distance); the
// table for a frame is corrected once for that frame's step, so the sample loop does one lookup
// and no pow().
#include <cstddef>
#include <cstdint>
#include <vector>

namespace voxlab::core {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 0;
};

class TransferTable {
public:
  TransferTable() = default;
  // `entries` holds the function sampled at n equally spaced values from lo to hi inclusive.
  TransferTable(double lo, double hi, std::vector<Rgba> entries);

  // Nearest entry; values below lo / above hi clamp to the ends; NaN maps to the first entry.
  const Rgba& lookup(float v) const {
    float x = (v * pre_ - loF_) * scale_; // all float: no conversion on the sample path
    x = x > 0.0f ? x : 0.0f;
    x = x < last_ ? x : last_;
    return entries_[static_cast<std::size_t>(x + 0.5f)];
  }

  // Copy with each opacity a turned into the opacity of a step of length `step`:
  // 1 - (1 - a)^(step / unitDistance). a == 1 stays 1, a == 0 stays 0.
  TransferTable correctedForStep(double step, double unitDistance) const;

  // Largest opacity over the entries covering [vlo, vhi]: used to decide whether a brick of
  // the volume can contribute at all.
  float maxOpacity(float vlo, float vhi) const;
  // Whether any entry covering [vlo, vhi] has opacity > 0: the same answer as
  // maxOpacity(vlo, vhi) > 0 in constant time (prefix counts), for the per-frame brick tests.
  bool anyOpacity(float vlo, float vhi) const;

  bool empty() const { return entries_.empty(); }
  // lookup()'s arithmetic, for the SIMD kernels: index = clamp((v pre - lo) * scale, 0, last) + 0.5.
  // pre is 1 unless the range is too wide or too narrow for float (then a power of two that
  // brings it back, and lo is the range's low end times it).
  float lookupPre() const { return pre_; }
  float lookupLo() const { return loF_; }
  float lookupScale() const { return scale_; }
  float lookupLast() const { return last_; }
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  std::size_t size() const { return entries_.size(); }
  const std::vector<Rgba>& entries() const { return entries_; }

private:
  void countVisible();
  std::size_t entryIndex(float v, bool up) const;
  double lo_ = 0, hi_ = 1;
  float loF_ = 0;
  float scale_ = 0, last_ = 0, pre_ = 1;
  std::vector<Rgba> entries_{Rgba{}};
  std::vector<std::uint32_t> visibleBefore_{0, 0}; // entries with opacity > 0 before index i
};

} // namespace voxlab::core
