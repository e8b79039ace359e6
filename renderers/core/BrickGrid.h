#pragma once
// Minimum and maximum value per brick of kBrick^3 cells, for empty-space skipping. Bricks share
// their border voxels, so every trilinear cell lies inside exactly one brick and its values are
// bounded by that brick's range.
#include <cstdint>
#include <vector>

#include "core/Volume.h"

namespace voxlab::core {

class BrickGrid {
public:
  static constexpr int kBrick = 8; // cells per brick edge (4 measured slower here: more spans and brick steps)

  template <typename T> void build(const VolumeView<T>& v);

  bool empty() const { return lo_.empty(); }
  int bx() const { return bx_; }
  int by() const { return by_; }
  int bz() const { return bz_; }
  std::size_t count() const { return lo_.size(); }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * by_ + j) * bx_ + i;
  }
  float minimum(std::size_t b) const { return lo_[b]; }
  float maximum(std::size_t b) const { return hi_[b]; }
  // Brick holding index-space position p along one axis.
  static int brickOf(double p, int bricks) {
    const int b = static_cast<int>(p * (1.0 / kBrick));
    return b < 0 ? 0 : (b >= bricks ? bricks - 1 : b);
  }

private:
  std::vector<float> lo_, hi_;
  int bx_ = 0, by_ = 0, bz_ = 0;
};

} // namespace voxlab::core
