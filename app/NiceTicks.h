#pragma once
// Round tick values along an axis ("nice numbers": steps of 1, 2 or 5 times a power of ten) and
// their labels, without Qt, for the transfer-function and Levoy editors. fitTicks picks the
// finest such step whose labels, centred on their ticks, do not overlap along the axis.
#include <functional>
#include <string>
#include <vector>

namespace voxlab {

struct Tick {
  double value = 0.0;
  std::string label;
  double position = 0.0;   // pixels from the axis' lo end
  double labelStart = 0.0; // where the label begins (pixels from the lo end): centred on the
                           // tick, moved inwards at the ends so that it stays on the axis
};

// The smallest step of the form {1, 2, 5} x 10^k that is at least `minStep` (> 0; 0 otherwise).
double niceStepAtLeast(double minStep);
// Every multiple of `step` within [lo, hi] (both ends included, with a tolerance of 1e-9 step),
// in increasing order; empty for step <= 0, a non-finite bound or more than kMaxTicks ticks.
constexpr int kMaxTicks = 1000;
std::vector<double> ticksOfStep(double lo, double hi, double step);
// The value with as many decimals as `step` needs (step 0.25: two, step 50: none); "-0" never.
std::string tickLabel(double value, double step);

// Ticks along an axis of `length` pixels showing [lo, hi]: the finest nice step whose
// neighbouring labels keep at least `gap` pixels between them, given the width in pixels of a
// label (`labelWidth`), each label centred on its tick or moved just inside the axis at its
// ends. Empty when not even one tick fits (length <= 0, lo >= hi, non-finite bounds).
std::vector<Tick> fitTicks(double lo, double hi, double length, const std::function<double(const std::string&)>& labelWidth,
                           double gap);

} // namespace voxlab
