#pragma once
// How one side of the view renders, beyond the shared vtkVolumeProperty: the mode and its
// parameters. Our mapper honours all of it; VTK's mappers get their nearest equivalent (blend
// mode and sample distance) and ignore the rest.
#include <cmath>
#include <limits>

#include "core/RenderParams.h"

class vtkVolumeMapper;

namespace voxlab {

struct Technique {
  core::RenderMode mode = core::RenderMode::Composite;
  float isoValue = std::numeric_limits<float>::quiet_NaN(); // NaN: where opacity reaches half its peak
  bool refineIsoHit = true;
  float levoyRadiusFraction = 0.05f; // of the value range
  double sampleDistance = 0.0;       // world units; 0: half the smallest voxel spacing
  bool interactiveAdjust = true;     // coarser image and step while the camera moves
  int interactiveImageFactor = 2;
  double interactiveStepFactor = 2.0;
  float earlyTerminationAlpha = 0.99f;
  bool skipEmptySpace = true;
  // Cutting plane (our mapper only): the side the normal points to keeps `mode`.
  bool cutPlane = false;
  double planePoint[3] = {0, 0, 0};  // world
  double planeNormal[3] = {0, 0, 1};
  core::RenderMode backMode = core::RenderMode::Composite;
};

// Applies what a mapper understands of the technique. Returns false when the mapper has no
// equivalent for the mode (e.g. the slicer or Levoy on VTK's mappers) and renders composite.
bool applyTechnique(vtkVolumeMapper* mapper, const Technique& technique);

} // namespace voxlab
