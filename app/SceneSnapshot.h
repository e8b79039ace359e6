#pragma once
// Copies of what a comparison, a reference or a study reads from the window's scene, made on
// the UI thread so that the work can run on a worker thread (issue 11) while the user goes on
// changing and rendering the live scene: its own camera and properties, techniques whose back
// property is copied too, and a volume whose image shares the scalars (read-only) but has its
// own pipeline information.
#include <vtkCamera.h>
#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include "VolumeLoader.h"
#include "vtk/Technique.h"

namespace voxlab {

struct SceneSnapshot {
  LoadedVolume volume;
  vtkSmartPointer<vtkCamera> camera;
  vtkSmartPointer<vtkVolumeProperty> property[2];
  Technique technique[2];
};

// Side 0 and 1 from the given properties and techniques (null property: none).
SceneSnapshot snapshotScene(const LoadedVolume& volume, vtkCamera* camera, vtkVolumeProperty* left,
                            vtkVolumeProperty* right, const Technique& leftTechnique, const Technique& rightTechnique);

// A deep copy of a volume property (colour, opacity and gradient-opacity functions, shading).
vtkSmartPointer<vtkVolumeProperty> copyProperty(vtkVolumeProperty* property);

} // namespace voxlab
