// The normal estimators' angular error (core/NormalError.h) against analytic gradients: exact
// on a linear field, the packing within its stated bound, and the ordering measured on the
// sphere and Marschner-Lobb (voxlab_bench_normals prints the whole table).
#include "core/NormalError.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace voxlab::core;
using Catch::Matchers::WithinAbs;

TEST_CASE("the analytic gradient of the sphere distance field is radial and of length one", "[core][normals]") {
  for (Vec3 p : {Vec3{0.3, -0.2, 0.5}, Vec3{-0.7, 0.1, 0.05}}) {
    const Vec3 g = fieldGradient(AnalyticFieldKind::SphereDistance, p);
    const Vec3 want = p * (1.0 / length(p));
    CHECK_THAT(g.x, WithinAbs(want.x, 1e-9));
    CHECK_THAT(g.y, WithinAbs(want.y, 1e-9));
    CHECK_THAT(g.z, WithinAbs(want.z, 1e-9));
  }
}

TEST_CASE("every estimator is exact on a linear field, the packed ones within the packing's bound", "[core][normals]") {
  // f = (x + 1) / 2: central and Sobel differences, and the derivatives of trilinear and cubic
  // B-spline reconstruction (both reproduce linear functions), are exact; acos near 1 limits
  // the angle's resolution to about 1e-6 degrees. Packing rounds the direction to signed bytes:
  // at most 0.45 degrees (GradientVolume.h).
  for (NormalEstimator e : {NormalEstimator::Central, NormalEstimator::Sobel, NormalEstimator::TrilinearDerivative,
                            NormalEstimator::BSplineDerivative}) {
    const NormalErrorStats s = measureNormalError(AnalyticFieldKind::LinearRamp, 24, e, 2000);
    INFO(normalEstimatorName(e));
    CHECK(s.points == 2000);
    CHECK(s.maxDeg < 1e-4);
  }
  for (NormalEstimator e : {NormalEstimator::CentralPacked, NormalEstimator::SobelPacked}) {
    const NormalErrorStats s = measureNormalError(AnalyticFieldKind::LinearRamp, 24, e, 2000);
    INFO(normalEstimatorName(e));
    CHECK(s.maxDeg <= 0.45);
  }
}

TEST_CASE("on curved fields the B-spline derivative points best and trilinear's derivative worst", "[core][normals]") {
  // Measured at 64^3 with 5000 points: sphere mean 0.011 (central), 0.699 (trilinear's
  // derivative), below 0.001 (B-spline's); Marschner-Lobb 9.27, 20.5 and 5.38 degrees.
  auto mean = [](AnalyticFieldKind k, NormalEstimator e) { return measureNormalError(k, 64, e, 5000).meanDeg; };
  for (AnalyticFieldKind k : {AnalyticFieldKind::SphereDistance, AnalyticFieldKind::MarschnerLobb}) {
    const double central = mean(k, NormalEstimator::Central), packed = mean(k, NormalEstimator::CentralPacked);
    const double trilinear = mean(k, NormalEstimator::TrilinearDerivative);
    const double bspline = mean(k, NormalEstimator::BSplineDerivative);
    INFO("central " << central << ", packed " << packed << ", trilinear' " << trilinear << ", B-spline' " << bspline);
    CHECK(bspline < central);
    CHECK(central < trilinear);
    CHECK(std::abs(packed - central) < 0.1); // the packing adds little to the estimator's error
  }
  CHECK(mean(AnalyticFieldKind::SphereDistance, NormalEstimator::Central) < 0.05);
}
