#pragma once
// Analytic scalar fields with known values, used as generated sample volumes and as exact truth
// in tests. Each field is defined on the cube [-1, 1]^3; a grid of n voxels per axis samples it
// at node positions x_i = -1 + 2 i / (n - 1), so the corners are exact.
#include <cstddef>
#include <string>
#include <vector>

namespace voxlab::core {

enum class AnalyticFieldKind {
  MarschnerLobb, // Marschner & Lobb 1994, alpha = 0.25, f_M = 6; values in [0, 1]
  LinearRamp,    // f = (x + 1) / 2: 0 at x = -1, 1 at x = +1
  SphereDistance // f = |p|: distance from the centre, 0 at the centre, sqrt(3) at a corner
};

struct AnalyticFieldInfo {
  AnalyticFieldKind kind;
  const char* id;    // stable name used on the command line and in menus
  const char* label; // human-readable
};
const std::vector<AnalyticFieldInfo>& analyticFields();
const AnalyticFieldInfo* findAnalyticField(const std::string& id);

// Exact value of the field at p in [-1, 1]^3.
double evaluateField(AnalyticFieldKind kind, double x, double y, double z);

// Grid coordinate of node i on an axis of n nodes (n >= 1; n == 1 gives 0).
double nodeCoordinate(int i, int n);

// Samples the field at every node of an nx * ny * nz grid, x fastest. out.size() == nx*ny*nz.
void sampleField(AnalyticFieldKind kind, int nx, int ny, int nz, std::vector<float>& out);

} // namespace voxlab::core
