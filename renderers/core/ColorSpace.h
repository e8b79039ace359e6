#pragma once
// sRGB -> linear light -> CIE XYZ -> CIE L*a*b*, and the one CIE 1976 colour difference.
//
//  * 8-bit values are sRGB (IEC 61966-2-1 transfer curve and matrix), converted to CIE XYZ and
//    then CIE L*a*b* with the D65 white (Xn, Yn, Zn) = (0.95047, 1, 1.08883), the CIE 1976
//    formulas (f(t) = cbrt(t) above (6/29)^3, linear below). L* is in [0, 100]; for sRGB
//    colours a* is in about [-86, 98] and b* in about [-108, 95].
//  * Colour difference: CIE 1976 dE*ab, the Euclidean distance in L*a*b*. About 2.3 is a
//    just-noticeable difference. deltaE76() below is the only place it is computed: the
//    per-pixel maps, the image comparison and the SSIM pass all call it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace voxlab::core {

struct Lab {
  double L = 0.0; // [0, 100]
  double a = 0.0;
  double b = 0.0;
};

// sRGB transfer curve: a code value in [0, 1] to linear light in [0, 1].
double srgbToLinear(double c);

// One 8-bit sRGB colour to L*a*b* (D65), in double precision.
Lab srgbToLab(std::uint8_t r, std::uint8_t g, std::uint8_t b);

// A whole image to interleaved L*a*b* floats (3 per pixel, `lab` holds 3 * pixels). With
// channels >= 3 the first three channels are R, G, B; with 1 or 2 channels the first is grey
// (R = G = B). Single precision with a tabulated cube root: within 2e-4 of srgbToLab above.
void srgbImageToLab(const std::uint8_t* image, std::size_t pixels, int channels, float* lab);
std::vector<float> srgbImageToLab(const std::uint8_t* image, std::size_t pixels, int channels);

// The same conversion written to three separate outputs `stride` floats apart (stride 1: three
// planar rows), as the SSIM and difference passes read it.
void srgbImageToLab(const std::uint8_t* image, std::size_t pixels, int channels, float* outL,
                    float* outA, float* outB, std::size_t stride);

// CIE 1976 colour difference dE*ab from the component differences, in the caller's precision.
template <class T>
inline T deltaE76(T dL, T da, T db) {
  return std::sqrt(dL * dL + da * da + db * db);
}

// CIE 1976 colour difference dE*ab.
inline double deltaE76(const Lab& x, const Lab& y) {
  return deltaE76(x.L - y.L, x.a - y.a, x.b - y.b);
}

// dE*ab per pixel of two planar L*a*b* runs (L, a, b planes `plane` floats apart) into out.
inline void deltaE76Planar(const float* labA, const float* labB, std::size_t plane,
                           std::size_t count, float* out) {
  for (std::size_t i = 0; i < count; ++i) {
    out[i] = deltaE76(labA[i] - labB[i], labA[plane + i] - labB[plane + i],
                      labA[2 * plane + i] - labB[2 * plane + i]);
  }
}

} // namespace voxlab::core
