#include "core/ImageMetrics.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace voxlab::core;
using Catch::Matchers::WithinAbs;

TEST_CASE("PSNR of known differences", "[core][metrics]") {
  std::vector<std::uint8_t> a(4 * 100, 100), b(4 * 100, 100);
  SECTION("identical images have infinite PSNR and zero error") {
    const auto d = compareImages(a.data(), b.data(), 100, 4, 3);
    CHECK(std::isinf(d.psnr));
    CHECK(d.maxAbsError == 0);
  }
  SECTION("a uniform error of 16 gives 20 log10(255/16)") {
    for (std::size_t i = 0; i < b.size(); ++i) {
      b[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 0 : 116); // alpha differs but is not compared
    }
    const auto d = compareImages(a.data(), b.data(), 100, 4, 3);
    CHECK_THAT(d.meanSquaredError, WithinAbs(256.0, 1e-9));
    CHECK_THAT(d.psnr, WithinAbs(20.0 * std::log10(255.0 / 16.0), 1e-9));
    CHECK(d.maxAbsError == 16);
  }
}

#include <algorithm>
#include <chrono>
#include <limits>
#include <random>

namespace {

std::vector<std::uint8_t> randomImage(std::size_t pixels, int channels, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 255);
  std::vector<std::uint8_t> img(pixels * static_cast<std::size_t>(channels));
  for (auto& v : img) {
    v = static_cast<std::uint8_t>(u(rng));
  }
  return img;
}

// A smooth, structured RGB test picture with values in [40, 215] so that added noise rarely clips.
std::vector<std::uint8_t> texturedImage(int width, int height, int channels) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(width * height * channels), 255);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < std::min(channels, 3); ++c) {
        const double v = 127.5 + 60.0 * std::sin(0.21 * x + 0.9 * c) * std::cos(0.13 * y) +
                         25.0 * std::sin(0.05 * (x + 2 * y));
        img[static_cast<std::size_t>((y * width + x) * channels + c)] =
            static_cast<std::uint8_t>(std::lround(v));
      }
    }
  }
  return img;
}

std::uint8_t clampByte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

} // namespace

TEST_CASE("PSNR and MSE of hand-computed images", "[core][metrics]") {
  const int w = 16, h = 12, ch = 4;
  std::vector<std::uint8_t> a(static_cast<std::size_t>(w * h * ch)), b(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = static_cast<std::uint8_t>(50 + (i * 7) % 150);
    // Every colour channel off by 5 (alternating sign); alpha wildly different but ignored.
    b[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 0 : (i % 2 ? a[i] + 5 : a[i] - 5));
  }
  const double expected = 10.0 * std::log10(255.0 * 255.0 / 25.0); // 34.1514 dB
  CHECK_THAT(expected, WithinAbs(34.1514, 1e-4));
  const auto d = compareImages(a.data(), b.data(), static_cast<std::size_t>(w * h), ch, 3);
  CHECK_THAT(d.meanSquaredError, WithinAbs(25.0, 1e-12));
  CHECK_THAT(d.psnr, WithinAbs(expected, 1e-9));
  CHECK(d.maxAbsError == 5);
  const auto full = compareImagesDetailed(a.data(), b.data(), w, h, ch, 3);
  CHECK(full.meanSquaredError == d.meanSquaredError);
  CHECK(full.psnr == d.psnr);
  CHECK(full.maxAbsError == 5);
  CHECK(full.ssim < 1.0);
  CHECK(full.meanDeltaE > 0.0);
  CHECK(full.maxDeltaE >= full.meanDeltaE);
}

TEST_CASE("sRGB to CIE Lab (D65) matches published values", "[core][metrics][lab]") {
  const Lab white = srgbToLab(255, 255, 255);
  CHECK_THAT(white.L, WithinAbs(100.0, 1e-3));
  CHECK_THAT(white.a, WithinAbs(0.0, 1e-3));
  CHECK_THAT(white.b, WithinAbs(0.0, 1e-3));
  const Lab black = srgbToLab(0, 0, 0);
  CHECK_THAT(black.L, WithinAbs(0.0, 1e-9));
  CHECK_THAT(black.a, WithinAbs(0.0, 1e-9));
  CHECK_THAT(black.b, WithinAbs(0.0, 1e-9));
  const Lab red = srgbToLab(255, 0, 0);
  CHECK_THAT(red.L, WithinAbs(53.24, 0.05));
  CHECK_THAT(red.a, WithinAbs(80.09, 0.05));
  CHECK_THAT(red.b, WithinAbs(67.20, 0.05));
  const Lab green = srgbToLab(0, 255, 0);
  CHECK_THAT(green.L, WithinAbs(87.73, 0.05));
  CHECK_THAT(green.a, WithinAbs(-86.18, 0.05));
  CHECK_THAT(green.b, WithinAbs(83.18, 0.05));
  const Lab blue = srgbToLab(0, 0, 255);
  CHECK_THAT(blue.L, WithinAbs(32.30, 0.05));
  CHECK_THAT(blue.a, WithinAbs(79.19, 0.05));
  CHECK_THAT(blue.b, WithinAbs(-107.86, 0.05));
  const Lab grey = srgbToLab(128, 128, 128); // mid grey: neutral, L* = 53.59
  CHECK_THAT(grey.L, WithinAbs(53.59, 0.01));
  CHECK_THAT(grey.a, WithinAbs(0.0, 1e-3));
  CHECK_THAT(grey.b, WithinAbs(0.0, 1e-3));

  SECTION("the image conversion agrees with the per-pixel one, RGBA and grey") {
    const auto img = randomImage(300, 4, 7u);
    const auto lab = srgbImageToLab(img.data(), 300, 4);
    REQUIRE(lab.size() == 900);
    for (std::size_t p = 0; p < 300; ++p) {
      const Lab v = srgbToLab(img[4 * p], img[4 * p + 1], img[4 * p + 2]);
      CHECK_THAT(lab[3 * p], WithinAbs(v.L, 1e-4));
      CHECK_THAT(lab[3 * p + 1], WithinAbs(v.a, 1e-4));
      CHECK_THAT(lab[3 * p + 2], WithinAbs(v.b, 1e-4));
    }
    const std::vector<std::uint8_t> g = {0, 128, 255};
    const auto labGrey = srgbImageToLab(g.data(), 3, 1);
    CHECK_THAT(labGrey[3], WithinAbs(grey.L, 1e-4));
    CHECK_THAT(labGrey[4], WithinAbs(0.0, 1e-4));
    CHECK_THAT(labGrey[6], WithinAbs(100.0, 1e-3));
  }
}

TEST_CASE("Delta E 76 and difference maps", "[core][metrics][lab]") {
  CHECK_THAT(deltaE76(srgbToLab(255, 255, 255), srgbToLab(0, 0, 0)), WithinAbs(100.0, 1e-3));
  CHECK(deltaE76(srgbToLab(12, 200, 90), srgbToLab(12, 200, 90)) == 0.0);
  CHECK_THAT(deltaE76({50.0, 10.0, -20.0}, {53.0, 14.0, -20.0}), WithinAbs(5.0, 1e-12));

  SECTION("identical images have zero dE everywhere") {
    const auto a = randomImage(64 * 64, 3, 3u);
    const auto full = compareImagesDetailed(a.data(), a.data(), 64, 64, 3, 3);
    CHECK(full.meanDeltaE == 0.0);
    CHECK(full.maxDeltaE == 0.0);
    CHECK(full.ssim == 1.0);
    CHECK(std::isinf(full.psnr));
    const auto map = differenceMap(a.data(), a.data(), 64 * 64, 3, 3, DifferenceMode::DeltaE76);
    CHECK(*std::max_element(map.begin(), map.end()) == 0.0f);
  }
  SECTION("|dRGB| is the Euclidean norm over the compared channels") {
    const std::vector<std::uint8_t> a = {10, 20, 30, 255, 0, 0, 0, 0};
    const std::vector<std::uint8_t> b = {13, 24, 30, 0, 255, 255, 255, 0};
    const auto map = differenceMap(a.data(), b.data(), 2, 4, 3, DifferenceMode::Rgb);
    CHECK_THAT(map[0], WithinAbs(5.0, 1e-6)); // (3, 4, 0); alpha not compared
    CHECK_THAT(map[1], WithinAbs(255.0 * std::sqrt(3.0), 1e-3));
  }
  SECTION("dE map of white against black is 100, matching the summary") {
    const std::vector<std::uint8_t> a = {255, 255, 255, 7, 7, 7};
    const std::vector<std::uint8_t> b = {0, 0, 0, 7, 7, 7};
    const auto map = differenceMap(a.data(), b.data(), 2, 3, 3, DifferenceMode::DeltaE76);
    CHECK_THAT(map[0], WithinAbs(100.0, 1e-3));
    CHECK(map[1] == 0.0f);
    const auto full = compareImagesDetailed(a.data(), b.data(), 2, 1, 3, 3);
    CHECK_THAT(full.maxDeltaE, WithinAbs(100.0, 1e-3));
    CHECK_THAT(full.meanDeltaE, WithinAbs(50.0, 1e-3));
  }
}

TEST_CASE("Every dE figure comes from the one dE76 kernel", "[core][metrics][lab]") {
  // The per-pixel map, the image comparison's mean and max, and dE between double-precision
  // Lab colours must agree: one kernel (ColorSpace.h) serves them all.
  const int w = 37, h = 23, ch = 4;
  const auto a = randomImage(static_cast<std::size_t>(w * h), ch, 11u);
  const auto b = randomImage(static_cast<std::size_t>(w * h), ch, 12u);
  const auto map = differenceMap(a.data(), b.data(), a.size() / ch, ch, 3, DifferenceMode::DeltaE76);
  const auto full = compareImagesDetailed(a.data(), b.data(), w, h, ch, 3);
  double sum = 0.0;
  float mx = 0.0f;
  for (std::size_t p = 0; p < map.size(); ++p) {
    const double exact = deltaE76(srgbToLab(a[ch * p], a[ch * p + 1], a[ch * p + 2]),
                                  srgbToLab(b[ch * p], b[ch * p + 1], b[ch * p + 2]));
    INFO("pixel " << p);
    REQUIRE_THAT(map[p], WithinAbs(exact, 2e-3)); // single-precision Lab: within 2e-4 per channel
    sum += map[p];
    mx = std::max(mx, map[p]);
  }
  CHECK(full.maxDeltaE == static_cast<double>(mx));
  CHECK_THAT(full.meanDeltaE, WithinAbs(sum / static_cast<double>(map.size()), 1e-9));
  CHECK(full.meanDeltaE > 10.0); // random colours: far apart on average
  CHECK_THAT(deltaE76(3.0f, 4.0f, 12.0f), WithinAbs(13.0, 1e-6));
}

TEST_CASE("Difference heat map endpoints and ramp", "[core][metrics]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> d = {0.0f, -3.0f, 10.0f, 25.0f, 30.0f, 60.0f, 90.0f, 500.0f, nan};
  const auto rgb = differenceHeatMap(d.data(), d.size(), 90.0f);
  REQUIRE(rgb.size() == 3 * d.size());
  auto px = [&](std::size_t i) {
    return std::array<int, 3>{rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]};
  };
  CHECK(px(0) == std::array<int, 3>{0, 0, 0});       // 0 -> black
  CHECK(px(1) == std::array<int, 3>{0, 0, 0});       // below 0 -> black
  CHECK(px(2) == std::array<int, 3>{85, 0, 0});      // 1/9 of the way: dark red
  CHECK(px(3) == std::array<int, 3>{213, 0, 0});     // 25/30 of the first third
  CHECK(px(4) == std::array<int, 3>{255, 0, 0});     // 1/3 -> red
  CHECK(px(5) == std::array<int, 3>{255, 255, 0});   // 2/3 -> yellow
  CHECK(px(6) == std::array<int, 3>{255, 255, 255}); // max -> white
  CHECK(px(7) == std::array<int, 3>{255, 255, 255}); // beyond max saturates
  CHECK(px(8) == std::array<int, 3>{255, 255, 255}); // NaN is flagged, not hidden
  const auto zeroMax = differenceHeatMap(d.data(), 3, 0.0f);
  CHECK(zeroMax[0] == 0);
  CHECK(zeroMax[6] == 255);
}

TEST_CASE("SSIM of identical images is exactly 1", "[core][metrics][ssim]") {
  const int w = 67, h = 45;
  const auto a = randomImage(static_cast<std::size_t>(w * h), 4, 11u);
  const auto t = texturedImage(w, h, 3);
  for (const int window : {11, 8}) {
    SsimOptions o;
    o.windowSize = window;
    CHECK(ssimLab(a.data(), a.data(), w, h, 4, o) == 1.0);
    CHECK(ssimLab(t.data(), t.data(), w, h, 3, o) == 1.0);
    CHECK(ssimChannels(a.data(), a.data(), w, h, 4, 3, o) == 1.0);
    CHECK(ssimChannels(a.data(), a.data(), w, h, 4, 1, o) == 1.0);
  }
  SECTION("also when the image is smaller than the window") {
    CHECK(ssimLab(a.data(), a.data(), 5, 4, 4) == 1.0);
    CHECK(ssimChannels(a.data(), a.data(), 1, 1, 4, 3) == 1.0);
  }
}

TEST_CASE("SSIM of constant images is the luminance term", "[core][metrics][ssim]") {
  // With zero variance in every window, SSIM = (2 mu_a mu_b + C1) / (mu_a^2 + mu_b^2 + C1).
  const int w = 20, h = 20;
  const std::vector<std::uint8_t> a(static_cast<std::size_t>(w * h), 100);
  const std::vector<std::uint8_t> b(static_cast<std::size_t>(w * h), 110);
  const double c1 = (0.01 * 255) * (0.01 * 255);
  const double expected = (2.0 * 100 * 110 + c1) / (100.0 * 100 + 110.0 * 110 + c1); // 0.995476
  CHECK_THAT(expected, WithinAbs(0.995476, 1e-6));
  CHECK_THAT(ssimChannels(a.data(), b.data(), w, h, 1, 1), WithinAbs(expected, 1e-6));

  // On Lab, the same per channel with the channel's range, averaged over L*, a*, b*.
  const Lab la = srgbToLab(100, 100, 100), lb = srgbToLab(110, 110, 110);
  auto term = [](double x, double y, double range) {
    const double c = (0.01 * range) * (0.01 * range);
    return (2 * x * y + c) / (x * x + y * y + c);
  };
  const double expectedLab =
      (term(la.L, lb.L, 100.0) + term(la.a, lb.a, 255.0) + term(la.b, lb.b, 255.0)) / 3.0;
  CHECK_THAT(ssimLab(a.data(), b.data(), w, h, 1), WithinAbs(expectedLab, 1e-5));
}

// Direct 2-D evaluation of the paper's definition in double precision, for one channel.
double referenceSsim(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int w,
                     int h, int step, int c, int n, double sigma, double range) {
  std::vector<double> g(static_cast<std::size_t>(n));
  double gs = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = k - 0.5 * (n - 1);
    g[static_cast<std::size_t>(k)] = std::exp(-x * x / (2 * sigma * sigma));
    gs += g[static_cast<std::size_t>(k)];
  }
  const double c1 = (0.01 * range) * (0.01 * range), c2 = (0.03 * range) * (0.03 * range);
  double total = 0.0;
  for (int y0 = 0; y0 + n <= h; ++y0) {
    for (int x0 = 0; x0 + n <= w; ++x0) {
      double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0;
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const double wt = g[static_cast<std::size_t>(i)] * g[static_cast<std::size_t>(j)] / (gs * gs);
          const std::size_t idx = static_cast<std::size_t>(((y0 + j) * w + x0 + i) * step + c);
          ma += wt * a[idx];
          mb += wt * b[idx];
          saa += wt * a[idx] * a[idx];
          sbb += wt * b[idx] * b[idx];
          sab += wt * a[idx] * b[idx];
        }
      }
      const double va = saa - ma * ma, vb = sbb - mb * mb, cov = sab - ma * mb;
      total += (2 * ma * mb + c1) * (2 * cov + c2) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
    }
  }
  return total / ((w - n + 1.0) * (h - n + 1.0));
}

TEST_CASE("SSIM matches a direct evaluation of the definition", "[core][metrics][ssim]") {
  // Odd sizes exercise the vector and scalar tails of the separable filter.
  const int w = 53, h = 29, ch = 3;
  const auto a = texturedImage(w, h, ch);
  auto b = a;
  std::mt19937 rng(9u);
  std::normal_distribution<double> gauss(0.0, 12.0);
  for (auto& v : b) {
    v = clampByte(v + gauss(rng));
  }
  for (const int n : {11, 8}) {
    SsimOptions o;
    o.windowSize = n;
    double expected = 0.0;
    for (int c = 0; c < ch; ++c) {
      expected += referenceSsim(a, b, w, h, ch, c, n, 1.5, 255.0) / ch;
    }
    INFO("window " << n << " expected " << expected);
    CHECK(expected < 0.95);
    CHECK_THAT(ssimChannels(a.data(), b.data(), w, h, ch, ch, o), WithinAbs(expected, 1e-5));
    CHECK_THAT(ssimChannels(a.data(), b.data(), w, h, ch, 1, o),
               WithinAbs(referenceSsim(a, b, w, h, ch, 0, n, 1.5, 255.0), 1e-5));
    // The generic float entry point agrees with the 8-bit one.
    const std::vector<float> fa(a.begin(), a.end()), fb(b.begin(), b.end());
    const double ranges[3] = {255.0, 255.0, 255.0};
    CHECK_THAT(ssim(fa.data(), fb.data(), w, h, ch, ranges, o), WithinAbs(expected, 1e-5));
  }
}

TEST_CASE("SSIM is symmetric and bounded", "[core][metrics][ssim]") {
  const int w = 96, h = 80;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto a = randomImage(static_cast<std::size_t>(w * h), 3, seed);
    const auto b = randomImage(static_cast<std::size_t>(w * h), 3, seed + 100);
    const double ab = ssimLab(a.data(), b.data(), w, h, 3);
    const double ba = ssimLab(b.data(), a.data(), w, h, 3);
    CHECK_THAT(ab, WithinAbs(ba, 1e-12));
    CHECK(ab >= -1.0);
    CHECK(ab <= 1.0);
    CHECK(ab < 0.5); // independent noise is dissimilar
    const double rgb = ssimChannels(a.data(), b.data(), w, h, 3, 3);
    CHECK_THAT(rgb, WithinAbs(ssimChannels(b.data(), a.data(), w, h, 3, 3), 1e-12));
    CHECK(rgb >= -1.0);
    CHECK(rgb <= 1.0);
    CHECK_THAT(rgb, WithinAbs(0.0, 0.05)); // uncorrelated uniform noise: structure term ~ 0
  }
  SECTION("an image against its negative scores below zero, not below -1") {
    const auto a = texturedImage(w, h, 3);
    std::vector<std::uint8_t> neg(a.size());
    std::transform(a.begin(), a.end(), neg.begin(),
                   [](std::uint8_t v) { return static_cast<std::uint8_t>(255 - v); });
    const double s = ssimChannels(a.data(), neg.data(), w, h, 3, 3);
    CHECK(s < -0.3); // C2 damps the (-1) structure term where local contrast is low
    CHECK(s >= -1.0);
  }
}

TEST_CASE("SSIM falls monotonically as noise grows", "[core][metrics][ssim]") {
  const int w = 128, h = 96, ch = 3;
  const auto base = texturedImage(w, h, ch);
  std::mt19937 rng(42u);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> z(base.size());
  for (auto& v : z) {
    v = gauss(rng);
  }
  double prevLab = 1.0, prevRgb = 1.0;
  for (const double sigma : {1.0, 3.0, 6.0, 12.0, 24.0, 48.0}) {
    std::vector<std::uint8_t> noisy(base.size());
    for (std::size_t i = 0; i < base.size(); ++i) {
      noisy[i] = clampByte(base[i] + sigma * z[i]);
    }
    const auto full = compareImagesDetailed(base.data(), noisy.data(), w, h, ch, ch);
    const double rgb = ssimChannels(base.data(), noisy.data(), w, h, ch, ch);
    INFO("sigma " << sigma << " ssimLab " << full.ssim << " ssimRgb " << rgb << " psnr "
                  << full.psnr << " meanDeltaE " << full.meanDeltaE);
    CHECK(full.ssim < prevLab);
    CHECK(rgb < prevRgb);
    CHECK(full.ssim > -1.0);
    prevLab = full.ssim;
    prevRgb = rgb;
  }
  CHECK(prevRgb < 0.5);
}

TEST_CASE("Metrics timing on 1024x1024", "[.][benchmark][metrics]") {
  const int w = 1024, h = 1024, ch = 4;
  const auto a = texturedImage(w, h, ch);
  auto b = a;
  std::mt19937 rng(5u);
  std::uniform_int_distribution<int> u(-8, 8);
  for (auto& v : b) {
    v = clampByte(v + u(rng));
  }
  auto time = [](auto&& f) {
    double best = 1e30;
    for (int i = 0; i < 5; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      f();
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    return best;
  };
  volatile double sink = 0.0;
  const double tLab = time([&] { sink = ssimLab(a.data(), b.data(), w, h, ch); });
  const double tRgb = time([&] { sink = ssimChannels(a.data(), b.data(), w, h, ch, 3); });
  const double tFull = time([&] { sink = compareImagesDetailed(a.data(), b.data(), w, h, ch, 3).ssim; });
  std::vector<float> map(static_cast<std::size_t>(w * h));
  const double tMap = time([&] {
    differenceMap(a.data(), b.data(), map.size(), ch, 3, DifferenceMode::DeltaE76, map.data());
  });
  std::vector<float> lab(3 * map.size());
  const double tConv = time([&] { srgbImageToLab(a.data(), map.size(), ch, lab.data()); });
  WARN("1024x1024 best of 5: ssimLab " << tLab << " ms, ssimChannels(RGB) " << tRgb
                                       << " ms, compareImagesDetailed " << tFull
                                       << " ms, dE map " << tMap << " ms, srgbToLab " << tConv
                                       << " ms");
  (void)sink;
}
