#pragma once
// Blinn-Phong shading of a volume sample and Levoy's gradient-magnitude opacity weighting.
#include <algorithm>
#include <cmath>

#include "core/Math.h"
#include "core/RenderParams.h"

namespace voxlab::core {

// Below this world-space gradient magnitude a sample has no usable orientation: it is lit as
// if it faced the light, without a highlight, rather than dividing by (nearly) zero.
constexpr double kFlatGradient = 1e-6;

struct Rgb {
  float r = 0, g = 0, b = 0;
};

// Blinn-Phong with a white light: C (ka + kd |N.L|) + ks max(N.H, 0)^p. Two-sided: the normal
// is flipped to face the eye. `toLight` and `toEye` must be unit vectors; `normal` need not be.
inline Rgb shadeBlinnPhong(const Lighting& l, Vec3 normal, Vec3 toLight, Vec3 toEye, Rgb c) {
  const double len = length(normal);
  double diffuse = 1.0, highlight = 0.0;
  if (len > kFlatGradient) {
    Vec3 n = normal * (1.0 / len);
    if (dot(n, toEye) < 0.0) {
      n = n * -1.0;
    }
    diffuse = std::max(0.0, dot(n, toLight));
    Vec3 h = toLight + toEye;
    const double hl = length(h);
    const double ndoth = hl > 0.0 ? std::max(0.0, dot(n, h * (1.0 / hl))) : 0.0;
    highlight = std::pow(ndoth, static_cast<double>(l.specularPower));
  }
  const float f = static_cast<float>(l.ambient + l.diffuse * diffuse);
  const float s = static_cast<float>(l.specular * highlight);
  return {std::min(1.0f, c.r * f + s), std::min(1.0f, c.g * f + s), std::min(1.0f, c.b * f + s)};
}

// The headlight case the integrators use (light at the camera, so L = V = H): the same result as
// shadeBlinnPhong(l, n, e, e, c), with the highlight's power read from a per-frame table.
struct HeadlightShader {
  static constexpr int kTable = 2048;
  Lighting lighting;
  float table[kTable + 1]; // (i / kTable)^specularPower

  void setup(const Lighting& l) {
    lighting = l;
    for (int i = 0; i <= kTable; ++i) {
      table[i] = static_cast<float>(std::pow(static_cast<double>(i) / kTable, static_cast<double>(l.specularPower)));
    }
  }
  float highlight(float ndoth) const { // linear between table entries
    const float x = ndoth * kTable;
    const int i = static_cast<int>(x);
    if (i >= kTable) return table[kTable];
    return table[i] + (x - static_cast<float>(i)) * (table[i + 1] - table[i]);
  }
  [[gnu::always_inline]] inline Rgb shade(Vec3 normal, Vec3 toEye, Rgb c) const {
    const float n[3] = {static_cast<float>(normal.x), static_cast<float>(normal.y), static_cast<float>(normal.z)};
    const float e[3] = {static_cast<float>(toEye.x), static_cast<float>(toEye.y), static_cast<float>(toEye.z)};
    return shade(n, e, c);
  }
  // Float version for the sample loops.
  [[gnu::always_inline]] inline Rgb shade(const float normal[3], const float toEye[3], Rgb c) const {
    float f, spec;
    factors(normal, toEye, f, spec);
    return apply(c, f, spec);
  }
  // The two numbers shading reduces to: colour factor (ambient + diffuse) and added highlight.
  [[gnu::always_inline]] inline void factors(const float normal[3], const float toEye[3], float& f, float& spec) const {
    const float len2 = normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2];
    float diffuse = 1.0f;
    spec = 0.0f;
    constexpr float kFlat2 = static_cast<float>(kFlatGradient * kFlatGradient);
    if (len2 > kFlat2) {
      const float ndote = normal[0] * toEye[0] + normal[1] * toEye[1] + normal[2] * toEye[2];
      float ndotl = std::fabs(ndote) / safeLength(len2, normal[0], normal[1], normal[2]); // two-sided
      ndotl = ndotl < 1.0f ? ndotl : 1.0f;
      diffuse = ndotl;
      spec = lighting.specular * highlight(ndotl);
    }
    f = lighting.ambient + lighting.diffuse * diffuse;
  }
  static Rgb apply(Rgb c, float f, float spec) {
    return {std::min(1.0f, c.r * f + spec), std::min(1.0f, c.g * f + spec), std::min(1.0f, c.b * f + spec)};
  }
};

// Opacity of Levoy's weighting at a sample with `value` and world-space gradient magnitude
// `gradient`, for a volume whose largest magnitude is `maxGradient`. A zero gradient (flat
// region, constant volume, maxGradient 0) keeps the apex opacity only at the exact value.
inline float levoyOpacity(const LevoyParams& p, float value, float gradient, float maxGradient) {
  const float d = std::fabs(value - p.baseIntensity);
  const float halfWidth = maxGradient > 0.0f && gradient > 0.0f && p.radius > 0.0f
                              ? p.radius * (gradient / maxGradient) // the ratio first: no overflow near 3e38
                              : 0.0f;
  if (!(halfWidth > 0.0f)) {
    return d == 0.0f ? p.color.a : 0.0f;
  }
  return d > halfWidth ? 0.0f : p.color.a * (1.0f - d / halfWidth);
}

} // namespace voxlab::core
