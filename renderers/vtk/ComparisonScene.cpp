#include "vtk/ComparisonScene.h"

#include "vtk/MapperCatalog.h"
#include "vtk/RayCastMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>
#include <vtkVolumeMapper.h>
#include <vtkVolumeProperty.h>

#include <cstdio>

namespace voxlab {

ComparisonScene::ComparisonScene(vtkRenderWindow* window) : window_(window) {
  property_ = vtkSmartPointer<vtkVolumeProperty>::New();
  for (auto& side : sides_) {
    side.renderer = vtkSmartPointer<vtkRenderer>::New();
    side.renderer->SetBackground(0.08, 0.09, 0.11);
    side.volume = vtkSmartPointer<vtkVolume>::New();
    side.volume->SetProperty(property_);
    side.volume->SetVisibility(0); // a mapper without input would only log errors
    side.renderer->AddVolume(side.volume);
    side.label = vtkSmartPointer<vtkTextActor>::New();
    side.label->GetTextProperty()->SetFontSize(14);
    side.label->GetTextProperty()->SetColor(0.85, 0.85, 0.85);
    side.label->SetPosition(8, 8);
    side.renderer->AddActor2D(side.label);
    attachTimer(side);
  }
  sides_[1].renderer->SetActiveCamera(sides_[0].renderer->GetActiveCamera());
  setMapper(Side::Left, defaultMapper(0).id); // ours against VTK's CPU reference by default
  setMapper(Side::Right, defaultMapper(1).id);
  updateViewports();
}

ComparisonScene::~ComparisonScene() {
  // No job may call back into a window that is going away.
  for (Side s : {Side::Left, Side::Right}) {
    if (auto* ours = RayCastMapper::SafeDownCast(mapper(s))) ours->SetAsyncFullFrames(false);
  }
  for (auto& side : sides_) {
    side.renderer->RemoveAllObservers();
    if (window_->HasRenderer(side.renderer)) {
      window_->RemoveRenderer(side.renderer);
    }
  }
}

void ComparisonScene::attachTimer(SideState& side) {
  // A GL mapper only queues work; waiting for completion in EndEvent makes the time per side
  // honest (otherwise the GPU side's cost would be charged to whatever renders next).
  auto start = vtkSmartPointer<vtkCallbackCommand>::New();
  start->SetClientData(&side);
  start->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<SideState*>(client)->startSeconds = vtkTimerLog::GetUniversalTime();
  });
  auto end = vtkSmartPointer<vtkCallbackCommand>::New();
  end->SetClientData(&side);
  end->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* s = static_cast<SideState*>(client);
    if (auto* win = static_cast<vtkRenderer*>(caller)->GetRenderWindow()) {
      win->WaitForCompletion();
    }
    s->lastFrameMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - s->startSeconds);
  });
  side.renderer->AddObserver(vtkCommand::StartEvent, start);
  side.renderer->AddObserver(vtkCommand::EndEvent, end);
}

void ComparisonScene::setInput(vtkImageData* image) {
  input_ = image;
  for (auto& side : sides_) {
    side.volume->SetVisibility(image != nullptr);
    if (auto* m = vtkVolumeMapper::SafeDownCast(side.volume->GetMapper())) {
      m->SetInputData(image);
    }
  }
  // The default step follows the voxel spacing: VTK's mappers and the labels get the new one.
  for (Side s : {Side::Left, Side::Right}) applySide(s);
}

vtkImageData* ComparisonScene::input() const { return input_; }

void ComparisonScene::setProperty(vtkVolumeProperty* property) {
  property_ = property;
  for (auto& side : sides_) {
    side.volume->SetProperty(property);
  }
}

vtkVolumeProperty* ComparisonScene::property() const { return property_; }

void ComparisonScene::setProperty(Side side, vtkVolumeProperty* property) {
  if (side == Side::Left) property_ = property;
  sides_[index(side)].volume->SetProperty(property);
}

vtkVolumeProperty* ComparisonScene::property(Side side) const {
  return sides_[index(side)].volume->GetProperty();
}

bool ComparisonScene::setMapper(Side which, const std::string& mapperId) {
  const MapperEntry* entry = findMapper(mapperId);
  if (!entry) {
    return false;
  }
  SideState& side = sides_[index(which)];
  if (side.mapperId == mapperId) {
    return true;
  }
  vtkSmartPointer<vtkVolumeMapper> mapper = entry->create();
  if (!mapper) {
    return false; // a plugin's factory failed: the side keeps its mapper
  }
  if (input_) {
    mapper->SetInputData(input_);
  }
  if (auto* old = side.volume->GetMapper()) {
    if (auto* ours = RayCastMapper::SafeDownCast(old)) ours->SetAsyncFullFrames(false);
    old->ReleaseGraphicsResources(window_);
  }
  applyAsync(mapper);
  side.volume->SetMapper(mapper);
  side.mapperId = mapperId;
  side.mapperLabel = entry->label;
  applySide(which);
  return true;
}

void ComparisonScene::applySide(Side which) {
  SideState& side = sides_[index(which)];
  vtkVolumeMapper* m = mapper(which);
  if (!m) return;
  if (const MapperEntry* entry = findMapper(side.mapperId)) {
    entry->configure(m, side.technique, input_);
    for (const auto& [key, value] : side.technique.mapperSettings) entry->setSetting(m, key, value);
  }
  // Cropping is vtkVolumeMapper's own API: VTK's mappers honour it natively, ours reads it too.
  m->SetCropping(side.technique.cropping ? 1 : 0);
  if (side.technique.cropping) {
    m->SetCroppingRegionPlanes(side.technique.croppingPlanes);
    m->SetCroppingRegionFlagsToSubVolume();
  }
  applyIsoValue(side.volume->GetProperty(), side.technique, input_);
  applyClippingPlanes(m, side.technique);
  side.label->SetInput(describeSide(side.mapperLabel, m, side.technique, input_).c_str());
}

std::string ComparisonScene::labelText(Side side) const {
  const char* text = sides_[index(side)].label->GetInput();
  return text ? text : "";
}

vtkVolumeMapper* ComparisonScene::mapper(Side side) const {
  return vtkVolumeMapper::SafeDownCast(sides_[index(side)].volume->GetMapper());
}

void ComparisonScene::setTechnique(Side which, const Technique& technique) {
  sides_[index(which)].technique = technique;
  applySide(which);
}

void ComparisonScene::applyAsync(vtkVolumeMapper* m) {
  if (auto* ours = RayCastMapper::SafeDownCast(m)) {
    ours->SetAsyncFullFrames(asyncFrames(), frameReady_);
    ours->SetConverge(converge_, convergeFrames_, convergeThreshold_);
  }
}

void ComparisonScene::setConverge(bool on, int maxFrames, double threshold) {
  converge_ = on;
  convergeFrames_ = maxFrames;
  convergeThreshold_ = threshold;
  for (Side s : {Side::Left, Side::Right})
    if (auto* ours = RayCastMapper::SafeDownCast(mapper(s))) ours->SetConverge(on, maxFrames, threshold);
}

void ComparisonScene::setAsyncFrames(std::function<void()> frameReady) {
  frameReady_ = std::move(frameReady);
  for (Side s : {Side::Left, Side::Right}) applyAsync(mapper(s));
}

bool ComparisonScene::rendersOffUiThread(Side side) const {
  return asyncFrames() && RayCastMapper::SafeDownCast(mapper(side)) != nullptr;
}

double ComparisonScene::lastFrameMs(Side side) const {
  const auto* ours = RayCastMapper::SafeDownCast(mapper(side));
  return ours && ours->GetAsyncFullFrames() ? ours->GetLastRenderMs() : sides_[index(side)].lastFrameMs;
}

bool ComparisonScene::framesPending() const {
  for (Side s : {Side::Left, Side::Right}) {
    if (s == Side::Right && layout_ == ViewLayout::Single) continue;
    const auto* ours = RayCastMapper::SafeDownCast(mapper(s));
    if (ours && ours->IsFramePending()) return true;
  }
  return false;
}

bool ComparisonScene::framesSettled() const {
  if (!input_) return true;
  constexpr double kInteractiveRate = 1.0; // as RayCastMapper: frames/s above which VTK is interacting
  const bool interacting = window_->GetDesiredUpdateRate() >= kInteractiveRate;
  for (Side s : {Side::Left, Side::Right}) {
    if (s == Side::Right && layout_ == ViewLayout::Single) continue;
    auto* ours = RayCastMapper::SafeDownCast(mapper(s));
    if (!ours || !ours->GetAsyncFullFrames()) continue;
    const SideState& side = sides_[index(s)];
    if (ours->GetShownFrameKey() != ours->FrameKey(side.renderer, side.volume)) return false;
    if (!interacting && !ours->GetShownFrameFull()) return false;
  }
  return true;
}

bool ComparisonScene::hasUnshownFullFrames() const {
  for (Side s : {Side::Left, Side::Right}) {
    if (s == Side::Right && layout_ == ViewLayout::Single) continue;
    const auto* ours = RayCastMapper::SafeDownCast(mapper(s));
    if (ours && ours->HasUnshownFullFrame()) return true;
  }
  return false;
}

bool ComparisonScene::waitForFullFrames(double seconds) {
  bool all = true;
  for (Side s : {Side::Left, Side::Right}) {
    if (auto* ours = RayCastMapper::SafeDownCast(mapper(s))) all = ours->WaitForFullFrame(seconds) && all;
  }
  return all;
}

std::string ComparisonScene::frameStats(Side side) const {
  const auto* ours = RayCastMapper::SafeDownCast(mapper(side));
  if (!ours) return std::string();
  std::string text = ours->GetLastStats().describe();
  if (const int n = ours->GetConvergedFrames(); ours->GetConverge() && n > 1) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "; converged %d frames in %.1f s, last change %.2f%s", n, ours->GetConvergeSeconds(),
                  ours->GetConvergeChange(), ours->IsConverging() ? "" : " (done)");
    text += buf;
  }
  return text;
}

std::string ComparisonScene::planDescription(Side side) const {
  auto* ours = RayCastMapper::SafeDownCast(mapper(side));
  return ours ? ours->GetPlanDescription() : std::string();
}

void ComparisonScene::setLayout(ViewLayout layout) {
  layout_ = layout;
  updateViewports();
}

void ComparisonScene::updateViewports() {
  vtkRenderer* left = sides_[0].renderer;
  vtkRenderer* right = sides_[1].renderer;
  if (!window_->HasRenderer(left)) {
    window_->AddRenderer(left);
  }
  if (layout_ == ViewLayout::Single) {
    left->SetViewport(0.0, 0.0, 1.0, 1.0);
    if (window_->HasRenderer(right)) {
      window_->RemoveRenderer(right);
    }
  } else {
    left->SetViewport(0.0, 0.0, 0.5, 1.0);
    right->SetViewport(0.5, 0.0, 1.0, 1.0);
    if (!window_->HasRenderer(right)) {
      window_->AddRenderer(right);
    }
  }
}

vtkCamera* ComparisonScene::camera() const { return sides_[0].renderer->GetActiveCamera(); }

vtkRenderer* ComparisonScene::renderer(Side side) const { return sides_[index(side)].renderer; }

void ComparisonScene::resetCamera(ViewOrientation orientation) {
  vtkCamera* cam = camera();
  cam->SetFocalPoint(0, 0, 0);
  struct Pose {
    double from[3], up[3];
  };
  auto pose = [](ViewOrientation o) -> Pose {
    switch (o) {
    case ViewOrientation::Anterior: return {{0, 1, 0}, {0, 0, 1}};
    case ViewOrientation::Posterior: return {{0, -1, 0}, {0, 0, 1}};
    case ViewOrientation::Left: return {{-1, 0, 0}, {0, 0, 1}};
    case ViewOrientation::Right: return {{1, 0, 0}, {0, 0, 1}};
    case ViewOrientation::Superior: return {{0, 0, 1}, {0, 1, 0}};
    case ViewOrientation::Inferior: return {{0, 0, -1}, {0, 1, 0}};
    case ViewOrientation::Default: break;
    }
    return {{0, 0, 1}, {0, 1, 0}};
  };
  const Pose p = pose(orientation);
  cam->SetPosition(p.from);
  cam->SetViewUp(p.up);
  sides_[0].renderer->ResetCamera();
  sides_[0].renderer->ResetCameraClippingRange();
}

void ComparisonScene::setShowLabels(bool show) {
  for (auto& side : sides_) {
    side.label->SetVisibility(show);
  }
}

} // namespace voxlab
