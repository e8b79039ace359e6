#pragma once
// What the docks edit besides the transfer functions, as plain values: one side's render
// settings, the cutting plane, and the Levoy triangle helpers. No widget and no VTK object.
#include <string>

#include "vtk/BuiltinMappers.h"
#include "vtk/Technique.h"

namespace voxlab {

struct ShadingSettings {
  bool enabled = false;
  double ambient = core::kDefaultAmbient, diffuse = core::kDefaultDiffuse, specular = core::kDefaultSpecular,
         specularPower = core::kDefaultSpecularPower;
  bool operator==(const ShadingSettings& o) const {
    return enabled == o.enabled && ambient == o.ambient && diffuse == o.diffuse &&
           specular == o.specular && specularPower == o.specularPower;
  }
};

// Which transfer function a side of the cutting plane uses.
enum class TransferChoice { Front = 0, Back = 1 };

struct SideSettings {
  std::string mapper = mapper_id::kVoxlab; // defaultMapper(0)
  core::RenderMode mode = core::RenderMode::Composite;
  ShadingSettings shading;
  bool linearInterpolation = true;
  double stepVoxels = 0.0; // sample step in voxels of the smallest spacing; 0: the mapper's default
  bool interactive = true;
  int interactiveImageFactor = 2;
  double interactiveStepFactor = 2.0;
  int threads = 0; // 0: all cores
  SideLook front;  // iso and Levoy parameters in front of the plane (everywhere when it is off)
  core::RenderMode backMode = core::RenderMode::Composite;
  SideLook back;
  TransferChoice frontTransfer = TransferChoice::Front;
  TransferChoice backTransfer = TransferChoice::Back;
};

// The cutting plane through the volume centre, moved `offset` world units along its normal.
struct CutPlaneSettings {
  bool enabled = false;
  double normal[3] = {0, 0, 1};
  double offset = 0.0;
  // Sets a normalised normal; false (and no change) for a zero vector.
  bool setNormal(double x, double y, double z);
  bool operator==(const CutPlaneSettings& o) const;
};

// The crop box (issue 11, item 6): the part of the volume both sides render, as bounds in the
// data's world coordinates (xmin, xmax, ymin, ymax, zmin, zmax), which is what
// vtkVolumeMapper's cropping region planes take. It starts as the volume's bounds.
struct CropBox {
  bool enabled = false;
  double bounds[6] = {0, 0, 0, 0, 0, 0};
  // Each min below its max, and the box within `volume` (bounds as above, to a rounding error).
  bool fits(const double volume[6]) const;
  void reset(const double volume[6]); // the whole volume, `enabled` unchanged
  bool operator==(const CropBox& o) const;
  bool operator!=(const CropBox& o) const { return !(*this == o); }
};

// The Levoy triangle of one side, clamped to what the mapper can draw: the apex inside the data
// range, the radius a fraction in (0, 1] of it, colour and opacity within [0, 1].
void setLevoyApex(SideLook& look, double value, double lo, double hi);
void setLevoyRadius(SideLook& look, double fraction);
void setLevoyColor(SideLook& look, const Rgb& color, double opacity);

bool operator==(const SideLook& a, const SideLook& b);
bool operator==(const SideSettings& a, const SideSettings& b);

} // namespace voxlab
