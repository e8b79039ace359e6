#include "OffscreenRender.h"

#include "ViewChoice.h"

#include "vtk/MapperCatalog.h"
#include "vtk/RayCastMapper.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTimerLog.h>

#include <algorithm>
#include <vector>

namespace voxlab {

void placeCamera(ComparisonScene& scene, const LoadedVolume& volume, const CameraMove& move) {
  scene.resetCamera(initialOrientation(volume.info));
  vtkCamera* cam = scene.camera();
  cam->Azimuth(move.azimuth);
  cam->Elevation(move.elevation);
  cam->OrthogonalizeViewUp();
  constexpr double kFitZoom = 1.3; // ResetCamera fits the bounding sphere, which leaves wide margins
  cam->Zoom(kFitZoom * move.zoom);
  scene.renderer(Side::Left)->ResetCameraClippingRange();
}

OffscreenResult renderOffscreen(const LoadedVolume& volume, vtkVolumeProperty* property,
                                const OffscreenRequest& request) {
  OffscreenResult result;
  if (request.width < 16 || request.height < 16 || request.width > 8192 || request.height > 8192) {
    result.error = "image size must be between 16x16 and 8192x8192";
    return result;
  }
  vtkSmartPointer<vtkRenderWindow> window = request.window;
  if (!window) {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
  }
  window->SetSize(request.width, request.height);
  ComparisonScene scene(window);
  const bool twoSides = !request.rightMapper.empty();
  for (int s = 0; s < (twoSides ? 2 : 1); ++s) {
    const std::string& id = s == 0 ? request.leftMapper : request.rightMapper;
    if (!scene.setMapper(static_cast<Side>(s), id)) {
      const MapperEntry* e = findMapper(id);
      result.error = e ? "mapper '" + id + "' (" + e->origin + ") made no mapper" : "unknown mapper '" + id + "'";
      return result;
    }
  }
  scene.setTechnique(Side::Left, request.technique[0]);
  scene.setTechnique(Side::Right, request.technique[1]);
  scene.setLayout(twoSides ? ViewLayout::SideBySide : ViewLayout::Single);
  scene.setShowLabels(request.labels && twoSides);
  scene.setProperty(property);
  if (request.rightProperty) scene.setProperty(Side::Right, request.rightProperty);
  scene.setInput(volume.image);
  if (request.camera) {
    scene.camera()->DeepCopy(request.camera);
    scene.renderer(Side::Left)->ResetCameraClippingRange();
  } else {
    placeCamera(scene, volume, request.move);
  }
  const int sides = twoSides ? 2 : 1;
  const double stillRate = window->GetDesiredUpdateRate();
  if (request.desiredUpdateRate > 0) window->SetDesiredUpdateRate(request.desiredUpdateRate);
  window->Render();
  for (int s = 0; s < sides; ++s) {
    result.firstFrameMs[s] = scene.lastFrameMs(static_cast<Side>(s));
  }
  for (int f = 0; f < request.timedFrames; ++f) {
    window->Render();
    for (int s = 0; s < sides; ++s) {
      result.frameMs[s].push_back(scene.lastFrameMs(static_cast<Side>(s)));
    }
  }
  window->SetDesiredUpdateRate(stillRate); // a shared window goes back to still frames
  for (int s = 0; s < sides; ++s) {
    std::vector<double> t = result.frameMs[s];
    if (t.empty()) {
      result.medianFrameMs[s] = result.firstFrameMs[s];
    } else {
      std::sort(t.begin(), t.end());
      result.medianFrameMs[s] = t[t.size() / 2];
    }
  }
  for (int s = 0; s < sides; ++s) {
    const Side side = static_cast<Side>(s);
    result.plan[s] = scene.planDescription(side);
    result.step[s] = effectiveSampleDistance(scene.technique(side), volume.image);
    result.label[s] = scene.labelText(side);
    if (auto* ours = RayCastMapper::SafeDownCast(scene.mapper(side))) {
      result.stats[s] = ours->GetLastStats();
      result.derivedBytes[s] = ours->GetDerivedBytes();
    }
  }
  result.image = captureWindow(window);
  result.ok = true;
  return result;
}

} // namespace voxlab
