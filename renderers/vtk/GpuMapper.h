#pragma once
// VTK's GPU ray caster (vtkOpenGLGPUVolumeRayCastMapper) as the catalogue's "gpu" entry, with its
// headlight lit the way a vtkLight headlight is defined and the way VTK's CPU mapper and ours light
// it. VTK 9.1's shader departs from that in two places when the renderer has only its default
// headlight (lighting complexity 1, vtkVolumeShaderComposer.h, ComputeLightingDeclaration):
//  * it adds the property's ambient coefficient times the sample colour and ignores the light's
//    ambient colour ("for now as it is causing the old mapper tests to fail"); the headlight's
//    ambient colour is black, so vtkFixedPointVolumeRayCastMapper (Ka x light ambient colour,
//    vtkEncodedGradientShader) and ours (RayCastMapper::ReadLights) add no ambient term at all;
//  * it treats the headlight as a point light at the eye (L = normalize(eye - ray entry), per
//    pixel), where vtkLight's headlight is directional (L = the camera axis, for every pixel).
// Both are corrected by two fragment-shader replacements (vtkOpenGLShaderProperty, VTK's supported
// customisation hook) on the volume this mapper renders, so that the same property and light give
// the same image model on every side. Everything else (sampling, opacity correction, transfer
// tables, central-difference gradients, compositing) is VTK's own. docs/accuracy.md, section
// "VTK's GPU mapper: configuration and remaining error", has the measurements.
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkWeakPointer.h>

class vtkVolume;

namespace voxlab {

class GpuMapper : public vtkOpenGLGPUVolumeRayCastMapper {
public:
  static GpuMapper* New();
  vtkTypeMacro(GpuMapper, vtkOpenGLGPUVolumeRayCastMapper)

  // Each correction on its own (the catalogue's settings vtk_ambient and vtk_point_light set
  // them to VTK's own behaviour): true (default) corrects, false renders as VTK 9.1 ships.
  void SetAmbientFromLight(bool on);
  bool GetAmbientFromLight() const { return this->AmbientFromLight; }
  void SetDirectionalHeadlight(bool on);
  bool GetDirectionalHeadlight() const { return this->DirectionalHeadlight; }

protected:
  GpuMapper() = default;
  ~GpuMapper() override;
  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;

private:
  GpuMapper(const GpuMapper&) = delete;
  void operator=(const GpuMapper&) = delete;
  void Patch(vtkVolume* vol);
  void Unpatch();

  bool AmbientFromLight = true;
  bool DirectionalHeadlight = true;
  vtkWeakPointer<vtkVolume> Patched; // the volume whose shader property holds our replacements
};

} // namespace voxlab
