#pragma once
// Small vector and matrix helpers for ray set-up. Double precision: ray set-up is per pixel,
// not per sample, and the extra precision keeps grazing rays and tiny steps stable.
#include <cmath>

namespace voxlab::core {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 operator*(double s, Vec3 a) { return a * s; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }

// |(x, y, z)| in float from its square `len2`; where the squares overflow float (gradients of
// values near 3e38) the vector is scaled by its largest component first. The SIMD kernels'
// lengthFrom does the same operations.
inline float safeLength(float len2, float x, float y, float z) {
  if (len2 <= 3.40282347e38f) return std::sqrt(len2);
  const float big = std::fmax(std::fabs(x), std::fmax(std::fabs(y), std::fabs(z)));
  const float inv = 1.0f / big, sx = x * inv, sy = y * inv, sz = z * inv;
  return big * std::sqrt(sx * sx + sy * sy + sz * sz);
}

// Row-major 4x4 matrix acting on column vectors: p' = M p.
struct Mat4 {
  double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

  Vec3 transformPoint(Vec3 p) const { // with the homogeneous divide
    const double x = m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3];
    const double y = m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7];
    const double z = m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11];
    const double w = m[12] * p.x + m[13] * p.y + m[14] * p.z + m[15];
    return {x / w, y / w, z / w};
  }
  Vec3 transformVector(Vec3 v) const { // linear part only
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[4] * v.x + m[5] * v.y + m[6] * v.z,
            m[8] * v.x + m[9] * v.y + m[10] * v.z};
  }
};

// 3x3 matrix for normals (row-major).
struct Mat3 {
  double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 operator*(Vec3 v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
};

} // namespace voxlab::core
