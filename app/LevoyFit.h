#pragma once
// Levoy's default triangle fitted to the data (issue 11, item 3): with the apex at a boundary
// value and a radius wide enough to cover that boundary, the first Levoy image shows a clean
// surface instead of the thin, moire-like shell a 5 % triangle at mid-range gives. No Qt.
#include "GradientHistogram.h"

namespace voxlab {

// The boundary is the one between the two largest modes of the value histogram (the
// histogram's local maxima at least kMinModeSeparation of the bins apart, after a 3-bin box
// filter): the apex is the value between them with the largest mean gradient magnitude,
// counting only value bins that hold at least kMinBinShare of the samples; without any such bin
// (a step with no voxel in between) the midpoint of the two modes. The radius, a fraction of the
// value range as SideLook::levoyRadiusFraction, is kRadiusShareOfStep of the step between the
// modes: at the largest gradient a sample half a step away from the apex still contributes, so
// the boundary's partial-volume shell is covered whole.
constexpr double kMinModeSeparation = 0.05;
constexpr double kMinBinShare = 1e-4;
constexpr double kRadiusShareOfStep = 0.5;

struct LevoyTriangleFit {
  bool found = false; // false: fewer than two modes (a constant or empty volume)
  double apex = 0.0;  // data value
  double radiusFraction = 0.0; // of the histogram's value range, within (0, 1]
  double modes[2] = {0, 0};    // the two mode values the boundary lies between, ascending
};

LevoyTriangleFit fitLevoyTriangle(const GradientHistogram& histogram);

} // namespace voxlab
