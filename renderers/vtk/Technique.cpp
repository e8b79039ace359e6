#include "vtk/Technique.h"

#include "vtk/RayCastMapper.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkVolumeMapper.h>

namespace voxlab {

bool applyTechnique(vtkVolumeMapper* mapper, const Technique& t) {
  if (auto* ours = RayCastMapper::SafeDownCast(mapper)) {
    ours->SetTechnique(t);
    return true;
  }
  bool equivalent = true;
  switch (t.mode) {
  case core::RenderMode::Mip: mapper->SetBlendModeToMaximumIntensity(); break;
  case core::RenderMode::MinIp: mapper->SetBlendModeToMinimumIntensity(); break;
  case core::RenderMode::Composite: mapper->SetBlendModeToComposite(); break;
  case core::RenderMode::Isosurface:
    // Only the GPU mapper has an isosurface blend; it reads the value from the property's
    // iso-surface values, which the caller sets.
    if (vtkGPUVolumeRayCastMapper::SafeDownCast(mapper)) {
      mapper->SetBlendModeToIsoSurface();
    } else {
      mapper->SetBlendModeToComposite();
      equivalent = false;
    }
    break;
  default: mapper->SetBlendModeToComposite(); equivalent = false; break;
  }
  if (t.sampleDistance > 0) {
    if (auto* fp = vtkFixedPointVolumeRayCastMapper::SafeDownCast(mapper)) {
      fp->SetSampleDistance(static_cast<float>(t.sampleDistance));
      fp->SetAutoAdjustSampleDistances(t.interactiveAdjust ? 1 : 0);
    } else if (auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(mapper)) {
      gpu->SetSampleDistance(static_cast<float>(t.sampleDistance));
      gpu->SetAutoAdjustSampleDistances(t.interactiveAdjust ? 1 : 0);
    }
  }
  return equivalent;
}

} // namespace voxlab
