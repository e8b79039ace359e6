// Nice ticks (app/NiceTicks) for the transfer-function and Levoy editors: 1-2-5 steps, every
// multiple in the range, labels with the decimals the step needs, and fitted tick lists whose
// labels never overlap (labels 7 px a character, as a fixed-width font would draw them).
#include "NiceTicks.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace voxlab;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
double sevenPerChar(const std::string& s) { return 7.0 * static_cast<double>(s.size()); }

std::vector<std::string> labels(const std::vector<Tick>& ticks) {
  std::vector<std::string> out;
  for (const Tick& t : ticks) out.push_back(t.label);
  return out;
}
} // namespace

TEST_CASE("the nice step: the smallest 1, 2 or 5 times a power of ten at least the minimum", "[app][ticks]") {
  CHECK_THAT(niceStepAtLeast(0.3), WithinRel(0.5, 1e-12));
  CHECK_THAT(niceStepAtLeast(1.0), WithinRel(1.0, 1e-12));
  CHECK_THAT(niceStepAtLeast(1.0001), WithinRel(2.0, 1e-12));
  CHECK_THAT(niceStepAtLeast(3.0), WithinRel(5.0, 1e-12));
  CHECK_THAT(niceStepAtLeast(7.0), WithinRel(10.0, 1e-12));
  CHECK_THAT(niceStepAtLeast(0.07), WithinRel(0.1, 1e-12));
  CHECK_THAT(niceStepAtLeast(120.0), WithinRel(200.0, 1e-12));
  CHECK_THAT(niceStepAtLeast(1000.0), WithinRel(1000.0, 1e-12));
  CHECK_THAT(niceStepAtLeast(2.5e-4), WithinRel(5e-4, 1e-12));
  CHECK(niceStepAtLeast(0.0) == 0.0);
  CHECK(niceStepAtLeast(-1.0) == 0.0);
  CHECK(niceStepAtLeast(std::numeric_limits<double>::quiet_NaN()) == 0.0);
}

TEST_CASE("ticks of a step: every multiple in the range, ends included", "[app][ticks]") {
  const std::vector<double> ct = ticksOfStep(-1024, 3071, 500);
  const std::vector<double> expected{-1000, -500, 0, 500, 1000, 1500, 2000, 2500, 3000};
  REQUIRE(ct.size() == expected.size());
  for (std::size_t i = 0; i < ct.size(); ++i) CHECK(ct[i] == expected[i]);
  const std::vector<double> unit = ticksOfStep(0, 1, 0.25);
  REQUIRE(unit.size() == 5);
  CHECK(unit.front() == 0.0);
  CHECK_THAT(unit.back(), WithinAbs(1.0, 1e-15));
  // -0.3 .. 0.3 by 0.1: zero is exactly zero, not -5.55e-17.
  const std::vector<double> around = ticksOfStep(-0.3, 0.3, 0.1);
  REQUIRE(around.size() == 7);
  CHECK(around[3] == 0.0);
  CHECK_FALSE(std::signbit(around[3]));
  CHECK(ticksOfStep(0, 1, 0).empty());
  CHECK(ticksOfStep(1, 0, 0.1).empty());
  CHECK(ticksOfStep(0, 1e9, 1).empty()); // more than kMaxTicks
  CHECK(ticksOfStep(0.3, 0.4, 1).empty());
}

TEST_CASE("tick labels carry the decimals the step needs and no negative zero", "[app][ticks]") {
  CHECK(tickLabel(0.25, 0.25) == "0.25");
  CHECK(tickLabel(0.5, 0.25) == "0.50");
  CHECK(tickLabel(0.6000000000000001, 0.2) == "0.6");
  CHECK(tickLabel(1000, 500) == "1000");
  CHECK(tickLabel(-1000, 500) == "-1000");
  CHECK(tickLabel(1500, 0.5) == "1500.0");
  CHECK(tickLabel(-1e-10, 0.1) == "0.0");
  CHECK(tickLabel(-0.0, 1) == "0");
  CHECK(tickLabel(0.002, 0.001) == "0.002");
}

TEST_CASE("fitted ticks: the finest nice step whose labels do not overlap", "[app][ticks]") {
  SECTION("a CT range on 400 px") {
    // 500 would put "-500" (28 px, from 37.2 px) over "-1000" (0 to 35 px, +6 px gap): 1000 it is.
    const std::vector<Tick> t = fitTicks(-1024, 3071, 400, sevenPerChar, 6);
    CHECK(labels(t) == std::vector<std::string>{"-1000", "0", "1000", "2000", "3000"});
    REQUIRE(t.size() == 5);
    CHECK(t[0].value == -1000.0);
    CHECK(t[4].value == 3000.0);
    CHECK_THAT(t[1].position, WithinAbs(1024.0 / 4095.0 * 400.0, 1e-9));
    CHECK(t[0].labelStart == 0.0);   // pushed inside the axis at the lo end
    CHECK(t[4].labelStart == 372.0); // and at the hi end: 400 - 28
    CHECK_THAT(t[2].labelStart, WithinAbs(2024.0 / 4095.0 * 400.0 - 14.0, 1e-9)); // centred
  }
  SECTION("0 .. 1 on 300 px: 0.1 would collide with the first label pushed inwards") {
    const std::vector<Tick> t = fitTicks(0, 1, 300, sevenPerChar, 6);
    CHECK(labels(t) == std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"});
  }
  SECTION("0 .. 1 on 600 px: room for tenths") {
    const std::vector<Tick> t = fitTicks(0, 1, 600, sevenPerChar, 6);
    CHECK(labels(t) == std::vector<std::string>{"0.0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1.0"});
  }
  SECTION("a 30 px axis keeps one label") {
    const std::vector<Tick> t = fitTicks(0, 1000, 30, sevenPerChar, 6);
    CHECK(labels(t) == std::vector<std::string>{"0"});
  }
  SECTION("nothing to tick") {
    CHECK(fitTicks(5, 5, 300, sevenPerChar, 6).empty());
    CHECK(fitTicks(0, 1, 0, sevenPerChar, 6).empty());
    CHECK(fitTicks(0, std::numeric_limits<double>::infinity(), 300, sevenPerChar, 6).empty());
    // 10 px: "0.0" (21 px) is too wide and "1" would overlap "0"; step 2 leaves "0" alone.
    CHECK(labels(fitTicks(0, 1, 10, sevenPerChar, 6)) == std::vector<std::string>{"0"});
    CHECK(fitTicks(0, 1, 5, sevenPerChar, 6).empty()); // not even "0" (7 px) fits 5 px
  }
}

TEST_CASE("fitted ticks never overlap, stay on the axis and step by 1, 2 or 5", "[app][ticks]") {
  const double lo = GENERATE(-1024.0, -3.7, 0.0, 0.001, 17.0);
  const double span = GENERATE(0.013, 1.0, 255.0, 4095.0, 65535.0);
  const double length = GENERATE(40.0, 157.0, 320.0, 1000.0);
  const std::vector<Tick> t = fitTicks(lo, lo + span, length, sevenPerChar, 6);
  INFO("lo " << lo << " span " << span << " length " << length << " ticks " << t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    CHECK(t[i].value >= lo - 1e-9 * span);
    CHECK(t[i].value <= lo + span + 1e-9 * span);
    CHECK(t[i].labelStart >= 0.0);
    CHECK(t[i].labelStart + sevenPerChar(t[i].label) <= length + 1e-9);
    if (i > 0) {
      CHECK(t[i].labelStart >= t[i - 1].labelStart + sevenPerChar(t[i - 1].label) + 6 - 1e-9);
      const double step = t[i].value - t[i - 1].value;
      const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
      CHECK((std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6));
    }
  }
}
