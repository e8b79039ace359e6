#include "SceneSnapshot.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

namespace voxlab {

vtkSmartPointer<vtkVolumeProperty> copyProperty(vtkVolumeProperty* property) {
  if (!property) return nullptr;
  auto copy = vtkSmartPointer<vtkVolumeProperty>::New();
  copy->DeepCopy(property);
  return copy;
}

SceneSnapshot snapshotScene(const LoadedVolume& volume, vtkCamera* camera, vtkVolumeProperty* left,
                            vtkVolumeProperty* right, const Technique& leftTechnique, const Technique& rightTechnique) {
  SceneSnapshot s;
  s.volume = volume;
  if (volume.image) {
    // The range is cached on the shared scalars here, so the worker only ever reads it.
    if (vtkDataArray* scalars = volume.image->GetPointData()->GetScalars()) {
      double range[2];
      scalars->GetRange(range, 0);
    }
    s.volume.image = vtkSmartPointer<vtkImageData>::New();
    s.volume.image->ShallowCopy(volume.image);
  }
  if (camera) {
    s.camera = vtkSmartPointer<vtkCamera>::New();
    s.camera->DeepCopy(camera);
  }
  s.property[0] = copyProperty(left);
  s.property[1] = copyProperty(right);
  s.technique[0] = leftTechnique;
  s.technique[1] = rightTechnique;
  for (Technique& t : s.technique) t.backProperty = copyProperty(t.backProperty);
  return s;
}

} // namespace voxlab
