#pragma once
// Turns a Session into what the renderers take — one vtkVolumeProperty per side and plane
// side, one Technique per side, the camera — so the window and `voxlab render --session`
// build the very same scene from the same settings.
#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include "OffscreenRender.h"
#include "Session.h"
#include "VolumeInfo.h"

class vtkCamera;

namespace voxlab {

struct SceneSetup {
  vtkSmartPointer<vtkVolumeProperty> property[2]; // left, right: in front of the plane
  vtkSmartPointer<vtkVolumeProperty> back[2];     // behind it
  Technique technique[2];
};

// Fills the properties in place (creating them when null), so that views holding them see
// the change; techniques point at `back`.
void buildScene(const Session& session, const VolumeInfo& info, SceneSetup& setup);
void buildProperty(const TransferFunction& tf, const SideSettings& side, vtkVolumeProperty* property);

CameraState captureCamera(vtkCamera* camera);
void applyCamera(const CameraState& state, vtkCamera* camera);

// A session for a freshly loaded volume: its default (or the named) preset on both sides.
Session defaultSession(const LoadedVolume& volume, const TransferPreset& preset);
// The preset's transfer function (front and back), shading and interpolation, and its
// technique when it carries one, on both sides.
void applyPresetToSession(const TransferPreset& preset, const VolumeInfo& info, Session& session);

// Renders the session's scene offscreen (layout, mappers, camera as saved), in `window` when
// given (several renders in one process share one), else in a new offscreen window.
OffscreenResult renderSession(const Session& session, const LoadedVolume& volume, int width, int height,
                              vtkRenderWindow* window = nullptr);

} // namespace voxlab
