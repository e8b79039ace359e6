#include "core/AnalyticField.h"

#include <cmath>

namespace voxlab::core {
namespace {
constexpr double kPi = 3.14159265358979323846;
// Marschner & Lobb, "An evaluation of reconstruction filters for volume rendering", 1994.
constexpr double kMlAlpha = 0.25;
constexpr double kMlFrequency = 6.0;

double marschnerLobb(double x, double y, double z) {
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * kPi * kMlFrequency * std::cos(kPi * r / 2.0));
  return (1.0 - std::sin(kPi * z / 2.0) + kMlAlpha * (1.0 + rhoR)) / (2.0 * (1.0 + kMlAlpha));
}
} // namespace

const std::vector<AnalyticFieldInfo>& analyticFields() {
  static const std::vector<AnalyticFieldInfo> fields = {
      {AnalyticFieldKind::MarschnerLobb, "marschner-lobb", "Marschner-Lobb"},
      {AnalyticFieldKind::LinearRamp, "ramp", "Linear ramp"},
      {AnalyticFieldKind::SphereDistance, "sphere", "Sphere distance field"},
  };
  return fields;
}

const AnalyticFieldInfo* findAnalyticField(const std::string& id) {
  for (const auto& f : analyticFields()) {
    if (id == f.id) {
      return &f;
    }
  }
  return nullptr;
}

double evaluateField(AnalyticFieldKind kind, double x, double y, double z) {
  switch (kind) {
  case AnalyticFieldKind::MarschnerLobb:
    return marschnerLobb(x, y, z);
  case AnalyticFieldKind::LinearRamp:
    return (x + 1.0) / 2.0;
  case AnalyticFieldKind::SphereDistance:
    return std::sqrt(x * x + y * y + z * z);
  }
  return 0.0;
}

double nodeCoordinate(int i, int n) {
  return n > 1 ? -1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
}

void sampleField(AnalyticFieldKind kind, int nx, int ny, int nz, std::vector<float>& out) {
  out.resize(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) *
             static_cast<std::size_t>(nz));
  std::size_t k = 0;
  for (int z = 0; z < nz; ++z) {
    const double pz = nodeCoordinate(z, nz);
    for (int y = 0; y < ny; ++y) {
      const double py = nodeCoordinate(y, ny);
      for (int x = 0; x < nx; ++x) {
        out[k++] = static_cast<float>(evaluateField(kind, nodeCoordinate(x, nx), py, pz));
      }
    }
  }
}

} // namespace voxlab::core
