#include "AccuracyCutPlane.h"

#include "OffscreenRender.h"
#include "vtk/BuiltinMappers.h"
#include "vtk/ComparisonScene.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <cmath>

namespace voxlab {

StudyPlane studyCutPlane(const LoadedVolume& volume, vtkVolumeProperty* property, vtkCamera* camera,
                         vtkRenderWindow* window) {
  StudyPlane plane;
  double b[6];
  volume.image->GetBounds(b);
  for (int a = 0; a < 3; ++a) plane.point[a] = 0.5 * (b[2 * a] + b[2 * a + 1]);
  vtkNew<vtkCamera> view;
  if (camera) {
    view->DeepCopy(camera);
  } else { // the view renderOffscreen gives a request without a camera
    ComparisonScene scene(window);
    scene.setMapper(Side::Left, mapper_id::kVoxlab);
    scene.setProperty(property);
    scene.setInput(volume.image);
    placeCamera(scene, volume, CameraMove{});
    view->DeepCopy(scene.camera());
  }
  view->GetDirectionOfProjection(plane.normal);
  const double n = std::sqrt(plane.normal[0] * plane.normal[0] + plane.normal[1] * plane.normal[1] +
                             plane.normal[2] * plane.normal[2]);
  for (double& c : plane.normal) c = n > 0 ? c / n : 0.0;
  if (!(n > 0)) plane.normal[2] = 1.0;
  plane.transparent = vtkSmartPointer<vtkVolumeProperty>::New();
  plane.transparent->DeepCopy(property);
  vtkNew<vtkPiecewiseFunction> none;
  none->AddPoint(-1e30, 0.0);
  none->AddPoint(1e30, 0.0);
  plane.transparent->SetScalarOpacity(none);
  return plane;
}

void applyStudyPlane(Technique& t, const std::string& mapperId, const StudyPlane& plane) {
  if (mapperId == mapper_id::kVoxlab) {
    t.cutPlane = true;
    for (int a = 0; a < 3; ++a) {
      t.planePoint[a] = plane.point[a];
      t.planeNormal[a] = plane.normal[a];
    }
    t.backMode = core::RenderMode::Composite;
    t.backProperty = plane.transparent;
    return;
  }
  t.clippingPlanes = {{plane.point[0], plane.point[1], plane.point[2], plane.normal[0], plane.normal[1],
                       plane.normal[2]}};
}

} // namespace voxlab
