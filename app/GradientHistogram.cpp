#include "GradientHistogram.h"
#include "io/CheckedSize.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>

namespace voxlab {

GradientHistogram computeGradientHistogram(vtkImageData* image, int valueBins, int gradientBins,
                                           std::uint64_t maxSamples) {
  GradientHistogram h;
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || valueBins < 1 || gradientBins < 1) return h;
  int d[3];
  image->GetDimensions(d);
  double spacing[3];
  image->GetSpacing(spacing);
  const VolumeSize size = volumeSize({d[0], d[1], d[2]});
  if (!size.ok) return h;
  const std::uint64_t voxels = size.voxels;
  const int stride = std::max(1, static_cast<int>(std::ceil(std::cbrt(static_cast<double>(voxels) / maxSamples))));
  auto value = [&](int x, int y, int z) {
    return scalars->GetComponent((static_cast<vtkIdType>(z) * d[1] + y) * d[0] + x, 0);
  };
  auto derivative = [&](int axis, int x, int y, int z) {
    int p[3] = {x, y, z}, m[3] = {x, y, z};
    p[axis] = std::min(d[axis] - 1, p[axis] + 1);
    m[axis] = std::max(0, m[axis] - 1);
    const int steps = p[axis] - m[axis];
    if (steps == 0 || spacing[axis] == 0) return 0.0;
    return (value(p[0], p[1], p[2]) - value(m[0], m[1], m[2])) / (steps * spacing[axis]);
  };
  std::vector<double> values, magnitudes;
  for (int z = 0; z < d[2]; z += stride)
    for (int y = 0; y < d[1]; y += stride)
      for (int x = 0; x < d[0]; x += stride) {
        const double v = value(x, y, z);
        const double gx = derivative(0, x, y, z), gy = derivative(1, x, y, z), gz = derivative(2, x, y, z);
        const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
        if (!std::isfinite(v) || !std::isfinite(g)) continue;
        values.push_back(v);
        magnitudes.push_back(g);
      }
  if (values.empty()) return h;
  double range[2];
  scalars->GetRange(range, 0);
  h.valueBins = valueBins;
  h.gradientBins = gradientBins;
  h.valueLo = range[0];
  h.valueHi = range[1] > range[0] ? range[1] : range[0] + 1.0;
  h.gradientMax = *std::max_element(magnitudes.begin(), magnitudes.end());
  if (!(h.gradientMax > 0)) h.gradientMax = 1.0;
  h.counts.assign(static_cast<std::size_t>(valueBins) * gradientBins, 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int vb = std::clamp(static_cast<int>((values[i] - h.valueLo) / (h.valueHi - h.valueLo) * valueBins), 0, valueBins - 1);
    const int gb = std::clamp(static_cast<int>(magnitudes[i] / h.gradientMax * gradientBins), 0, gradientBins - 1);
    ++h.counts[static_cast<std::size_t>(gb) * valueBins + vb];
  }
  h.samples = values.size();
  return h;
}

} // namespace voxlab
