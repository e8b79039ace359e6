#pragma once
// The accuracy study's cut-plane scene: a plane through the volume's centre facing away from
// the camera, composite on its far side and nothing on the near side, so the image shows the
// cut face. Our mapper renders it with its cutting plane (the near side composites through a
// transparent copy of the property), VTK's mappers with a clipping plane that keeps the same
// half-space, and the reference with the same cutting plane as ours.
#include <string>

#include <vtkSmartPointer.h>

#include "VolumeLoader.h"
#include "vtk/Technique.h"

class vtkCamera;
class vtkRenderWindow;
class vtkVolumeProperty;

namespace voxlab {

struct StudyPlane {
  double point[3] = {0, 0, 0};  // world
  double normal[3] = {0, 0, 1}; // unit; the kept half-space is the side it points to
  vtkSmartPointer<vtkVolumeProperty> transparent; // the removed side's property: opacity 0 everywhere
};

// The plane through the centre of the volume's bounds with the camera's direction of
// projection as its normal. A null camera means the study's default view (placeCamera with no
// move), found with a scene in `window` that is not rendered.
StudyPlane studyCutPlane(const LoadedVolume& volume, vtkVolumeProperty* property, vtkCamera* camera,
                         vtkRenderWindow* window);

// Puts the plane on a variant's technique: our mapper's cutting plane (kept side in the
// technique's mode, the other side composite through `transparent`), or a clipping plane for
// every other mapper.
void applyStudyPlane(Technique& technique, const std::string& mapperId, const StudyPlane& plane);

} // namespace voxlab
