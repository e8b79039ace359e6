#pragma once
// What the window's comparison dock computes, with no widget in sight: both sides of the
// current scene rendered offscreen at one side's size (still quality, no labels, with timed
// frames on request), the converged reference of one side's settings, and the metrics and heat
// map of one image against another. The dock only displays what these return.
#include <functional>
#include <string>
#include <vector>

#include "OffscreenRender.h"
#include "core/ImageMetrics.h"
#include "vtk/ImageCapture.h"
#include "vtk/Technique.h"

class vtkCamera;
class vtkVolumeProperty;

namespace voxlab {

// How one side renders: its mapper id, technique and property (not owned).
struct ComparedSide {
  std::string mapper = mapper_id::kVoxlab;
  Technique technique;
  vtkVolumeProperty* property = nullptr;
};

struct SidesRequest {
  ComparedSide sides[2];       // left, right
  vtkCamera* camera = nullptr; // copied; required
  int width = 0;               // of one side, in pixels
  int height = 0;
  int timedFrames = 0; // frames after the first (warm-up) frame, for the median
};

struct SidesResult {
  bool ok = false;
  std::string error;
  RgbImage image[2];
  double firstFrameMs[2] = {0, 0};
  double medianFrameMs[2] = {0, 0}; // of the timed frames; the first frame's time without any
  int timedFrames = 0;
};

// Renders both sides in one offscreen window of 2 * width x height and splits it.
SidesResult renderSides(const LoadedVolume& volume, const SidesRequest& request);

struct ReferenceRequest {
  ComparedSide side; // its technique's mode, plane and looks; the mapper is always ours
  vtkCamera* camera = nullptr;
  int width = 0;
  int height = 0;
  int supersample = core::ReferenceOptions{}.supersample; // rays per pixel along each axis
  double stepScale = core::ReferenceOptions{}.stepScale;  // of the side's step
  std::function<bool(double)> progress; // fraction done, on the calling thread; false cancels
};

struct ReferenceResult {
  bool ok = false;
  bool cancelled = false;
  std::string error;
  RgbImage image;
  double ms = 0.0;
};

// Our mapper's converged reference of the side's scene (Technique::reference). For a generated
// Marschner-Lobb volume it samples the exact analytic field. Slow: seconds to minutes.
ReferenceResult renderReference(const LoadedVolume& volume, const ReferenceRequest& request);

struct DifferenceResult {
  bool ok = false;
  std::string error;
  core::ImageComparison metrics;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> heat; // RGB, rows bottom to top like RgbImage
  float largest = 0.0f;           // largest per-pixel difference in the chosen mode
};

// Metrics of a against b over RGB, and the per-pixel difference coloured over [0, heatMax].
DifferenceResult compareRgbImages(const RgbImage& a, const RgbImage& b, core::DifferenceMode mode,
                                  float heatMax);

// The left `leftWidth` columns or the rest of an image.
RgbImage cropColumns(const RgbImage& image, int x0, int width);

} // namespace voxlab
