// The normal estimators' angular error against the analytic gradient (issue 12 item 3), on the
// generated Marschner-Lobb field and the sphere distance field, at the grid sizes given.
// Prints a Markdown table; never asserts.
//   build/release/bin/voxlab_bench_normals [--sizes 41,64,128] [--points 20000]
#include "core/NormalError.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace voxlab::core;

int main(int argc, char** argv) {
  std::vector<int> sizes = {41, 64, 128};
  int points = 20000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--points") points = std::atoi(argv[i + 1]);
    if (a == "--sizes") {
      sizes.clear();
      std::stringstream s(argv[i + 1]);
      for (std::string item; std::getline(s, item, ',');) sizes.push_back(std::atoi(item.c_str()));
    }
  }
  const NormalEstimator estimators[] = {NormalEstimator::Central, NormalEstimator::CentralPacked, NormalEstimator::Sobel,
                                        NormalEstimator::SobelPacked, NormalEstimator::TrilinearDerivative,
                                        NormalEstimator::BSplineDerivative};
  std::printf("Angle between the estimated and the analytic gradient, degrees, at %d random points per row where "
              "|grad f| >= 5%% of its largest value\n\n",
              points);
  std::printf("| field | n^3 | estimator | mean | 95th percentile | max |\n|---|---|---|---|---|---|\n");
  for (AnalyticFieldKind kind : {AnalyticFieldKind::MarschnerLobb, AnalyticFieldKind::SphereDistance}) {
    for (int n : sizes) {
      for (NormalEstimator e : estimators) {
        const NormalErrorStats s = measureNormalError(kind, n, e, points);
        std::printf("| %s | %d | %s | %.3f | %.3f | %.2f |\n",
                    kind == AnalyticFieldKind::MarschnerLobb ? "Marschner-Lobb" : "sphere distance", n,
                    normalEstimatorName(e), s.meanDeg, s.p95Deg, s.maxDeg);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
