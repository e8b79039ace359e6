#pragma once
// Private to the ray caster's .cpp files: the bound volume behind a small interface.
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/BrickGrid.h"
#include "core/GradientVolume.h"
#include "core/Integrators.h"
#include "core/RayCaster.h"
#include "core/ReferenceRender.h"
#include "core/kernels/Packet.h"

namespace voxlab::core {

using CellTest = std::function<bool(float lo, float hi, float gradient)>;

// The bound volume and its two samplers, type-erased behind a small interface so that only
// set-up (never a sample) goes through a virtual call.
struct RayCaster::Bound {
  virtual ~Bound() = default;
  virtual void buildGradients(GradientVolume& g, GradientFilter filter) const = 0;
  virtual void buildBricks(BrickGrid& b) const = 0;
  virtual void microRanges(int dims[3], std::vector<float>& lo, std::vector<float>& hi) const = 0;
  // A bit per trilinear cell, set where canSee(lowest, highest corner value, largest decoded
  // corner gradient) holds (the gradient is 0 without `gradients`), for cells whose 4^3 block
  // of `grid` can be seen (`fine`, per block); dims: cells per axis. With gradients, also per
  // 2^3 block of cells the largest gradient of its visible cells (0 where none is).
  virtual void cellVisibility(const GradientVolume* gradients, const CellTest& canSee, const std::uint8_t* fine,
                              const BrickGrid& grid, int dims[3], std::vector<std::uint32_t>& bits,
                              std::vector<float>& pairGradient) const = 0;
  virtual void buildBricked() = 0; // the bricked copy trilinear sampling reads
  virtual const void* sampler(Interpolation i) const = 0;
  virtual SegmentFn segment(RenderMode mode, Interpolation i, bool shade, SegmentRule rule) const = 0;
  virtual float valueAt(Interpolation i, Vec3 p) const = 0; // the probe and packet tails
  virtual std::size_t brickedBytes() const = 0;
  // The bricked copy as the SIMD kernels read it; false when it is not built or too large for
  // their 32-bit offsets.
  virtual bool layout(kernels::VolumeLayout& out) const = 0;
  // For a float volume with finite values only: its 16-bit copy instead (built on first use),
  // where one step of its values, (max - min) / 65535, is at most `maxValueStep`; false (and
  // `out` untouched) otherwise.
  virtual bool packedLayout(kernels::VolumeLayout& out, double maxValueStep) = 0;
  virtual bool reference(const RenderParams& p, const FrameGeometry& g, float levoyMax, int x0, int y0, int x1,
                         int y1, const ReferenceOptions& o, std::uint8_t* image, int stride) const = 0;
  int dims[3] = {0, 0, 0};
  double spacing[3] = {1, 1, 1};
};

struct RayCaster::Derived {
  GradientVolume gradients;
  BrickGrid bricks;
  FrameContext frame;
  SideContext front, back;
  SegmentFn frontFn = nullptr, backFn = nullptr;
  kernels::KernelFrame kernel; // the packet kernels' view of the front side
  PixelRays rays;              // the frame's pixel rays
  // Levoy's block test: the gradient bound per fine, brick and macro block (index units),
  // built on first use after the gradients or bricks change.
  std::vector<float> gradientFine, gradientCoarse, gradientMacro;
  bool gradientBoundsValid = false;
  // MIP / MinIP on the packet path: the maximum (or minimum) per 2^3-cell block, built on the
  // first projection frame after the bricks change (half a byte a voxel).
  std::vector<float> microBound;
  int microDims[3] = {0, 0, 0};
  bool microBoundMax = true, microBoundValid = false;
};

// Debug builds (the asan preset among them) check every pixel the ray caster writes: no
// rendered colour may be NaN, infinite or outside [0, 1], whatever the input (issue 12's hard
// cases). Release builds compile this away.
inline void checkPixel([[maybe_unused]] const Rgba& c) {
  assert(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a) && c.a >= 0.0f &&
         c.a <= 1.0f && "a rendered pixel is NaN, infinite or out of range");
}

// Where pixel (x, y)'s compositing samples sit within their step: the midpoint, or the
// pixel's jitter, moved by `shift` steps and wrapped into [0, 1).
inline float sampleOffsetAt(int x, int y, bool jitter, float shift);

// A fixed offset in [0, 1) per viewport pixel (an integer hash), so jittered images do not
// depend on tiles, threads or packets and do not flicker between identical frames.
inline float pixelJitter(int x, int y) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x9E3779B1u ^ static_cast<std::uint32_t>(y) * 0x85EBCA77u;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

inline float sampleOffsetAt(int x, int y, bool jitter, float shift) {
  float o = (jitter ? pixelJitter(x, y) : 0.5f) + shift;
  o -= std::floor(o);
  return o < 1.0f ? o : 0.0f; // floor of a value just below an integer can leave 1
}

inline std::uint8_t toByte(float v) {
  const float c = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; // NaN -> 0
  return static_cast<std::uint8_t>(c * 255.0f + 0.5f);
}

} // namespace voxlab::core
