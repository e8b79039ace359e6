#pragma once
// A non-owning view of a scalar volume: x fastest, then y, then z, with 64-bit offsets so
// volumes past 2^31 voxels index correctly.
#include <cstddef>
#include <cstdint>

namespace voxlab::core {

enum class ScalarKind { UInt8, Int16, UInt16, Float32 };

template <typename T> struct VolumeView {
  const T* data = nullptr;
  int nx = 0, ny = 0, nz = 0;
  double spacing[3] = {1, 1, 1}; // world units per voxel step

  std::int64_t strideY() const { return nx; }
  std::int64_t strideZ() const { return static_cast<std::int64_t>(nx) * ny; }
  std::int64_t offset(int x, int y, int z) const {
    return static_cast<std::int64_t>(z) * strideZ() + static_cast<std::int64_t>(y) * nx + x;
  }
  T at(int x, int y, int z) const { return data[offset(x, y, z)]; }
  std::int64_t voxelCount() const { return strideZ() * nz; }
  bool valid() const { return data && nx > 0 && ny > 0 && nz > 0; }
};

} // namespace voxlab::core
