#include "core/ColorSpace.h"

#include <algorithm>
#include <array>

namespace voxlab::core {

namespace {

// D65 reference white (the sRGB matrix's image of RGB = 1).
constexpr double kXn = 0.95047;
constexpr double kYn = 1.0;
constexpr double kZn = 1.08883;

// 8-bit sRGB code value -> linear light in [0, 1].
const std::array<double, 256>& linearTable() {
  static const std::array<double, 256> table = [] {
    std::array<double, 256> t{};
    for (int i = 0; i < 256; ++i) {
      t[static_cast<std::size_t>(i)] = srgbToLinear(i / 255.0);
    }
    return t;
  }();
  return table;
}

double labF(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

Lab linearToLab(double r, double g, double b) {
  // IEC 61966-2-1 sRGB -> XYZ (D65).
  const double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  const double fx = labF(x / kXn);
  const double fy = labF(y / kYn);
  const double fz = labF(z / kZn);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// f(t) of the Lab formulas tabulated on [0, 1] (the range of X/Xn, Y/Yn, Z/Zn for sRGB colours)
// for linear interpolation: at most about 4e-7 off (worst just above the knee at (6/29)^3),
// i.e. under 1e-4 in L* and 2e-4 in a*, b*.
constexpr int kLabTableSize = 16384;

struct LabTables {
  std::array<float, 256> linear{};
  std::vector<float> f;
  LabTables() : f(kLabTableSize + 2) {
    for (int i = 0; i < 256; ++i) {
      linear[static_cast<std::size_t>(i)] = static_cast<float>(srgbToLinear(i / 255.0));
    }
    for (int i = 0; i < kLabTableSize + 2; ++i) {
      f[static_cast<std::size_t>(i)] = static_cast<float>(labF(static_cast<double>(i) / kLabTableSize));
    }
  }
  float lookup(float t) const {
    const float u = std::clamp(t, 0.0f, 1.0f) * static_cast<float>(kLabTableSize);
    const int i = std::min(static_cast<int>(u), kLabTableSize - 1);
    const float frac = u - static_cast<float>(i);
    const float f0 = f[static_cast<std::size_t>(i)];
    const float f1 = f[static_cast<std::size_t>(i) + 1];
    return f0 + frac * (f1 - f0);
  }
};

const LabTables& labTables() {
  static const LabTables tables;
  return tables;
}

} // namespace

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Lab srgbToLab(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const auto& lin = linearTable();
  return linearToLab(lin[r], lin[g], lin[b]);
}

void srgbImageToLab(const std::uint8_t* image, std::size_t count, int channels, float* outL,
                    float* outA, float* outB, std::size_t stride) {
  const LabTables& t = labTables();
  const std::size_t step = static_cast<std::size_t>(channels);
  const std::size_t g = channels < 3 ? 0 : 1; // grey: read channel 0 three times
  constexpr float xs = static_cast<float>(1.0 / kXn);
  constexpr float zs = static_cast<float>(1.0 / kZn);
  for (std::size_t p = 0; p < count; ++p) {
    const std::uint8_t* px = image + p * step;
    const float r = t.linear[px[0]];
    const float gg = t.linear[px[g]];
    const float b = t.linear[px[2 * g]];
    const float x = (0.4124564f * xs) * r + (0.3575761f * xs) * gg + (0.1804375f * xs) * b;
    const float y = 0.2126729f * r + 0.7151522f * gg + 0.0721750f * b;
    const float z = (0.0193339f * zs) * r + (0.1191920f * zs) * gg + (0.9503041f * zs) * b;
    const float fx = t.lookup(x);
    const float fy = t.lookup(y);
    const float fz = t.lookup(z);
    outL[p * stride] = 116.0f * fy - 16.0f;
    outA[p * stride] = 500.0f * (fx - fy);
    outB[p * stride] = 200.0f * (fy - fz);
  }
}

void srgbImageToLab(const std::uint8_t* image, std::size_t pixels, int channels, float* lab) {
  srgbImageToLab(image, pixels, channels, lab, lab + 1, lab + 2, 3);
}

std::vector<float> srgbImageToLab(const std::uint8_t* image, std::size_t pixels, int channels) {
  std::vector<float> lab(3 * pixels);
  srgbImageToLab(image, pixels, channels, lab.data());
  return lab;
}

} // namespace voxlab::core
