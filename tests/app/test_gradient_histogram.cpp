// The value x gradient-magnitude histogram under the 2D transfer-function editor.
#include "GradientHistogram.h"

#include <catch2/catch.hpp>

#include <vtkImageData.h>
#include <vtkNew.h>

#include <numeric>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

TEST_CASE("a linear ramp has one gradient magnitude and a flat value histogram", "[app][histogram2d]") {
  constexpr int n = 16;
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  image->SetSpacing(0.5, 1.0, 1.0); // 3 per voxel along x is 6 per world unit
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* v = static_cast<float*>(image->GetScalarPointer());
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) v[(z * n + y) * n + x] = 3.0f * x;
  const GradientHistogram h = computeGradientHistogram(image, n, 8);
  REQUIRE_FALSE(h.empty());
  CHECK(h.samples == static_cast<std::uint64_t>(n) * n * n);
  CHECK_THAT(h.gradientMax, WithinAbs(6.0, 1e-9));
  CHECK(h.valueLo == 0.0);
  CHECK(h.valueHi == 45.0);
  // Every voxel has |g| = 6 = the maximum, so all sit in the top gradient row, n*n per value.
  for (int vb = 0; vb < n; ++vb) {
    INFO("value bin " << vb);
    CHECK(h.at(vb, 7) == static_cast<std::uint32_t>(n * n));
    CHECK(h.at(vb, 0) == 0u);
  }
  CHECK(std::accumulate(h.counts.begin(), h.counts.end(), std::uint64_t{0}) == h.samples);

  // Large volumes are strided: an 8th of the voxels (stride 2) when the limit asks for it.
  const GradientHistogram coarse = computeGradientHistogram(image, n, 8, n * n * n / 8);
  CHECK(coarse.samples == static_cast<std::uint64_t>(n / 2) * (n / 2) * (n / 2));
  CHECK(computeGradientHistogram(nullptr).empty());
}
