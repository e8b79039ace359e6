#pragma once
// Two renderers side by side in one render window, sharing one camera, one input volume and one
// vtkVolumeProperty; each side has its own mapper from the MapperCatalog. The same class drives
// the Qt viewport and the headless renderer, so both show exactly the same scene.
#include <array>
#include <functional>
#include <string>

#include "vtk/Technique.h"

#include <vtkSmartPointer.h>

class vtkCamera;
class vtkImageData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace voxlab {

enum class ViewLayout { Single, SideBySide };
enum class Side { Left = 0, Right = 1 };

// Which way the camera looks at the volume after a reset. Medical data is stored x = patient
// left-right, y = posterior-to-anterior, z = inferior-superior, so Anterior puts the face forward.
// Where the camera looks from. Default: down -z, y up. The six standard directions take the
// volume's axes as RAS (+x right, +y anterior, +z superior, as VTK's readers lay out CT and MR):
// Anterior looks from the front (+y) with superior up, Left from the patient's left (-x),
// Superior from above (+z) with anterior up, and so on.
enum class ViewOrientation { Default, Anterior, Posterior, Left, Right, Superior, Inferior };

class ComparisonScene {
public:
  explicit ComparisonScene(vtkRenderWindow* window);
  ~ComparisonScene();
  ComparisonScene(const ComparisonScene&) = delete;
  ComparisonScene& operator=(const ComparisonScene&) = delete;

  void setInput(vtkImageData* image);
  vtkImageData* input() const;
  void setProperty(vtkVolumeProperty* property); // both sides
  void setProperty(Side side, vtkVolumeProperty* property);
  vtkVolumeProperty* property() const;
  vtkVolumeProperty* property(Side side) const;

  // Returns false (and changes nothing) for an id the catalogue does not know.
  bool setMapper(Side side, const std::string& mapperId);
  const std::string& mapperId(Side side) const { return sides_[index(side)].mapperId; }
  vtkVolumeMapper* mapper(Side side) const;

  // Mode and its parameters for one side; kept across mapper changes. VTK's mappers get them
  // (their step from effectiveSampleDistance with this scene's input) here, on a mapper change
  // and on a new input.
  void setTechnique(Side side, const Technique& technique);
  const Technique& technique(Side side) const { return sides_[index(side)].technique; }
  // The render plan of the side's last frame when it runs our mapper, else empty.
  std::string planDescription(Side side) const;
  // What our mapper's last frame on the side did (RenderStats::describe), else empty.
  std::string frameStats(Side side) const;

  void setLayout(ViewLayout layout);
  ViewLayout layout() const { return layout_; }

  vtkCamera* camera() const;
  vtkRenderer* renderer(Side side) const;
  void resetCamera(ViewOrientation orientation);
  void setShowLabels(bool show);
  // The side's corner label: mapper, mode it renders and step ("VTK GPU ray cast · mip · step 0.5").
  std::string labelText(Side side) const;

  // What the side's last shown frame cost, in ms: the wall time of its render, including
  // waiting for the GL pipeline to finish; with async frames, our mapper's time to compute
  // the frame it shows (on the worker for a full frame).
  double lastFrameMs(Side side) const;
  // Wall time the side's last render call took on the calling (UI) thread, in ms.
  double lastRenderCallMs(Side side) const { return sides_[index(side)].lastFrameMs; }

  // The window's mode (issue 11): our mapper computes still frames on a worker thread
  // (RayCastMapper::SetAsyncFullFrames), for mappers made now and later; `frameReady` runs on
  // that worker and must only ask for a re-render. Empty: every frame inside Render() (the
  // default: the CLI, benches and offscreen renders).
  void setAsyncFrames(std::function<void()> frameReady);
  bool asyncFrames() const { return static_cast<bool>(frameReady_); }
  // Our sides keep refining while the camera rests (RayCastMapper::SetConverge), with async
  // frames, for mappers made now and later.
  void setConverge(bool on, int maxFrames, double threshold);
  // Whether the side computes its full frames off the calling thread (our mapper with async
  // frames); VTK's mappers always render inside VTK's render call.
  bool rendersOffUiThread(Side side) const;
  // Our mapper on a shown side is computing a frame (coarse or full) / holds a finished full
  // frame not shown yet / shows the frame of the current camera and settings at the quality
  // the window asks for (full at rest, coarse while interacting; true with no input).
  bool framesPending() const;
  bool hasUnshownFullFrames() const;
  bool framesSettled() const;
  // Until no frame is being computed on a shown side; false on timeout.
  bool waitForFullFrames(double seconds);

private:
  struct SideState;
  static std::size_t index(Side s) { return static_cast<std::size_t>(s); }
  void attachTimer(SideState& side);
  void applySide(Side side); // technique -> mapper, and the label that says what it does
  void updateViewports();
  void applyAsync(vtkVolumeMapper* mapper);

  struct SideState {
    vtkSmartPointer<vtkRenderer> renderer;
    vtkSmartPointer<vtkVolume> volume;
    vtkSmartPointer<vtkTextActor> label;
    std::string mapperId;
    std::string mapperLabel; // the catalogue's name
    Technique technique;
    double startSeconds = 0.0;
    double lastFrameMs = 0.0;
  };

  vtkRenderWindow* window_; // not owned
  std::array<SideState, 2> sides_;
  vtkSmartPointer<vtkImageData> input_;
  vtkSmartPointer<vtkVolumeProperty> property_;
  ViewLayout layout_ = ViewLayout::SideBySide;
  std::function<void()> frameReady_;
  bool converge_ = false;
  int convergeFrames_ = 64;
  double convergeThreshold_ = 0.25;
};

} // namespace voxlab
