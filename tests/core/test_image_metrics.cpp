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
