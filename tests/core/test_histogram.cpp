#include "core/Histogram.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

using namespace voxlab::core;
using Catch::Matchers::WithinAbs;

TEST_CASE("valueRange finds finite extremes and ignores NaN and Inf", "[core][histogram]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> v{3.5f, nan, -2.0f, inf, 7.25f, -inf};
  double lo = 0, hi = 0;
  valueRange(v.data(), v.size(), lo, hi);
  CHECK(lo == -2.0);
  CHECK(hi == 7.25);

  SECTION("no finite value gives 0..0") {
    const std::vector<float> bad{nan, inf};
    valueRange(bad.data(), bad.size(), lo, hi);
    CHECK(lo == 0.0);
    CHECK(hi == 0.0);
  }
}

TEST_CASE("computeHistogram bins every value exactly once", "[core][histogram]") {
  // CT-like int16 values: -1024 .. 1023, one of each.
  std::vector<std::int16_t> v(2048);
  std::iota(v.begin(), v.end(), static_cast<std::int16_t>(-1024));
  const Histogram h = computeHistogram(v.data(), v.size(), -1024.0, 1023.0, 16);
  REQUIRE(h.counts.size() == 16);
  const auto total = std::accumulate(h.counts.begin(), h.counts.end(), std::uint64_t{0});
  CHECK(total == v.size());
  CHECK_THAT(h.binWidth(), WithinAbs(2047.0 / 16.0, 1e-12));
  // 2047/16 = 127.94 values per bin: the first bin holds -1024 .. -896.06 -> 128 integers.
  CHECK(h.counts.front() == 128);
  // The maximum lands in the last bin, not past it.
  CHECK(h.counts.back() >= 1);
}

TEST_CASE("computeHistogram puts everything in bin 0 for a constant volume", "[core][histogram]") {
  const std::vector<std::uint8_t> v(1000, 42);
  const Histogram h = computeHistogram(v.data(), v.size(), 42.0, 42.0, 8);
  CHECK(h.counts[0] == 1000);
  CHECK(std::accumulate(h.counts.begin() + 1, h.counts.end(), std::uint64_t{0}) == 0);
}

TEST_CASE("computeHistogram counts non-finite samples apart", "[core][histogram]") {
  const std::vector<double> v{0.0, 1.0, std::nan(""), 0.5};
  const Histogram h = computeHistogram(v.data(), v.size(), 0.0, 1.0, 2);
  CHECK(h.nonFinite == 1);
  CHECK(h.counts[0] == 1); // 0.0
  CHECK(h.counts[1] == 2); // 0.5 and 1.0 (the upper edge belongs to the last bin)
}
