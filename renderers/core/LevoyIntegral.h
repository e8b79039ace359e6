#pragma once
// Levoy's weighting pre-integrated along a ray segment (issue 12 item 3): the exact opacity of a
// segment whose value runs linearly from its front sample's to its back sample's, for a triangle
// of fixed half-width (the segment's ends' mean gradient sets it). Where the point-sampled path
// takes the triangle's opacity at one value per step, and so can step over a thin boundary whose
// values it brackets, this integrates everything the values sweep through.
//
// With x = (v - base) / halfWidth and the apex opacity A (per unit distance), a sample's
// extinction per unit distance is tau(x) = -ln(1 - A max(0, 1 - |x|)): the opacity-per-unit
// convention of the point-sampled path (1 - (1 - a)^(length / unit)). Its integral over x has a
// closed form, so no table is built: on a rising or falling edge, with t = 1 - |x|,
//   H(t) = integral_0^t -ln(1 - A s) ds = (1 - A t) ln(1 - A t) / A + t.
namespace voxlab::core {

struct LevoyIntegral {
  // G(x) = integral from -infinity to x of tau: 0 below -1, 2 H(1) above 1.
  static double cumulative(double x, double apex);
  // The mean of tau over the segment from xFront to xBack (tau itself where they coincide).
  static double meanExtinction(double xFront, double xBack, double apex);
  // The segment's opacity: 1 - exp(-mean tau * exponent), exponent = length / unit distance
  // (1 without opacity correction, as the point-sampled path takes it).
  static float segmentOpacity(float front, float back, float base, float halfWidth, float apex, double exponent);
};

} // namespace voxlab::core
