#include "SliceGeometry.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace voxlab {
namespace {
constexpr std::array<double, 9> kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};
constexpr double kSingular = 1e-12;

double& at(std::array<double, 9>& m, int r, int c) { return m[static_cast<std::size_t>(3 * r + c)]; }
double at(const std::array<double, 9>& m, int r, int c) { return m[static_cast<std::size_t>(3 * r + c)]; }

Vec3 column(const std::array<double, 9>& m, int c) { return {at(m, 0, c), at(m, 1, c), at(m, 2, c)}; }

Vec3 scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }

Vec3 normalized(const Vec3& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return n > 0 ? scaled(v, 1.0 / n) : v;
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

bool invert(const std::array<double, 9>& m, std::array<double, 9>& inv) {
  const double det = at(m, 0, 0) * (at(m, 1, 1) * at(m, 2, 2) - at(m, 1, 2) * at(m, 2, 1)) -
                     at(m, 0, 1) * (at(m, 1, 0) * at(m, 2, 2) - at(m, 1, 2) * at(m, 2, 0)) +
                     at(m, 0, 2) * (at(m, 1, 0) * at(m, 2, 1) - at(m, 1, 1) * at(m, 2, 0));
  if (!std::isfinite(det) || std::abs(det) < kSingular) return false;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      // inverse = adjugate / det; adjugate(r, c) = cofactor(c, r)
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      at(inv, r, c) = (at(m, r1, c1) * at(m, r2, c2) - at(m, r1, c2) * at(m, r2, c1)) / det;
    }
  }
  return true;
}

// Which world axis each patient-facing screen direction of a view follows: {slice, right, up},
// with the sign the screen direction has along that world axis (RAS: right = -x is patient Left).
struct ViewAxes {
  int slice, right, up;
  int rightWorldSign, upWorldSign;
};
ViewAxes viewAxes(SliceOrientation o) {
  switch (o) {
  case SliceOrientation::Axial: return {2, 0, 1, -1, +1};    // from the feet: L to the right, A up
  case SliceOrientation::Coronal: return {1, 0, 2, -1, +1};  // from the front: L to the right, S up
  case SliceOrientation::Sagittal: return {0, 1, 2, -1, +1}; // from the left: P to the right, S up
  }
  return {2, 0, 1, -1, +1};
}
} // namespace

const char* sliceOrientationName(SliceOrientation o) {
  switch (o) {
  case SliceOrientation::Axial: return "axial";
  case SliceOrientation::Coronal: return "coronal";
  case SliceOrientation::Sagittal: return "sagittal";
  }
  return "axial";
}

std::string orientationLetters(const Vec3& worldDirection) {
  const Vec3 d = normalized(worldDirection);
  static const char positive[3] = {'R', 'A', 'S'};
  static const char negative[3] = {'L', 'P', 'I'};
  std::vector<std::pair<double, char>> parts;
  for (int a = 0; a < 3; ++a) {
    const double c = d[static_cast<std::size_t>(a)];
    if (std::abs(c) >= kObliqueShare) parts.push_back({std::abs(c), c > 0 ? positive[a] : negative[a]});
  }
  std::stable_sort(parts.begin(), parts.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::string s;
  for (const auto& p : parts) s += p.second;
  return s;
}

SliceGeometry::SliceGeometry() = default;

SliceGeometry::SliceGeometry(const Index3& dims, const Vec3& spacing, const Vec3& origin,
                             const std::array<double, 9>& direction)
    : dims_(dims), spacing_(spacing), origin_(origin), d_(direction) {
  for (int& n : dims_) n = std::max(n, 1);
  if (!invert(d_, inverse_)) {
    d_ = inverse_ = kIdentity;
    directionValid_ = false;
  }
  // Pair world and index axes by the largest remaining |D| entry, so the pairing is a permutation.
  bool worldUsed[3] = {false, false, false}, indexUsed[3] = {false, false, false};
  for (int n = 0; n < 3; ++n) {
    int bestR = 0, bestC = 0;
    double best = -1.0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        if (!worldUsed[r] && !indexUsed[c] && std::abs(at(d_, r, c)) > best) {
          best = std::abs(at(d_, r, c));
          bestR = r;
          bestC = c;
        }
      }
    }
    worldUsed[bestR] = indexUsed[bestC] = true;
    axisOfWorld_[static_cast<std::size_t>(bestR)] = bestC;
  }
}

Vec3 SliceGeometry::indexToWorld(const Vec3& ijk) const {
  Vec3 w = origin_;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      w[static_cast<std::size_t>(r)] += at(d_, r, c) * ijk[static_cast<std::size_t>(c)] * spacing_[static_cast<std::size_t>(c)];
    }
  }
  return w;
}

Vec3 SliceGeometry::indexToWorld(const Index3& ijk) const {
  return indexToWorld(Vec3{static_cast<double>(ijk[0]), static_cast<double>(ijk[1]), static_cast<double>(ijk[2])});
}

Vec3 SliceGeometry::worldToIndex(const Vec3& xyz) const {
  Vec3 ijk{0, 0, 0};
  for (int r = 0; r < 3; ++r) {
    double v = 0;
    for (int c = 0; c < 3; ++c) {
      v += at(inverse_, r, c) * (xyz[static_cast<std::size_t>(c)] - origin_[static_cast<std::size_t>(c)]);
    }
    const double s = spacing_[static_cast<std::size_t>(r)];
    ijk[static_cast<std::size_t>(r)] = s != 0 ? v / s : 0.0;
  }
  return ijk;
}

Index3 SliceGeometry::clamp(const Index3& ijk) const {
  Index3 c;
  for (std::size_t a = 0; a < 3; ++a) c[a] = std::clamp(ijk[a], 0, dims_[a] - 1);
  return c;
}

Index3 SliceGeometry::nearestVoxel(const Vec3& xyz) const {
  const Vec3 f = worldToIndex(xyz);
  Index3 n;
  for (std::size_t a = 0; a < 3; ++a) {
    const double r = std::floor(f[a] + 0.5);
    n[a] = std::isfinite(r) ? static_cast<int>(std::clamp(r, -1.0, static_cast<double>(dims_[a]))) : 0;
  }
  return clamp(n);
}

bool SliceGeometry::inside(const Vec3& xyz) const {
  const Vec3 f = worldToIndex(xyz);
  for (std::size_t a = 0; a < 3; ++a) {
    if (!(f[a] >= -0.5 && f[a] <= dims_[a] - 0.5)) return false;
  }
  return true;
}

SliceFrame SliceGeometry::frame(SliceOrientation o) const {
  const ViewAxes v = viewAxes(o);
  SliceFrame f;
  f.sliceAxis = indexAxisAlong(v.slice);
  f.rightAxis = indexAxisAlong(v.right);
  f.upAxis = indexAxisAlong(v.up);
  // The index direction whose world direction points the way the screen direction should.
  f.rightSign = at(d_, v.right, f.rightAxis) * v.rightWorldSign >= 0 ? 1 : -1;
  f.upSign = at(d_, v.up, f.upAxis) * v.upWorldSign >= 0 ? 1 : -1;
  f.right = scaled(normalized(column(d_, f.rightAxis)), f.rightSign);
  f.up = scaled(normalized(column(d_, f.upAxis)), f.upSign);
  f.viewDirection = normalized(cross(f.up, f.right));
  return f;
}

EdgeLabels SliceGeometry::edgeLabels(SliceOrientation o) const {
  const SliceFrame f = frame(o);
  return {orientationLetters(scaled(f.right, -1)), orientationLetters(f.right), orientationLetters(f.up),
          orientationLetters(scaled(f.up, -1))};
}

double SliceGeometry::extent(int indexAxis) const {
  const auto a = static_cast<std::size_t>(indexAxis);
  const Vec3 col = column(d_, indexAxis);
  return dims_[a] * std::abs(spacing_[a]) * std::sqrt(dot(col, col));
}

Vec3 SliceGeometry::sliceCentre(SliceOrientation o, const Index3& cursor) const {
  Vec3 c{0.5 * (dims_[0] - 1), 0.5 * (dims_[1] - 1), 0.5 * (dims_[2] - 1)};
  const auto s = static_cast<std::size_t>(frame(o).sliceAxis);
  c[s] = clamp(cursor)[s];
  return indexToWorld(c);
}

Index3 SliceGeometry::stepSlice(SliceOrientation o, const Index3& cursor, int steps) const {
  Index3 c = clamp(cursor);
  const auto s = static_cast<std::size_t>(frame(o).sliceAxis);
  const long long moved = static_cast<long long>(c[s]) + steps;
  c[s] = static_cast<int>(std::clamp<long long>(moved, 0, dims_[s] - 1));
  return c;
}

Vec3 SliceScreen::worldAt(double x, double y) const {
  const double u = (x + 0.5 - 0.5 * width) * worldPerPixel;
  const double v = (0.5 * height - (y + 0.5)) * worldPerPixel;
  Vec3 w;
  for (std::size_t a = 0; a < 3; ++a) w[a] = centre[a] + u * right[a] + v * up[a];
  return w;
}

std::array<double, 2> SliceScreen::pixelOf(const Vec3& world) const {
  const Vec3 d{world[0] - centre[0], world[1] - centre[1], world[2] - centre[2]};
  const double u = dot(d, right) / worldPerPixel, v = dot(d, up) / worldPerPixel;
  return {u + 0.5 * width - 0.5, 0.5 * height - 0.5 - v};
}

SliceScreen fitSlice(const SliceGeometry& g, SliceOrientation o, const Index3& cursor, int width, int height,
                     double margin) {
  const SliceFrame f = g.frame(o);
  SliceScreen s;
  s.width = std::max(width, 1);
  s.height = std::max(height, 1);
  s.centre = g.sliceCentre(o, cursor);
  s.right = f.right;
  s.up = f.up;
  const double perPixel = std::max(g.extent(f.rightAxis) / s.width, g.extent(f.upAxis) / s.height);
  s.worldPerPixel = perPixel > 0 && std::isfinite(perPixel) ? perPixel * margin : 1.0;
  return s;
}

} // namespace voxlab
