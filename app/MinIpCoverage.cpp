#include "MinIpCoverage.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace voxlab {

core::Histogram faceHistogram(vtkImageData* image, double lo, double hi, int bins) {
  core::Histogram h;
  h.minValue = lo;
  h.maxValue = hi;
  h.counts.assign(static_cast<std::size_t>(std::max(1, bins)), 0);
  vtkDataArray* a = image && image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr;
  if (!a) return h;
  int d[3];
  image->GetDimensions(d);
  if (d[0] <= 0 || d[1] <= 0 || d[2] <= 0) return h;
  const double width = h.binWidth();
  auto add = [&](double v) {
    if (!std::isfinite(v)) {
      ++h.nonFinite;
      return;
    }
    const double b = width > 0 ? std::floor((v - lo) / width) : 0.0;
    ++h.counts[static_cast<std::size_t>(std::clamp(b, 0.0, static_cast<double>(h.counts.size() - 1)))];
  };
  const vtkIdType nx = d[0], ny = d[1], nz = d[2];
  auto at = [&](vtkIdType x, vtkIdType y, vtkIdType z) { return a->GetComponent((z * ny + y) * nx + x, 0); };
  auto line = [&](double first, double last) { add(std::isnan(first) || std::isnan(last) ? first + last : std::min(first, last)); };
  for (vtkIdType z = 0; z < nz; ++z)
    for (vtkIdType y = 0; y < ny; ++y) line(at(0, y, z), at(nx - 1, y, z));
  for (vtkIdType z = 0; z < nz; ++z)
    for (vtkIdType x = 0; x < nx; ++x) line(at(x, 0, z), at(x, ny - 1, z));
  for (vtkIdType y = 0; y < ny; ++y)
    for (vtkIdType x = 0; x < nx; ++x) line(at(x, y, 0), at(x, y, nz - 1));
  return h;
}

double lowestVisibleValue(const TransferFunction& tf) {
  const auto& p = tf.opacity();
  if (p.empty()) return std::numeric_limits<double>::infinity();
  if (p.front().a > kTransparentOpacity) return tf.lo(); // constant below the first point
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i].a > kTransparentOpacity) { // crosses within this segment
      const double t = (kTransparentOpacity - p[i - 1].a) / (p[i].a - p[i - 1].a);
      return p[i - 1].x + std::clamp(t, 0.0, 1.0) * (p[i].x - p[i - 1].x);
    }
  }
  return std::numeric_limits<double>::infinity();
}

double visibleFaceShare(const core::Histogram& faces, const TransferFunction& tf) {
  const double from = lowestVisibleValue(tf);
  double total = 0, visible = 0;
  const double width = faces.binWidth();
  for (std::size_t b = 0; b < faces.counts.size(); ++b) {
    const double c = static_cast<double>(faces.counts[b]);
    total += c;
    const double top = b + 1 == faces.counts.size() ? faces.maxValue : faces.minValue + (b + 1) * width;
    if (top >= from) visible += c;
  }
  return total > 0 ? visible / total : 0.0;
}

bool wholeVolumeMinIpIsEmpty(const core::Histogram& faces, const TransferFunction& tf) {
  const double total = [&] {
    double t = 0;
    for (auto c : faces.counts) t += static_cast<double>(c);
    return t;
  }();
  return total > 0 && visibleFaceShare(faces, tf) <= kMaxVisibleFaceShare;
}

} // namespace voxlab
