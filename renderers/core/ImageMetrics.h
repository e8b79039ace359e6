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
//  * Colour space: 8-bit values are sRGB (IEC 61966-2-1 transfer curve and matrix), converted
//    to CIE XYZ and then CIE L*a*b* with the D65 white (Xn, Yn, Zn) = (0.95047, 1, 1.08883), the
//    CIE 1976 formulas (f(t) = cbrt(t) above (6/29)^3, linear below). L* is in [0, 100]; for
//    sRGB colours a* is in about [-86, 98] and b* in about [-108, 95].
//  * Colour difference: CIE 1976 dE*ab, the Euclidean distance in L*a*b*. About 2.3 is a
//    just-noticeable difference.
//  * SSIM: Wang, Bovik, Sheikh, Simoncelli 2004, "Image quality assessment: from error
//    visibility to structural similarity". Gaussian weights (default 11x11, sigma 1.5; 8x8 also
//    offered), normalised to sum 1, K1 = 0.01, K2 = 0.03, C1 = (K1 L)^2, C2 = (K2 L)^2 with the
//    dynamic range L given per channel. Windows lie wholly inside the image ("valid" filtering,
//    as in the paper's reference code; no padding); an image smaller than the window uses a
//    window as large as its smaller side. The SSIM of a channel is the mean of its SSIM map;
//    a multi-channel SSIM is the unweighted mean over the channels. Each window's value is
//    clamped to [-1, 1] to absorb rounding (it lies there exactly in real arithmetic).
//  * SSIM "on Lab", as VTK's image tests compare (vtkTesting with vtkImageSSIM::SetInputToLab):
//    the three L*a*b* channels with ranges L* = 100 and a* = b* = 255 by default (LabRanges).
//    VTK itself uses a flat disc-shaped patch and constants that correspond to ranges 1000
//    and 2550 (ten times looser), so its scores are closer to 1 than ours; pass
//    LabRanges{1000, 2550, 2550} to get its constants. The Gaussian window here is the paper's.
//  * Plain SSIM on the RGB channels (range 255 each) and on grey (range 255) are offered for
//    reference and for comparison with other tools (e.g. scikit-image with gaussian_weights).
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

// ---- CIE L*a*b* -----------------------------------------------------------------------------

struct Lab {
  double L = 0.0; // [0, 100]
  double a = 0.0;
  double b = 0.0;
};

// One 8-bit sRGB colour to L*a*b* (D65), in double precision.
Lab srgbToLab(std::uint8_t r, std::uint8_t g, std::uint8_t b);

// A whole image to interleaved L*a*b* floats (3 per pixel, `lab` holds 3 * pixels). With
// channels >= 3 the first three channels are R, G, B; with 1 or 2 channels the first is grey
// (R = G = B). Single precision with a tabulated cube root: within 2e-4 of srgbToLab above.
void srgbImageToLab(const std::uint8_t* image, std::size_t pixels, int channels, float* lab);
std::vector<float> srgbImageToLab(const std::uint8_t* image, std::size_t pixels, int channels);

// CIE 1976 colour difference dE*ab.
double deltaE76(const Lab& x, const Lab& y);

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

// ---- SSIM -----------------------------------------------------------------------------------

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

// Plain SSIM over the first `comparedChannels` 8-bit channels (range 255 each), averaged; use
// comparedChannels = 1 on a grey image, 3 on RGB or RGBA.
double ssimChannels(const std::uint8_t* a, const std::uint8_t* b, int width, int height,
                    int channels, int comparedChannels, const SsimOptions& options = {});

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
