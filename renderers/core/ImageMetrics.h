#pragma once
// Image comparison metrics over interleaved 8-bit images (RGB or RGBA).
#include <cstddef>
#include <cstdint>

namespace voxlab::core {

struct ImageDifference {
  double meanSquaredError = 0.0; // over all compared channels, in 8-bit units squared
  double psnr = 0.0;             // dB, peak 255; +infinity for identical images
  int maxAbsError = 0;           // largest per-channel difference
};

// Compares the first `comparedChannels` channels of each pixel (e.g. 3 of RGBA to ignore alpha).
ImageDifference compareImages(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels,
                              int channels, int comparedChannels);

} // namespace voxlab::core
