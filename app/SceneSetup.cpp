#include "SceneSetup.h"

#include <vtkCamera.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>

namespace voxlab {

void buildProperty(const TransferFunction& tf, const SideSettings& side, vtkVolumeProperty* p) {
  tf.applyTo(p);
  p->SetShade(side.shading.enabled ? 1 : 0);
  p->SetAmbient(side.shading.ambient);
  p->SetDiffuse(side.shading.diffuse);
  p->SetSpecular(side.shading.specular);
  p->SetSpecularPower(side.shading.specularPower);
  if (side.linearInterpolation) {
    p->SetInterpolationTypeToLinear();
  } else {
    p->SetInterpolationTypeToNearest();
  }
}

void buildScene(const Session& session, const VolumeInfo& info, SceneSetup& setup) {
  const double minSpacing = std::min({std::fabs(info.spacing[0]), std::fabs(info.spacing[1]), std::fabs(info.spacing[2])});
  for (int i = 0; i < 2; ++i) {
    const SideSettings& s = session.sides[static_cast<std::size_t>(i)];
    if (!setup.property[i]) setup.property[i] = vtkSmartPointer<vtkVolumeProperty>::New();
    if (!setup.back[i]) setup.back[i] = vtkSmartPointer<vtkVolumeProperty>::New();
    buildProperty(session.tf(s.frontTransfer), s, setup.property[i]);
    buildProperty(session.tf(s.backTransfer), s, setup.back[i]);
    Technique& t = setup.technique[i];
    t.mode = s.mode;
    t.front = s.front;
    t.backMode = s.backMode;
    t.back = s.back;
    t.backProperty = setup.back[i];
    t.sampleDistance = s.stepVoxels > 0 ? s.stepVoxels * (minSpacing > 0 ? minSpacing : 1.0) : 0.0;
    t.interactiveAdjust = s.interactive;
    t.interactiveImageFactor = s.interactiveImageFactor;
    t.interactiveStepFactor = s.interactiveStepFactor;
    t.threads = s.threads;
    t.clippingPlanes = slabPlanes(session.plane, session.slab, info);
    t.cutPlane = session.plane.enabled;
    t.cropping = session.crop.enabled;
    std::copy(session.crop.bounds, session.crop.bounds + 6, t.croppingPlanes);
    for (int a = 0; a < 3; ++a) {
      const double centre = info.origin[a] + 0.5 * (info.dims[a] - 1) * info.spacing[a];
      t.planeNormal[a] = session.plane.normal[a];
      t.planePoint[a] = centre + session.plane.offset * session.plane.normal[a];
    }
  }
}

CameraState captureCamera(vtkCamera* camera) {
  CameraState c;
  c.valid = true;
  camera->GetPosition(c.position);
  camera->GetFocalPoint(c.focalPoint);
  camera->GetViewUp(c.viewUp);
  c.viewAngle = camera->GetViewAngle();
  c.parallel = camera->GetParallelProjection() != 0;
  c.parallelScale = camera->GetParallelScale();
  return c;
}

void applyCamera(const CameraState& c, vtkCamera* camera) {
  camera->SetPosition(c.position);
  camera->SetFocalPoint(c.focalPoint);
  camera->SetViewUp(c.viewUp);
  camera->SetViewAngle(c.viewAngle);
  camera->SetParallelProjection(c.parallel ? 1 : 0);
  camera->SetParallelScale(c.parallelScale);
}

void applyPresetToSession(const TransferPreset& preset, const VolumeInfo& info, Session& session) {
  const TransferFunction tf = TransferFunction::fromPreset(preset, info.range[0], info.range[1]);
  session.transfer = {tf, tf};
  session.presetId = preset.id;
  for (SideSettings& s : session.sides) {
    s.shading = {preset.shade, preset.ambient, preset.diffuse, preset.specular, preset.specularPower};
    s.linearInterpolation = preset.linearInterpolation;
    if (preset.mode) s.mode = *preset.mode;
    if (preset.mode) s.stepVoxels = preset.stepVoxels;
    if (preset.interactive) s.interactive = *preset.interactive;
  }
}

Session defaultSession(const LoadedVolume& volume, const TransferPreset& preset) {
  Session s;
  s.source = volume.source;
  s.modality = volume.info.modality;
  applyPresetToSession(preset, volume.info, s);
  return s;
}

OffscreenResult renderSession(const Session& session, const LoadedVolume& volume, int width, int height,
                              vtkRenderWindow* window) {
  SceneSetup setup;
  buildScene(session, volume.info, setup);
  OffscreenRequest req;
  req.leftMapper = session.sides[0].mapper;
  req.rightMapper = session.sideBySide ? session.sides[1].mapper : std::string();
  req.width = width;
  req.height = height;
  req.timedFrames = 0;
  req.technique[0] = setup.technique[0];
  req.technique[1] = setup.technique[1];
  req.rightProperty = setup.property[1];
  req.window = window;
  vtkNew<vtkCamera> camera;
  if (session.camera.valid) {
    applyCamera(session.camera, camera);
    req.camera = camera;
  }
  return renderOffscreen(volume, setup.property[0], req);
}

} // namespace voxlab
