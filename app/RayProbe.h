#pragma once
// The window's ray probe: what our mapper sampled along the ray of one pixel of the last frame
// (value, opacity, accumulated colour and alpha), in a form the plot widget needs, and a reason
// when a side cannot be probed (VTK's mappers do not expose their samples).
#include <string>
#include <vector>

#include "vtk/ComparisonScene.h"

namespace voxlab {

struct ProbePoint {
  double t = 0.0;                   // along the ray, world units from the camera side
  float value = 0.0f;               // the reconstructed scalar
  float opacity = 0.0f;             // the transfer function's (step-corrected) opacity there
  float r = 0.0f, g = 0.0f, b = 0.0f; // accumulated colour, premultiplied
  float a = 0.0f;                   // accumulated alpha
};

struct ProbeResult {
  bool available = false; // false: `why` says why (a VTK mapper, no frame yet)
  std::string why;
  std::vector<ProbePoint> samples; // empty when the ray misses the volume
};

// Probes side `side` at pixel (x, y) of that side's renderer, origin bottom-left.
ProbeResult probeSide(ComparisonScene& scene, Side side, int x, int y);

// Which side's renderer holds window display pixel (x, y) (origin bottom-left), and the pixel
// within it; false outside both.
bool sideAtDisplayPixel(ComparisonScene& scene, int x, int y, Side& side, int& localX, int& localY);

} // namespace voxlab
