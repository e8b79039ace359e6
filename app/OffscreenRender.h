#pragma once
// Renders one frame of a volume offscreen (X/GLX, so under Xvfb when there is no display) with
// one mapper, or two side by side, and writes it as PNG. Used by `voxlab render`, the
// window's large screenshots and the tests.
#include <cstddef>
#include <string>
#include <vector>

#include "core/RenderStats.h"

#include "VolumeLoader.h"
#include "vtk/BuiltinMappers.h"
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
  std::string leftMapper = mapper_id::kGpu;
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
  // Frames/s the window asks of its mappers, as VTK's interactor does while the camera moves
  // (our mapper then renders its coarse frame, fixed-point adjusts its sampling). 0: still
  // frames at full quality.
  double desiredUpdateRate = 0.0;
};

struct OffscreenResult {
  bool ok = false;
  std::string error;
  double firstFrameMs[2] = {0, 0};  // includes uploading the volume / building caches
  double medianFrameMs[2] = {0, 0}; // of the timed frames
  RgbImage image;
  std::string plan[2]; // render plans of our mapper's sides, empty for VTK's mappers
  // Every timed frame of each side in order: both sides render in each window frame, left then
  // right, so the two mappers' frames interleave (A B A B) after the first.
  std::vector<double> frameMs[2];
  double step[2] = {0, 0};  // world units each side stepped at (effectiveSampleDistance)
  std::string label[2];     // each side's corner label: mapper, mode, step
  core::RenderStats stats[2];       // our mapper's last frame; zero for VTK's mappers
  std::size_t derivedBytes[2] = {0, 0}; // what our mapper derived from the volume; 0 for VTK's
};

OffscreenResult renderOffscreen(const LoadedVolume& volume, vtkVolumeProperty* property,
                                const OffscreenRequest& request);

// Reset + orbit used by both the CLI and the window so that the same numbers give the same view.
void placeCamera(ComparisonScene& scene, const LoadedVolume& volume, const CameraMove& move);

} // namespace voxlab
