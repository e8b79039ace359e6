#pragma once
// Converging while the camera rests (issue 12 item 4): the view keeps rendering the same frame
// with the rays moved within their pixels and the samples along them moved within their step,
// and shows the average. Averaging over sub-pixel positions is the box-filtered pixel a
// supersampled reference computes; averaging over sample offsets integrates the ray between
// the samples. Frame 0 is the ordinary frame (pixel centres, midpoints); frame n >= 1 takes
// the n-th point of the Halton sequence in bases 2, 3 and 5, so every prefix of the sequence
// covers the pixel and the step evenly.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace voxlab::core {

struct ConvergeOffsets {
  double pixelX = 0.5, pixelY = 0.5; // FrameGeometry::pixelX/pixelY
  float sampleShift = 0.0f;          // RenderParams::sampleShift
};
ConvergeOffsets convergeOffsets(int frame);
double halton(int index, int base); // radical inverse of index >= 0 in `base`, in [0, 1)

// The running average of premultiplied RGBA8 frames of one size, kept in float.
class FrameAverage {
public:
  void reset(int width, int height);
  // Adds a frame of the size given to reset(); returns false (and ignores it) on another size.
  bool add(const std::uint8_t* rgba, int width, int height);
  int frames() const { return frames_; }
  // Root-mean-square change, in 8-bit units per channel, that the last add() made to the
  // average, over the pixels that are not empty in either; the error estimate the view shows.
  // Infinite before the second frame.
  double lastChange() const { return lastChange_; }
  void average(std::uint8_t* rgba) const; // rounded to 8 bits
  int width() const { return w_; }
  int height() const { return h_; }

private:
  std::vector<float> sum_;
  int w_ = 0, h_ = 0, frames_ = 0;
  double lastChange_ = 0.0;
};

} // namespace voxlab::core
