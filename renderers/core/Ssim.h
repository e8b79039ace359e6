#pragma once
// Structural similarity (SSIM) of 8-bit and float images.
//
//  * SSIM: Wang, Bovik, Sheikh, Simoncelli 2004, "Image quality assessment: from error
//    visibility to structural similarity". Gaussian weights (default 11x11, sigma 1.5; 8x8 also
//    offered), normalised to sum 1, K1 = 0.01, K2 = 0.03, C1 = (K1 L)^2, C2 = (K2 L)^2 with the
//    dynamic range L given per channel. Windows lie wholly inside the image ("valid" filtering,
//    as in the paper's reference code; no padding); an image smaller than the window uses a
//    window as large as its smaller side. The SSIM of a channel is the mean of its SSIM map;
//    a multi-channel SSIM is the unweighted mean over the channels. Each window's value is
//    clamped to [-1, 1] to absorb rounding (it lies there exactly in real arithmetic).
//  * SSIM "on Lab", as VTK's image tests compare (vtkTesting with vtkImageSSIM::SetInputToLab):
//    the three L*a*b* channels (ColorSpace.h) with ranges L* = 100 and a* = b* = 255 by default
//    (LabRanges). VTK itself uses a flat disc-shaped patch and constants that correspond to
//    ranges 1000 and 2550 (ten times looser), so its scores are closer to 1 than ours; pass
//    LabRanges{1000, 2550, 2550} to get its constants. The Gaussian window here is the paper's.
//  * Plain SSIM on the RGB channels (range 255 each) and on grey (range 255) are offered for
//    reference and for comparison with other tools (e.g. scikit-image with gaussian_weights).
//
// Single-threaded, streamed row by row with separable filtering (SSE2 where available): a few
// rows of scratch per call, never per pixel.
#include <cstddef>
#include <cstdint>
#include <functional>

namespace voxlab::core {

struct SsimOptions {
  int windowSize = 11; // Gaussian window side in pixels: 11 or 8 as in the literature (1..64)
  double sigma = 1.5;  // Gaussian standard deviation in pixels
  double k1 = 0.01;
  double k2 = 0.03;
};

struct LabRanges {
  double L = 100.0; // dynamic range of L*
  double a = 255.0; // dynamic range assumed for a*
  double b = 255.0; // dynamic range assumed for b*
};

// SSIM of interleaved float images with `channels` channels, `ranges[c]` the dynamic range of
// channel c. Returns the mean over channels of each channel's mean SSIM, in [-1, 1]; 1 for
// identical images (exactly) and for empty ones.
double ssim(const float* a, const float* b, int width, int height, int channels,
            const double* ranges, const SsimOptions& options = {});

// SSIM on the L*a*b* channels of two 8-bit sRGB images (see the header comment).
double ssimLab(const std::uint8_t* a, const std::uint8_t* b, int width, int height, int channels,
               const SsimOptions& options = {}, const LabRanges& ranges = {});

// ssimLab that also hands each image row, once converted, to `observe(rowA, rowB, width)`:
// planar L*a*b* rows (L, a, b planes `width` floats apart), top to bottom. Lets a caller
// compute more per-pixel figures (dE) without converting the images a second time.
using LabRowObserver = std::function<void(const float* labRowA, const float* labRowB, std::size_t width)>;
double ssimLab(const std::uint8_t* a, const std::uint8_t* b, int width, int height, int channels,
               const SsimOptions& options, const LabRanges& ranges, const LabRowObserver& observe);

// Plain SSIM over the first `comparedChannels` 8-bit channels (range 255 each), averaged; use
// comparedChannels = 1 on a grey image, 3 on RGB or RGBA.
double ssimChannels(const std::uint8_t* a, const std::uint8_t* b, int width, int height,
                    int channels, int comparedChannels, const SsimOptions& options = {});

} // namespace voxlab::core
