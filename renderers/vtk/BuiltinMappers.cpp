#include "vtk/BuiltinMappers.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartVolumeMapper.h>

#include <string>

#include "vtk/GpuMapper.h"
#include "vtk/RayCastMapper.h"
#include "vtk/Technique.h"

namespace voxlab {
namespace {

constexpr unsigned kProjections =
    VOXLAB_MODE_BIT(VOXLAB_MODE_COMPOSITE) | VOXLAB_MODE_BIT(VOXLAB_MODE_MIP) | VOXLAB_MODE_BIT(VOXLAB_MODE_MINIP);
constexpr unsigned kEveryMode = (1u << VOXLAB_MODE_COUNT) - 1;

template <class Mapper> vtkVolumeMapper* create(const voxlab_technique_v1*) {
  return Mapper::New(); // reference count 1, which the catalogue takes
}

// The built-ins get VoxLab's whole Technique (backProperty, reference options ...), not just
// the C fields a plugin sees; applyTechnique is what the scene has always called.
int configure(vtkVolumeMapper* mapper, const voxlab_technique_v1* c) {
  if (c->host_technique) {
    return applyTechnique(mapper, *static_cast<const Technique*>(c->host_technique), c->input) ? 1 : 0;
  }
  Technique t;
  t.mode = static_cast<core::RenderMode>(c->mode);
  t.sampleDistance = c->sample_distance;
  return applyTechnique(mapper, t, c->input) ? 1 : 0;
}

// The GPU entry's settings put back VTK 9.1's own headlight shading, one part at a time, for
// comparing with the corrected default (GpuMapper.h; measured in docs/accuracy.md).
constexpr voxlab_setting_v1 kGpuSettings[] = {
    {"vtk_ambient", "VTK's ambient term",
     "1: add the ambient coefficient regardless of the headlight's (black) ambient colour, as VTK 9.1's shader does", 0,
     0, 1},
    {"vtk_point_light", "VTK's point headlight",
     "1: light from the eye point (direction per pixel), as VTK 9.1's shader does; 0: along the camera axis", 0, 0, 1}};

int setGpuSetting(vtkVolumeMapper* mapper, const char* key, double value) {
  auto* gpu = GpuMapper::SafeDownCast(mapper);
  if (!gpu) return 0;
  const std::string k = key;
  if (k == "vtk_ambient") gpu->SetAmbientFromLight(value < 0.5);
  else if (k == "vtk_point_light") gpu->SetDirectionalHeadlight(value < 0.5);
  else return 0;
  return 1;
}

// Our entry's settings: the accuracy knobs of issue 12 that have no control of their own, so
// `voxlab render --setting` and sessions reach them (the study varies them itself).
constexpr voxlab_setting_v1 kOurSettings[] = {
    {"pre_integration", "Pre-integration",
     "1: composite through a pre-integrated segment table, Levoy through the triangle's closed-form integral "
     "(scalar path, no empty-space skipping)",
     0, 0, 1},
    {"lit_at_voxels", "Light at the voxels",
     "1: light the 8 corners' normals and interpolate the light, as VTK's fixed-point mapper does", 0, 0, 1},
    {"normals", "Normal filter", "0: central differences, 1: Sobel, 2: the reconstruction filter's own derivative", 0,
     0, 2},
    {"adaptive_step", "Adaptive step",
     "composite: split a step into up to 8 where its opacity differs from a neighbour's by more than this (0: off; "
     "scalar path)",
     0, 0, 1}};

int setOurSetting(vtkVolumeMapper* mapper, const char* key, double value) {
  auto* ours = RayCastMapper::SafeDownCast(mapper);
  if (!ours) return 0;
  Technique t = ours->GetTechnique();
  const std::string k = key;
  if (k == "pre_integration") t.preIntegration = value >= 0.5;
  else if (k == "lit_at_voxels") t.shadeAtVoxels = value >= 0.5;
  else if (k == "normals") t.gradientFilter = static_cast<core::GradientFilter>(static_cast<int>(value + 0.5));
  else if (k == "adaptive_step") t.adaptiveStep = static_cast<float>(value);
  else return 0;
  ours->SetTechnique(t);
  return 1;
}

voxlab_mapper_v1 describe(const char* id, const char* label, const char* description, unsigned modes, int cutPlane,
                          vtkVolumeMapper* (*factory)(const voxlab_technique_v1*)) {
  voxlab_mapper_v1 d{};
  d.api_version = VOXLAB_MAPPER_PLUGIN_API_VERSION;
  d.id = id;
  d.label = label;
  d.description = description;
  d.modes = modes;
  d.fallback = "composite"; // applyTechnique's answer to a mode without an equivalent
  d.cut_plane = cutPlane;
  d.create = factory;
  d.configure = configure;
  return d;
}

} // namespace

const std::vector<const voxlab_mapper_v1*>& builtinMappers() {
  // VTK 9.1's GPU mapper has an isosurface blend (ISOSURFACE_BLEND, at the property's
  // iso-surface values); the fixed-point and smart mappers project only.
  static const voxlab_mapper_v1 ours = [] {
    voxlab_mapper_v1 d = describe(mapper_id::kVoxlab, "VoxLab CPU ray caster",
                                  "voxlab::RayCastMapper (our CPU ray caster: every course mode, planned per scene)",
                                  kEveryMode, 1, create<RayCastMapper>);
    d.settings = kOurSettings;
    d.setting_count = 4;
    d.set_setting = setOurSetting;
    return d;
  }();
  static const voxlab_mapper_v1 gpu = [] {
    voxlab_mapper_v1 d = describe(mapper_id::kGpu, "VTK GPU ray cast",
                                  "vtkGPUVolumeRayCastMapper (OpenGL; llvmpipe without a GPU), headlight lit as vtkLight's",
                                  kProjections | VOXLAB_MODE_BIT(VOXLAB_MODE_ISOSURFACE), 0, create<GpuMapper>);
    d.settings = kGpuSettings;
    d.setting_count = 2;
    d.set_setting = setGpuSetting;
    return d;
  }();
  static const voxlab_mapper_v1 fixedPoint =
      describe(mapper_id::kFixedPoint, "VTK fixed-point CPU",
               "vtkFixedPointVolumeRayCastMapper (VTK's multi-threaded CPU reference)", kProjections, 0,
               create<vtkFixedPointVolumeRayCastMapper>);
  static const voxlab_mapper_v1 smart =
      describe(mapper_id::kSmart, "VTK smart", "vtkSmartVolumeMapper (picks GPU or CPU by itself)", kProjections, 0,
               create<vtkSmartVolumeMapper>);
  static const std::vector<const voxlab_mapper_v1*> all = {&ours, &gpu, &fixedPoint, &smart};
  return all;
}

} // namespace voxlab
