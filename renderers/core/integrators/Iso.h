#pragma once
#include "core/BrickWalk.h"
#include "core/SampleGrid.h"
#include "core/integrators/FrameContext.h"

namespace voxlab::core {

// Where the ray first crosses the iso value within [t0, t1]: samples at t0 + k dt and t1; a
// sign change between two samples (or a sample exactly at the value) brackets the crossing,
// which regula falsi alternated with bisection then refines (when IsoParams::refineHit) to far
// below 1e-3 voxel. Returns false when there is no crossing.
template <class S>
bool findIsoCrossing(const S& s, const FrameContext& f, const SideContext& sc, const Ray& ray,
                     double t0, double t1, double& tHit) {
  const IsoParams& iso = sc.params->iso;
  const double dt = f.step;
  const detail::EndpointGrid grid(t0, t1, dt);
  double tPrev = t0;
  float fPrev = 0.0f;
  bool havePrev = false;
  auto valueAt = [&](double t) {
    const Vec3 p = ray.at(t);
    return s(p.x, p.y, p.z) - iso.value;
  };
  for (long long k = 0; k <= grid.last(); ++k) {
    const double t = grid.at(k);
    const float fv = valueAt(t);
    const bool crossed = havePrev && ((fPrev < 0.0f && fv > 0.0f) || (fPrev > 0.0f && fv < 0.0f));
    if (!crossed && sc.skip && !sc.visible[detail::brickAt(*f.bricks, ray.at(t))]) {
      // The whole brick lies on one side of the iso value, and so does its exit face: restart
      // the bracket there so a crossing just past the face is not missed. (A crossing between
      // the previous sample and this one, just before the face, is handled below first.)
      const double exit = std::min(t1, detail::brickExit(ray, ray.at(t), *f.bricks, t, detail::inverse(ray.direction)));
      const long long next = static_cast<long long>(std::floor((exit - t0) / dt));
      if (next > k) {
        tPrev = exit;
        fPrev = valueAt(exit);
        havePrev = !std::isnan(fPrev);
        k = next;
        continue;
      }
    }
    if (fv == 0.0f) {
      tHit = t;
      return true;
    }
    if (crossed) {
      if (!iso.refineHit) {
        tHit = t;
        return true;
      }
      double a = tPrev, b = t;
      float fa = fPrev;
      for (int it = 0; it < 40 && (b - a) > 1e-9 * dt; ++it) {
        const float fb = valueAt(b);
        double m = it % 2 == 0 ? a + (b - a) * (fa / (fa - fb)) : 0.5 * (a + b);
        if (!(m > a && m < b)) m = 0.5 * (a + b);
        const float fm = valueAt(m);
        if (fm == 0.0f) {
          a = b = m;
          break;
        }
        if ((fm < 0.0f) == (fa < 0.0f)) {
          a = m;
          fa = fm;
        } else {
          b = m;
        }
      }
      tHit = 0.5 * (a + b);
      return true;
    }
    havePrev = !std::isnan(fv); // no crossing through a NaN
    tPrev = t;
    fPrev = fv;
  }
  return false;
}

// First crossing of the iso value, refined between the two samples that bracket it.
template <class S, bool Shade>
void isoSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const IsoParams& iso = sc.params->iso;
  double tHit = t0;
  if (!findIsoCrossing(s, f, sc, ray, t0, t1, tHit)) return;
  const Vec3 p = ray.at(tHit);
  const Rgb c = detail::shaded<S, Shade>(s, f, sc, ray, s.locate(p.x, p.y, p.z), Rgb{iso.r, iso.g, iso.b});
  acc.under(c.r, c.g, c.b, 1.0f);
}

} // namespace voxlab::core
