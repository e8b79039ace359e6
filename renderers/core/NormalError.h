#pragma once
// How well each normal estimator points (issue 12 item 3): the angle between an estimated
// gradient and the analytic one on a generated field, at random points inside the grid. The
// estimators are written here in double precision from their definitions, beside the renderer's
// own packed gradients (GradientVolume, what shading reads), so the table separates the
// estimator's error from the packing's.
#include <cstdint>
#include <string>

#include "core/AnalyticField.h"
#include "core/Math.h"
#include "core/Volume.h"

namespace voxlab::core {

enum class NormalEstimator {
  Central,             // central differences per voxel, trilinearly interpolated (Levoy 1988)
  CentralPacked,       // the same as the renderer stores and reads it (GradientVolume)
  Sobel,               // 3D Sobel per voxel, trilinearly interpolated
  SobelPacked,         // the same, packed
  TrilinearDerivative, // the exact gradient of the trilinear interpolant (8 voxels)
  BSplineDerivative,   // the exact gradient of the cubic B-spline interpolant (64 voxels)
};
const char* normalEstimatorName(NormalEstimator e);

struct NormalErrorStats {
  double meanDeg = 0.0, p95Deg = 0.0, maxDeg = 0.0;
  int points = 0; // where the analytic gradient was strong enough to count (see below)
};

// The angular error of `estimator` on field `kind` sampled at n^3 nodes, over `points` random
// index-space positions in [2, n - 3]^3 (away from the one-sided borders) with a fixed seed,
// counting only positions where the analytic gradient magnitude is at least `minFraction` of
// the largest one met (a direction means nothing where the field is flat).
NormalErrorStats measureNormalError(AnalyticFieldKind kind, int n, NormalEstimator estimator, int points = 20000,
                                    double minFraction = 0.05, std::uint32_t seed = 1);

// The analytic gradient of the field at p in [-1, 1]^3 (fourth-order central differences of
// evaluateField in double with h = 1e-4: relative error about 1e-12 on these fields).
Vec3 fieldGradient(AnalyticFieldKind kind, Vec3 p);

} // namespace voxlab::core
