#include "vtk/GpuMapper.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLShaderProperty.h>
#include <vtkVolume.h>

namespace voxlab {

vtkStandardNewMacro(GpuMapper);

namespace {
// Exact lines of VTK 9.1's headlight shading (one volume input). Other light setups compose other
// code: the replacements then match nothing and change nothing.
struct Replacement {
  const char* original;
  const char* replacement;
};
constexpr Replacement kReplacements[] = {
    // Ambient: Ka x the light's ambient colour, as the CPU mappers and VTK's multi-light path.
    {"finalColor.xyz = in_ambient[component] * color.rgb +",
     "finalColor.xyz = in_ambient[component] * in_lightAmbientColor[0] * color.rgb +"},
    // Direction: the headlight is directional, along the camera axis towards the eye (view
    // space +z taken to the volume's data space); the half vector still uses each ray's own
    // direction to the eye (g_vdir), as the reference does.
    {"g_ldir[0] = normalize(g_lightPosObj[0].xyz - ip_vertexPos);",
     "g_ldir[0] = normalize((in_inverseVolumeMatrix[0] * in_inverseModelViewMatrix * vec4(0.0, 0.0, 1.0, 0.0)).xyz);"},
};
} // namespace

GpuMapper::~GpuMapper() { this->Unpatch(); }

void GpuMapper::SetAmbientFromLight(bool on) {
  if (on == this->AmbientFromLight) return;
  this->AmbientFromLight = on;
  this->Unpatch(); // the next frame patches with the new set
  this->Modified();
}

void GpuMapper::SetDirectionalHeadlight(bool on) {
  if (on == this->DirectionalHeadlight) return;
  this->DirectionalHeadlight = on;
  this->Unpatch();
  this->Modified();
}

void GpuMapper::Patch(vtkVolume* vol) {
  if (this->Patched == vol) return;
  this->Unpatch();
  auto* sp = vtkOpenGLShaderProperty::SafeDownCast(vol->GetShaderProperty());
  if (!sp) return;
  // replaceFirst = false: applied after VTK's own substitutions, on the composed source.
  const bool wanted[2] = {this->AmbientFromLight, this->DirectionalHeadlight};
  for (int i = 0; i < 2; ++i) {
    if (wanted[i]) sp->AddFragmentShaderReplacement(kReplacements[i].original, false, kReplacements[i].replacement, false);
  }
  this->Patched = vol;
}

void GpuMapper::Unpatch() {
  vtkVolume* vol = this->Patched;
  this->Patched = nullptr;
  if (!vol) return;
  // A volume that changes mapper (to the smart mapper, whose GPU path reads the same shader
  // property) renders with VTK's shader again.
  if (auto* sp = vtkOpenGLShaderProperty::SafeDownCast(vol->GetShaderProperty())) {
    for (const Replacement& r : kReplacements) sp->ClearFragmentShaderReplacement(r.original, false);
  }
}

void GpuMapper::GPURender(vtkRenderer* ren, vtkVolume* vol) {
  if (vol && (this->AmbientFromLight || this->DirectionalHeadlight)) {
    this->Patch(vol);
  } else {
    this->Unpatch();
  }
  this->Superclass::GPURender(ren, vol);
}

} // namespace voxlab
