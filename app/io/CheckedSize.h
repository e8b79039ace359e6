#pragma once
// Checked arithmetic for volume sizes. Every product of dimensions, components and bytes per
// value in VoxLab goes through these, so that a hostile header (shape 308761441 x 858001 x 69632
// multiplies to 4096 in 64 bits) can never wrap into a small, plausible size.
#include <cstdint>
#include <initializer_list>
#include <string>

namespace voxlab {

// The largest voxel count any VoxLab volume may have: vtkIdType indexes must not overflow either.
constexpr std::uint64_t kMaxVoxelCount = std::uint64_t(1) << 40;

struct VolumeSize {
  bool ok = false;
  std::uint64_t voxels = 0; // product of the dimensions
  std::uint64_t bytes = 0;  // voxels x components x bytes per value
  std::string error;        // why not ok: "dimension 2 is -64 (sizes must be positive)"
};

// Multiplies a by b into out; false when the product does not fit in 64 bits.
inline bool checkedMul(std::uint64_t a, std::uint64_t b, std::uint64_t& out) {
  return !__builtin_mul_overflow(a, b, &out);
}

// Voxel and byte counts of a volume: every dimension must be positive, the product must not
// overflow and must stay under kMaxVoxelCount.
inline VolumeSize volumeSize(std::initializer_list<long long> dims, long long components = 1,
                             long long bytesPerValue = 1) {
  VolumeSize s;
  std::uint64_t voxels = 1;
  int axis = 0;
  for (long long d : dims) {
    ++axis;
    if (d <= 0) {
      s.error = "dimension " + std::to_string(axis) + " is " + std::to_string(d) +
                " (sizes must be positive)";
      return s;
    }
    if (!checkedMul(voxels, static_cast<std::uint64_t>(d), voxels) || voxels > kMaxVoxelCount) {
      s.error = "the dimensions multiply to more voxels than any volume may hold";
      return s;
    }
  }
  if (components <= 0 || bytesPerValue <= 0) {
    s.error = "components and bytes per value must be positive";
    return s;
  }
  std::uint64_t bytes = 0;
  if (!checkedMul(voxels, static_cast<std::uint64_t>(components), bytes) ||
      !checkedMul(bytes, static_cast<std::uint64_t>(bytesPerValue), bytes)) {
    s.error = "the volume's size in bytes overflows";
    return s;
  }
  s.ok = true;
  s.voxels = voxels;
  s.bytes = bytes;
  return s;
}

} // namespace voxlab
