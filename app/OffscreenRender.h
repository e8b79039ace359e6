#pragma once
// Renders one frame of a volume offscreen (X/GLX, so under Xvfb when there is no display) with
// one mapper, or two side by side, and writes it as PNG. Used by `voxlab render`, the
// window's large screenshots and the tests.
#include <string>

#include "VolumeLoader.h"
#include "vtk/ComparisonScene.h"
#include "vtk/ImageCapture.h"

class vtkCamera;
class vtkRenderWindow;
class vtkVolumeProperty;

namespace voxlab {

struct CameraMove {
  double azimuth = 0.0;   // degrees about the view-up axis, after the reset
  double elevation = 0.0; // degrees about the horizontal axis
  double zoom = 1.0;      // > 1 moves closer
};

struct OffscreenRequest {
  std::string leftMapper = "gpu";
  std::string rightMapper; // empty: a single view
  int width = 800;
  int height = 600;
  CameraMove move;
  vtkCamera* camera = nullptr; // when set, copied instead of reset + move
  int timedFrames = 3;         // frames after the first, timed for the median
  bool labels = true;
  Technique technique[2]; // left, right
  vtkVolumeProperty* rightProperty = nullptr; // null: the right side renders with `property` too
  // An offscreen window to render into (resized to the request), kept by the caller: many
  // renders in one process then share one X connection and GL context instead of opening one
  // each (Xvfb refuses connections after a hundred or so). Null: a window of its own.
  vtkRenderWindow* window = nullptr;
};

struct OffscreenResult {
  bool ok = false;
  std::string error;
  double firstFrameMs[2] = {0, 0};  // includes uploading the volume / building caches
  double medianFrameMs[2] = {0, 0}; // of the timed frames
  RgbImage image;
  std::string plan[2]; // render plans of our mapper's sides, empty for VTK's mappers
};

OffscreenResult renderOffscreen(const LoadedVolume& volume, vtkVolumeProperty* property,
                                const OffscreenRequest& request);

// Reset + orbit used by both the CLI and the window so that the same numbers give the same view.
void placeCamera(ComparisonScene& scene, const LoadedVolume& volume, const CameraMove& move);

} // namespace voxlab
