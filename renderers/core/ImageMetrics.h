#pragma once
// Image comparison metrics over interleaved 8-bit images (grey, RGB or RGBA).
//
// Everything here works on caller-owned buffers; pixels are row-major, `channels` bytes apart,
// the colour channels first (alpha, when present, is channel 3 and is never part of a colour
// metric). All functions are single-threaded and stream the images row by row: besides the
// outputs they return, they allocate only a few rows of scratch per call (never per pixel).
// SSIM uses separable filtering (SSE2 where available); on 1024x1024 RGBA, ssimLab and
// compareImagesDetailed take some tens of milliseconds on one core.
//
// Choices, stated once so the window dock and `voxlab bench accuracy` agree:
//  * PSNR: peak 255 over the compared channels, +infinity for identical images.
//  * Colour space and dE*ab: ColorSpace.h (sRGB -> CIE L*a*b*, D65; CIE 1976 dE*ab).
//  * SSIM: Ssim.h (Wang et al. 2004, Gaussian window, on L*a*b* or on the 8-bit channels).
// This header includes both, so one include gives every metric.
#include "core/ColorSpace.h"
#include "core/Ssim.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace voxlab::core {

struct ImageDifference {
  double meanSquaredError = 0.0; // over all compared channels, in 8-bit units squared
  double psnr = 0.0;             // dB, peak 255; +infinity for identical images
  int maxAbsError = 0;           // largest per-channel difference
};

// Compares the first `comparedChannels` channels of each pixel (e.g. 3 of RGBA to ignore alpha).
ImageDifference compareImages(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels,
                              int channels, int comparedChannels);

// ---- Per-pixel difference maps --------------------------------------------------------------

enum class DifferenceMode {
  Rgb,      // |dRGB|: Euclidean norm over the compared channels, in 8-bit units
  DeltaE76, // dE*ab between the sRGB colours (alpha ignored)
};

// Fills `out` (one float per pixel) with the per-pixel difference of a and b.
// `comparedChannels` is used by Rgb mode only (e.g. 3 of RGBA to ignore alpha).
void differenceMap(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, int channels,
                   int comparedChannels, DifferenceMode mode, float* out);
std::vector<float> differenceMap(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels,
                                 int channels, int comparedChannels, DifferenceMode mode);

// Colours a difference map for display: black -> red -> yellow -> white, linear in value over
// [0, maxValue] in three equal thirds; values at or above maxValue (and NaN) are white,
// values at or below 0 are black. maxValue <= 0 shows every positive value as white.
// `rgb` holds 3 * pixels bytes.
void differenceHeatMap(const float* difference, std::size_t pixels, float maxValue,
                       std::uint8_t* rgb);
std::vector<std::uint8_t> differenceHeatMap(const float* difference, std::size_t pixels,
                                            float maxValue);

// ---- Everything at once ---------------------------------------------------------------------

// The numbers the comparison dock and the accuracy benchmark report, from one call.
struct ImageComparison {
  double meanSquaredError = 0.0; // as ImageDifference, over the compared channels
  double psnr = 0.0;             // dB, peak 255; +infinity for identical images
  int maxAbsError = 0;           // largest per-channel difference, 8-bit units
  double ssim = 1.0;             // ssimLab with default ranges and the given window
  double meanDeltaE = 0.0;       // mean dE*ab over pixels
  double maxDeltaE = 0.0;        // largest dE*ab
};

// PSNR/MSE/maxAbsError over the first `comparedChannels` channels; SSIM and dE on the colour
// (alpha ignored). Converts each image to L*a*b* once and shares it between SSIM and dE.
ImageComparison compareImagesDetailed(const std::uint8_t* a, const std::uint8_t* b, int width,
                                      int height, int channels, int comparedChannels,
                                      const SsimOptions& options = {});

} // namespace voxlab::core
