#include "core/BrickGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voxlab::core {

template <typename T> void BrickGrid::build(const VolumeView<T>& v) {
  auto bricks = [](int n) { return std::max(1, (n - 1 + kBrick - 1) / kBrick); };
  bx_ = bricks(v.nx);
  by_ = bricks(v.ny);
  bz_ = bricks(v.nz);
  lo_.assign(static_cast<std::size_t>(bx_) * by_ * bz_, std::numeric_limits<float>::infinity());
  hi_.assign(lo_.size(), -std::numeric_limits<float>::infinity());
  for (int k = 0; k < bz_; ++k) {
    const int z0 = k * kBrick, z1 = std::min(v.nz - 1, z0 + kBrick);
    for (int j = 0; j < by_; ++j) {
      const int y0 = j * kBrick, y1 = std::min(v.ny - 1, y0 + kBrick);
      for (int i = 0; i < bx_; ++i) {
        const int x0 = i * kBrick, x1 = std::min(v.nx - 1, x0 + kBrick);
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
        lo_[index(i, j, k)] = lo;
        hi_[index(i, j, k)] = hi;
      }
    }
  }
}

template void BrickGrid::build<std::uint8_t>(const VolumeView<std::uint8_t>&);
template void BrickGrid::build<std::int16_t>(const VolumeView<std::int16_t>&);
template void BrickGrid::build<std::uint16_t>(const VolumeView<std::uint16_t>&);
template void BrickGrid::build<float>(const VolumeView<float>&);

} // namespace voxlab::core
