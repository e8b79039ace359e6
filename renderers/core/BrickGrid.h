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
  std::size_t bytes() const {
    return (lo_.size() + hi_.size() + fineLo_.size() + fineHi_.size() + macroLo_.size() + macroHi_.size()) * sizeof(float);
  }
  int bx() const { return bx_; }
  int by() const { return by_; }
  int bz() const { return bz_; }
  std::size_t count() const { return lo_.size(); }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * by_ + j) * bx_ + i;
  }
  float minimum(std::size_t b) const { return lo_[b]; }
  float maximum(std::size_t b) const { return hi_[b]; }
  // A finer level of kFine^3-cell blocks for the per-sample test of the projections: small
  // enough to hug the data, and (a few hundred KB for a CT) small enough to stay in cache.
  static constexpr int kFine = 4;
  std::size_t fineIndex(int ci, int cj, int ck) const { // of the block holding cell (ci, cj, ck)
    // Cells are never negative: unsigned division by the power of two is a plain shift.
    constexpr unsigned f = kFine;
    return (static_cast<std::size_t>(static_cast<unsigned>(ck) / f) * fy_ + static_cast<unsigned>(cj) / f) * fx_ +
           static_cast<unsigned>(ci) / f;
  }
  std::size_t fineCount() const { return fineLo_.size(); }
  const float* minima() const { return lo_.data(); }
  const float* maxima() const { return hi_.data(); }
  const float* fineMinima() const { return fineLo_.data(); }
  const float* fineMaxima() const { return fineHi_.data(); }
  // A coarser level of kMacro^3-cell blocks (4^3 bricks) for long jumps through empty space.
  static constexpr int kMacro = 32;
  std::size_t macroCount() const { return macroLo_.size(); }
  float macroMinimum(std::size_t b) const { return macroLo_[b]; }
  float macroMaximum(std::size_t b) const { return macroHi_[b]; }
  const float* macroMinima() const { return macroLo_.data(); }
  const float* macroMaxima() const { return macroHi_.data(); }
  int macroX() const { return mx_; }
  int macroZ() const { return mz_; }
  int fineZ() const { return fz_; }
  int macroY() const { return my_; }
  int fineX() const { return fx_; }
  int fineY() const { return fy_; }
  float fineMinimum(std::size_t b) const { return fineLo_[b]; }
  float fineMaximum(std::size_t b) const { return fineHi_[b]; }

  // Brick holding index-space position p along one axis.
  static int brickOf(double p, int bricks) {
    const int b = static_cast<int>(p * (1.0 / kBrick));
    return b < 0 ? 0 : (b >= bricks ? bricks - 1 : b);
  }

  // Value ranges of 2^3-cell blocks (3^3 voxels each), for the packet kernels' per-lane test;
  // computed on demand and not kept (as floats they would cost a byte a voxel).
  static constexpr int kMicro = 2;
  template <typename T>
  static void microRanges(const VolumeView<T>& v, int& nx, int& ny, int& nz, std::vector<float>& lo,
                          std::vector<float>& hi) {
    ranges<T, kMicro>(v, nx, ny, nz, lo, hi);
  }

private:
  template <typename T, int B>
  static void ranges(const VolumeView<T>& v, int& nx, int& ny, int& nz, std::vector<float>& lo,
                     std::vector<float>& hi);
  void buildMacro();
  std::vector<float> lo_, hi_, fineLo_, fineHi_, macroLo_, macroHi_;
  int bx_ = 0, by_ = 0, bz_ = 0, fx_ = 0, fy_ = 0, fz_ = 0, mx_ = 0, my_ = 0, mz_ = 0;
};

} // namespace voxlab::core
