#pragma once
// VoxLab's CPU ray-casting mapper, in VTK's conventions: input through the pipeline, colour,
// opacity, shading and interpolation from vtkVolumeProperty, the camera from the renderer. It
// turns VTK state into one core::RenderParams per frame, runs core::RayCaster over image tiles
// on all cores with vtkSMPTools, and shows the image with vtkRayCastImageDisplayHelper at the
// depth of the volume's nearest point, so it composes with other props.
//
// In the window (SetAsyncFullFrames) a still frame is computed on a worker thread (FrameJob)
// while the view shows the coarse frame of the same camera; everything else (the CLI, the
// benches, offscreen renders) computes every frame inside Render(), so their timings mean what
// they say.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vtkVolumeMapper.h>

#include "core/Converge.h"
#include "core/RayCaster.h"
#include "vtk/FrameJob.h"
#include "vtk/Technique.h"

class vtkRayCastImageDisplayHelper;

namespace voxlab {

// Where the opacity function first reaches half its peak over [lo, hi]: the iso value our
// mapper uses when none is set (bone on the CT presets, mid-range on the grey ramp). Public so
// comparisons can give VTK's isosurface the same value.
float autoIsoValue(vtkVolumeProperty* p, double lo, double hi);

class RayCastMapper : public vtkVolumeMapper {
public:
  static RayCastMapper* New();
  vtkTypeMacro(RayCastMapper, vtkVolumeMapper)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetTechnique(const Technique& technique);
  const Technique& GetTechnique() const { return TechniqueSettings; }

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  // The plan of the last frame ("MIP, no shading, so no gradients").
  std::string GetPlanDescription() const { return PlanDescription; }
  double GetLastRenderMs() const { return LastRenderMs; }
  // What the last frame did (samples stepped, skipped, interpolated, contributing; rays ended
  // early), summed over the threads, and the bytes our caster derived from the volume.
  const core::RenderStats& GetLastStats() const { return LastStats; }
  std::size_t GetDerivedBytes() const { return DerivedBytes; }
  bool GetLastFrameInteractive() const { return LastInteractive; }
  // The ray probe for display pixel (x, y) of the last frame's renderer (VTK's convention:
  // origin bottom-left of the window): see core::RayCaster::probe. Empty before a frame, or
  // off the volume.
  std::vector<core::RayCaster::ProbeSample> ProbeDisplayPixel(int x, int y) const;
  // False when the last reference render (Technique::reference) was cancelled.
  bool GetLastReferenceComplete() const { return LastReferenceComplete; }

  // The parameters the next frame would use, for tests and the CLI.
  core::RenderParams BuildParams(vtkVolume* vol, bool interactive) const;

  // Frames off the UI thread (issue 11). When on, Render() never computes a frame while the
  // camera moves: each coarse frame is computed by a FrameJob on a worker and shown when it is
  // done (the view shows the newest finished one, so it lags the mouse by at most a frame). A
  // still frame whose camera and parameters (its key) have no full image yet shows a coarse
  // frame of that key (computed here at once, unless a coarse job for that key is already
  // under way) and starts a full-quality job. `frameReady` runs on the worker when a job is
  // done and must only ask for a re-render (never block on the UI thread); the next Render()
  // shows the frame. A still frame of another key cancels a full job: its image is never
  // shown. Only with Technique::interactiveAdjust (the coarse frame is the placeholder);
  // reference renders stay synchronous. Off by default.
  void SetAsyncFullFrames(bool on, std::function<void()> frameReady = {});
  bool GetAsyncFullFrames() const { return AsyncFullFrames; }
  bool IsFullFramePending() const { return Job.running() && Job.full(); } // a full job computes
  bool IsFramePending() const { return Job.running(); }                   // any job computes
  bool HasUnshownFullFrame() const { return Job.hasResult() && Job.full(); } // for the next Render()
  // Until no job (coarse or full) computes; false on timeout.
  bool WaitForFullFrame(double seconds) { return Job.wait(seconds); }
  void CancelFullFrame() { Job.cancel(); }
  // The key of what Render() showed last and whether it was the full frame; FrameKey() is the
  // key Render() would use for the renderer and volume now.
  std::uint64_t GetShownFrameKey() const { return Shown.key; }
  bool GetShownFrameFull() const { return Shown.full; }
  std::uint64_t FrameKey(vtkRenderer* ren, vtkVolume* vol);
  // Converging while the camera rests (issue 12 item 4), with async frames only: after the
  // full frame, the worker renders the same frame again with rays and samples moved
  // (core::convergeOffsets) and the view shows the average, until `maxFrames` frames or until
  // the last frame changed the average by less than `threshold` (RMS, 8-bit units). Any new
  // camera or parameter starts over from its full frame.
  void SetConverge(bool on, int maxFrames = 64, double threshold = 0.25);
  bool GetConverge() const { return ConvergeOn; }
  int GetConvergedFrames() const { return AverageKey != 0 && AverageKey == Shown.key ? Average.frames() : 0; }
  double GetConvergeSeconds() const { return ConvergeMs / 1000.0; } // all frames of the average
  double GetConvergeChange() const { return Average.lastChange(); } // of the last one added
  bool IsConverging() const; // more frames are coming for the shown key
  // Tests: runs on the worker before the first tile of every job.
  void SetFrameJobHookForTesting(FrameJob::Hook hook) { Job.setHookForTesting(std::move(hook)); }

protected:
  RayCastMapper();
  ~RayCastMapper() override;

private:
  RayCastMapper(const RayCastMapper&) = delete;
  void operator=(const RayCastMapper&) = delete;
  // Where the frame lands: geometry for `factor` display pixels per rendered pixel and the
  // rectangle the volume's box covers (RayCastMapperFrame.cpp). False when it is off screen.
  struct FrameSetup {
    core::FrameGeometry g;
    int x0 = 0, y0 = 0, iw = 0, ih = 0, vw = 0, vh = 0, factor = 1;
    float depth = -1.0f;
  };
  bool SetupFrame(vtkRenderer* ren, vtkVolume* vol, int factor, FrameSetup& out) const;
  bool CheckInput(); // false (with an error) for an input we cannot render
  bool BindInput();  // CheckInput, then the caster gets the volume (never while a job runs)
  // Opaque geometry drawn before the volume ends the rays (from the Z-buffer): per rendered
  // pixel, or empty when nothing opaque is in front.
  std::vector<float> DepthLimits(vtkRenderer* ren, const FrameSetup& f) const;
  // Computes a frame now, on this thread, into Shown.
  void RenderNow(vtkRenderer* ren, vtkVolume* vol, bool interactive, std::uint64_t key);
  void StartFrameJob(vtkRenderer* ren, vtkVolume* vol, std::uint64_t key, bool interactive, int converge = 0);
  void Adopt(FrameImage&& frame); // becomes the shown frame, with its stats and plan
  void AddConverged(FrameImage&& frame); // into the average the shown frame displays
  bool WantsConvergeFrame(std::uint64_t key) const;
  void ShowFrame(vtkRenderer* ren, vtkVolume* vol);

  void ReadLights(vtkRenderer* ren); // LightScale from the renderer's first light

  Technique TechniqueSettings;
  double LightScale[3] = {1, 1, 1}; // ambient, diffuse, specular multipliers of the light
  bool LastReferenceComplete = true;
  int LastRendererOrigin[2] = {0, 0};
  int PreparedFactor = 1; // of the frame the caster was last prepared for
  bool HaveFrame = false;
  std::unique_ptr<core::RayCaster> Caster;
  vtkRayCastImageDisplayHelper* Display = nullptr;
  FrameImage Shown;             // what Render() shows
  std::vector<float> Converted; // float copy of inputs of other scalar types
  std::vector<float> ShownDepthLimits; // the synchronous frame's, while the caster uses them
  vtkMTimeType ConvertedTime = 0;
  std::size_t DerivedBytes = 0;
  bool AsyncFullFrames = false;
  bool LastRenderInMotion = false; // the last Render() was interactive
  std::function<void()> FrameReady;
  bool ConvergeOn = false;
  int ConvergeMax = 64;
  double ConvergeThreshold = 0.25;
  core::FrameAverage Average; // of the shown key's full frame and its converging frames
  std::uint64_t AverageKey = 0;
  double ConvergeMs = 0.0;
  FrameJob Job; // declared last: destroyed (cancelled and joined) first
  std::string PlanDescription;
  double LastRenderMs = 0.0;
  core::RenderStats LastStats;
  bool LastInteractive = false;
};

} // namespace voxlab
