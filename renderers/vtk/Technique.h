#pragma once
// How one side of the view renders, beyond its vtkVolumeProperty: the mode and its parameters.
// Our mapper honours all of it; VTK's mappers get their nearest equivalent (blend mode and
// sample distance) and ignore the rest.
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include "core/ReferenceRender.h"
#include "core/RenderParams.h"

class vtkImageData;
class vtkVolumeMapper;

namespace voxlab {

using Rgb = std::array<float, 3>;

// What the iso and Levoy modes draw on one side of the cutting plane. The defaults derive
// everything from that side's transfer function.
struct SideLook {
  float isoValue = std::numeric_limits<float>::quiet_NaN(); // NaN: where opacity reaches half its peak
  std::optional<Rgb> isoColor;   // empty: the transfer function's colour at the iso value
  float levoyBase = std::numeric_limits<float>::quiet_NaN(); // apex intensity; NaN: the iso value
  float levoyRadiusFraction = 0.05f; // of the value range
  std::optional<Rgb> levoyColor; // empty: the transfer function's colour at the apex
  float levoyOpacity = 0.5f;     // at the apex, per unit distance
};

struct Technique {
  core::RenderMode mode = core::RenderMode::Composite;
  SideLook front;
  bool refineIsoHit = true;
  double sampleDistance = 0.0;       // world units; 0: half the smallest voxel spacing (every mapper)
  bool interactiveAdjust = true;     // coarser image and step while the camera moves
  int interactiveImageFactor = 2;
  double interactiveStepFactor = 2.0;
  float earlyTerminationAlpha = core::kDefaultEarlyTerminationAlpha;
  bool skipEmptySpace = true;
  int threads = 0; // our mapper's worker threads; 0: all cores
  // Clipping planes (every mapper, through vtkAbstractMapper's): origin xyz then normal xyz, the
  // half-space the normal points into is kept. The slab around the cutting plane is two.
  std::vector<std::array<double, 6>> clippingPlanes;
  // Cutting plane (our mapper only): the side the normal points to keeps `mode` and `front`.
  bool cutPlane = false;
  double planePoint[3] = {0, 0, 0};  // world
  double planeNormal[3] = {0, 0, 1};
  core::RenderMode backMode = core::RenderMode::Composite;
  SideLook back;
  // Colour, opacity and shading behind the plane; null: the volume's own property.
  vtkSmartPointer<vtkVolumeProperty> backProperty;
  // Crop box (every mapper, through vtkVolumeMapper's cropping API): only the sub-volume within
  // these world-coordinate bounds (xmin, xmax, ymin, ymax, zmin, zmax) renders.
  bool cropping = false;
  double croppingPlanes[6] = {0, 0, 0, 0, 0, 0};
  // Accuracy knobs (issue 5), our mapper only. Empty interpolation: the property's type.
  std::optional<core::Interpolation> interpolation;
  core::GradientFilter gradientFilter = core::GradientFilter::Central;
  bool opacityCorrection = true;
  bool jitter = false;
  bool preIntegration = false; // composite through a pre-integrated table, Levoy through its integral
  bool shadeAtVoxels = false;  // light the cell's corners and interpolate (core::RenderParams)
  float adaptiveStep = 0.0f;   // composite: the opacity change that splits a step (core::RenderParams), 0: off
  // Render the converged reference image instead of the fast one (core/ReferenceRender.h):
  // slow, for the accuracy study and the window's reference button.
  bool reference = false;
  int referenceSupersample = core::ReferenceOptions{}.supersample;
  double referenceStepScale = core::ReferenceOptions{}.stepScale;
  std::function<double(double, double, double)> referenceField; // exact field, index space
  std::function<bool(double)> referenceProgress;                 // fraction done; false cancels
  // Settings of the side's mapper by key (MapperEntry::settings), e.g. a plugin's; a key the
  // mapper lacks is ignored.
  std::vector<std::pair<std::string, double>> mapperSettings;
};

// The step every mapper takes along a ray for this technique and input, in world units: the
// technique's sampleDistance when set, else half the smallest voxel spacing (1 without an
// input). Our mapper's frames and VTK's mappers' sample distances both come from here, so the
// two sides of a comparison take the same samples unless the user sets them apart.
double effectiveSampleDistance(const Technique& technique, vtkImageData* input);

// Applies what a mapper understands of the technique, with VTK's mappers stepping at
// effectiveSampleDistance(technique, input). Returns false when the mapper has no equivalent
// for the mode (e.g. the slicer or Levoy on VTK's mappers) and renders composite.
bool applyTechnique(vtkVolumeMapper* mapper, const Technique& technique, vtkImageData* input);

// VTK's GPU isosurface reads its value from the property's iso-surface values; without one it
// draws nothing (measured: a blank frame). For an iso technique this sets the technique's value,
// or the one our mapper derives (autoIsoValue), so both sides cross the same surface.
void applyIsoValue(vtkVolumeProperty* property, const Technique& technique, vtkImageData* input);

// Sets the technique's clipping planes on the mapper (replacing those it had); VTK's mappers
// honour them natively, ours reads them as VTK's (RayCastMapperFrame).
void applyClippingPlanes(vtkVolumeMapper* mapper, const Technique& technique);

// What a side of the view shows in its corner: the mapper, the mode it actually renders and its
// step, e.g. "VTK fixed-point CPU · composite · step 0.479". `label` is the catalogue's name.
std::string describeSide(const std::string& label, vtkVolumeMapper* mapper, const Technique& technique,
                         vtkImageData* input);

} // namespace voxlab
