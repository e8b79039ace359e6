#include "core/Converge.h"

#include <algorithm>
#include <cmath>

namespace voxlab::core {

double halton(int index, int base) {
  double f = 1.0, r = 0.0;
  for (int i = std::max(0, index); i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

ConvergeOffsets convergeOffsets(int frame) {
  ConvergeOffsets o;
  if (frame <= 0) return o;
  o.pixelX = halton(frame, 2);
  o.pixelY = halton(frame, 3);
  // A shift in [-0.5, 0.5): added to the midpoint 0.5 it spans the step, 0 at the middle.
  o.sampleShift = static_cast<float>(halton(frame, 5) - 0.5);
  return o;
}

void FrameAverage::reset(int width, int height) {
  w_ = std::max(0, width);
  h_ = std::max(0, height);
  sum_.assign(static_cast<std::size_t>(w_) * h_ * 4, 0.0f);
  frames_ = 0;
  lastChange_ = INFINITY;
}

bool FrameAverage::add(const std::uint8_t* rgba, int width, int height) {
  if (width != w_ || height != h_) return false;
  const double n = frames_;
  double change2 = 0.0;
  std::size_t counted = 0;
  const std::size_t px = static_cast<std::size_t>(w_) * h_;
  for (std::size_t p = 0; p < px; ++p) {
    float* s = &sum_[p * 4];
    const std::uint8_t* v = rgba + p * 4;
    const bool covered = s[3] > 0.0f || v[3] > 0;
    double d2 = 0.0;
    for (int c = 0; c < 4; ++c) {
      // new mean - old mean = (v - old mean) / (n + 1)
      if (n > 0) {
        const double d = (v[c] - s[c] / n) / (n + 1.0);
        d2 += d * d;
      }
      s[c] += v[c];
    }
    if (covered) {
      change2 += d2;
      ++counted;
    }
  }
  ++frames_;
  lastChange_ = frames_ < 2 ? INFINITY : counted ? std::sqrt(change2 / (4.0 * counted)) : 0.0;
  return true;
}

void FrameAverage::average(std::uint8_t* rgba) const {
  const float inv = frames_ > 0 ? 1.0f / static_cast<float>(frames_) : 0.0f;
  for (std::size_t i = 0; i < sum_.size(); ++i)
    rgba[i] = static_cast<std::uint8_t>(std::min(255L, std::lround(sum_[i] * inv)));
}

} // namespace voxlab::core
