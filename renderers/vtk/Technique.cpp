#include "vtk/Technique.h"

#include "vtk/RayCastMapper.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkContourValues.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkVolumeMapper.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace voxlab {

double effectiveSampleDistance(const Technique& t, vtkImageData* input) {
  if (t.sampleDistance > 0) return t.sampleDistance;
  double spacing[3] = {1, 1, 1};
  if (input) input->GetSpacing(spacing);
  const double minSpacing = std::min({std::fabs(spacing[0]), std::fabs(spacing[1]), std::fabs(spacing[2])});
  return 0.5 * (minSpacing > 0 ? minSpacing : 1.0);
}

bool applyTechnique(vtkVolumeMapper* mapper, const Technique& t, vtkImageData* input) {
  if (auto* ours = RayCastMapper::SafeDownCast(mapper)) {
    ours->SetTechnique(t); // BuildParams steps at effectiveSampleDistance(t, its input)
    return true;
  }
  bool equivalent = true;
  switch (t.mode) {
  case core::RenderMode::Mip: mapper->SetBlendModeToMaximumIntensity(); break;
  case core::RenderMode::MinIp: mapper->SetBlendModeToMinimumIntensity(); break;
  case core::RenderMode::Composite: mapper->SetBlendModeToComposite(); break;
  case core::RenderMode::Isosurface:
    // Only the GPU mapper has an isosurface blend; it reads the value from the property's
    // iso-surface values (applyIsoValue, which the scene calls).
    if (vtkGPUVolumeRayCastMapper::SafeDownCast(mapper)) {
      mapper->SetBlendModeToIsoSurface();
    } else {
      mapper->SetBlendModeToComposite();
      equivalent = false;
    }
    break;
  default: mapper->SetBlendModeToComposite(); equivalent = false; break;
  }
  const auto step = static_cast<float>(effectiveSampleDistance(t, input));
  if (auto* fp = vtkFixedPointVolumeRayCastMapper::SafeDownCast(mapper)) {
    // Still frames step at SampleDistance; with auto-adjust on, frames while the camera moves
    // step at InteractiveSampleDistance, which gets our interactive factor.
    fp->SetSampleDistance(step);
    fp->SetInteractiveSampleDistance(static_cast<float>(step * std::max(1.0, t.interactiveStepFactor)));
    fp->SetAutoAdjustSampleDistances(t.interactiveAdjust ? 1 : 0);
  } else if (auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(mapper)) {
    // With auto-adjust on, VTK 9.1's GPU mapper ignores SampleDistance and steps at the smallest
    // world spacing (vtkOpenGLGPUVolumeRayCastMapper::vtkInternal::UpdateSamplingDistance), a
    // whole voxel: off, so that it takes the same samples as the other side.
    gpu->SetSampleDistance(step);
    gpu->SetAutoAdjustSampleDistances(0);
  } else if (auto* smart = vtkSmartVolumeMapper::SafeDownCast(mapper)) {
    // Passes SampleDistance to the mapper it picks; its own interactive switch turns the GPU
    // mapper's auto-adjust on only while the camera moves.
    smart->SetSampleDistance(step);
    smart->SetAutoAdjustSampleDistances(0);
    smart->SetInteractiveAdjustSampleDistances(t.interactiveAdjust ? 1 : 0);
  }
  return equivalent;
}

void applyClippingPlanes(vtkVolumeMapper* mapper, const Technique& t) {
  if (!mapper) return;
  if (t.clippingPlanes.empty()) {
    if (mapper->GetClippingPlanes() && mapper->GetClippingPlanes()->GetNumberOfItems() > 0) mapper->RemoveAllClippingPlanes();
    return;
  }
  vtkNew<vtkPlaneCollection> planes;
  for (const auto& c : t.clippingPlanes) {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(c[0], c[1], c[2]);
    plane->SetNormal(c[3], c[4], c[5]);
    planes->AddItem(plane);
  }
  mapper->SetClippingPlanes(planes);
}

void applyIsoValue(vtkVolumeProperty* property, const Technique& t, vtkImageData* input) {
  if (!property || t.mode != core::RenderMode::Isosurface) return;
  double range[2] = {0, 1};
  if (input && input->GetPointData()->GetScalars()) input->GetPointData()->GetScalars()->GetRange(range, 0);
  const double iso = std::isnan(t.front.isoValue) ? autoIsoValue(property, range[0], range[1]) : t.front.isoValue;
  vtkContourValues* values = property->GetIsoSurfaceValues();
  if (values->GetNumberOfContours() != 1 || values->GetValue(0) != iso) {
    values->SetNumberOfContours(1);
    values->SetValue(0, iso);
  }
}

namespace {
const char* blendName(int blend) {
  switch (blend) {
  case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND: return "mip";
  case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND: return "minip";
  case vtkVolumeMapper::ISOSURFACE_BLEND: return "iso";
  case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND: return "average";
  case vtkVolumeMapper::ADDITIVE_BLEND: return "additive";
  default: return "composite";
  }
}
} // namespace

std::string describeSide(const std::string& label, vtkVolumeMapper* mapper, const Technique& t,
                         vtkImageData* input) {
  const char* mode = RayCastMapper::SafeDownCast(mapper) || !mapper ? core::modeName(t.mode)
                                                                     : blendName(mapper->GetBlendMode());
  char step[32];
  std::snprintf(step, sizeof step, "%.3g", effectiveSampleDistance(t, input));
  return label + " \u00b7 " + mode + " \u00b7 step " + step;
}

} // namespace voxlab
