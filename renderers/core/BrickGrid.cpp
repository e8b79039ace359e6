#include "core/BrickGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voxlab::core {

template <typename T, int B>
void BrickGrid::ranges(const VolumeView<T>& v, int& nbx, int& nby, int& nbz, std::vector<float>& los,
                       std::vector<float>& his) {
  auto bricks = [](int n) { return std::max(1, (n - 1 + B - 1) / B); };
  nbx = bricks(v.nx);
  nby = bricks(v.ny);
  nbz = bricks(v.nz);
  los.assign(static_cast<std::size_t>(nbx) * nby * nbz, std::numeric_limits<float>::infinity());
  his.assign(los.size(), -std::numeric_limits<float>::infinity());
  std::size_t b = 0;
  for (int k = 0; k < nbz; ++k) {
    const int z0 = k * B, z1 = std::min(v.nz - 1, z0 + B);
    for (int j = 0; j < nby; ++j) {
      const int y0 = j * B, y1 = std::min(v.ny - 1, y0 + B);
      for (int i = 0; i < nbx; ++i, ++b) {
        const int x0 = i * B, x1 = std::min(v.nx - 1, x0 + B);
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (int z = z0; z <= z1; ++z)
          for (int y = y0; y <= y1; ++y) {
            const T* row = v.data + v.offset(0, y, z);
            for (int x = x0; x <= x1; ++x) {
              const float s = static_cast<float>(row[x]);
              lo = s < lo ? s : lo; // NaN is ignored by both comparisons
              hi = s > hi ? s : hi;
            }
          }
        los[b] = lo;
        his[b] = hi;
      }
    }
  }
}

template <typename T> void BrickGrid::build(const VolumeView<T>& v) {
  ranges<T, kBrick>(v, bx_, by_, bz_, lo_, hi_);
  ranges<T, kFine>(v, fx_, fy_, fz_, fineLo_, fineHi_);
  buildMacro();
}

// Each macro block's range is that of its 4^3 bricks (bricks share their border voxels, so
// the union bounds every cell of the block).
void BrickGrid::buildMacro() {
  constexpr int r = kMacro / kBrick;
  mx_ = (bx_ + r - 1) / r;
  my_ = (by_ + r - 1) / r;
  mz_ = (bz_ + r - 1) / r;
  macroLo_.assign(static_cast<std::size_t>(mx_) * my_ * mz_, std::numeric_limits<float>::infinity());
  macroHi_.assign(macroLo_.size(), -std::numeric_limits<float>::infinity());
  for (int k = 0; k < bz_; ++k)
    for (int j = 0; j < by_; ++j)
      for (int i = 0; i < bx_; ++i) {
        const std::size_t b = index(i, j, k), m = (static_cast<std::size_t>(k / r) * my_ + j / r) * mx_ + i / r;
        macroLo_[m] = std::min(macroLo_[m], lo_[b]); // NaN-only bricks (inf, -inf) change nothing
        macroHi_[m] = std::max(macroHi_[m], hi_[b]);
      }
}

#define VOXLAB_MICRO(T) \
  template void BrickGrid::ranges<T, BrickGrid::kMicro>(const VolumeView<T>&, int&, int&, int&, std::vector<float>&, \
                                                        std::vector<float>&);
VOXLAB_MICRO(std::uint8_t)
VOXLAB_MICRO(std::int16_t)
VOXLAB_MICRO(std::uint16_t)
VOXLAB_MICRO(float)
#undef VOXLAB_MICRO

template void BrickGrid::build<std::uint8_t>(const VolumeView<std::uint8_t>&);
template void BrickGrid::build<std::int16_t>(const VolumeView<std::int16_t>&);
template void BrickGrid::build<std::uint16_t>(const VolumeView<std::uint16_t>&);
template void BrickGrid::build<float>(const VolumeView<float>&);

} // namespace voxlab::core
