#pragma once
// The joint histogram of value and gradient magnitude (Kindlmann and Durkin's space, where
// boundaries show as arches) that the 2D transfer-function editor draws under Levoy's triangle.
// Computed here, never in the UI.
#include <cstdint>
#include <vector>

class vtkImageData;

namespace voxlab {

struct GradientHistogram {
  int valueBins = 0;
  int gradientBins = 0;
  double valueLo = 0.0, valueHi = 1.0; // bin edges along the value axis
  double gradientMax = 0.0;            // upper edge of the gradient axis (world units)
  std::vector<std::uint32_t> counts;   // gradient-major: counts[g * valueBins + v]
  std::uint64_t samples = 0;           // voxels counted (large volumes are strided)

  bool empty() const { return counts.empty(); }
  std::uint32_t at(int v, int g) const { return counts[static_cast<std::size_t>(g) * valueBins + v]; }
};

// Central differences divided by the spacing (one-sided at the borders), as the ray caster's
// gradients; volumes above `maxSamples` voxels are visited with a stride per axis.
GradientHistogram computeGradientHistogram(vtkImageData* image, int valueBins = 256, int gradientBins = 128,
                                           std::uint64_t maxSamples = 4u << 20);

} // namespace voxlab
