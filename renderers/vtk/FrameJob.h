#pragma once
// One frame of our mapper computed on a worker thread (issue 11: the window never stalls): a
// full-quality frame, or the coarse frame of a camera in motion. The UI thread snapshots everything the frame needs (parameters, frame geometry, the
// depth limits read from the Z-buffer) and hands the prepared-for caster over; the worker
// prepares the caster and casts the tiles with vtkSMPTools, checking a cancel flag before each
// tile, stores the image and calls `done` (on the worker: it must only post a re-render, never
// wait for the UI thread). No Qt here: the UI layer supplies `done`.
//
// Ownership rule: while a job runs, the worker owns the RayCaster; the UI thread touches it
// again only after cancel() or wait() returned.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include "core/RayCaster.h"
#include "core/RenderStats.h"

namespace voxlab {

// An image our mapper can show: premultiplied RGBA8 over the rectangle the volume covers, with
// what RenderTexture needs to place it, and what the frame did.
struct FrameImage {
  std::uint64_t key = 0; // the camera and parameters it was computed for (0: none)
  bool full = false;     // full quality (else the coarse, interactive frame)
  std::vector<unsigned char> rgba;
  int size[2] = {0, 0};     // rendered pixels
  int viewport[2] = {0, 0}; // the renderer's size in rendered (possibly coarsened) pixels
  int origin[2] = {0, 0};   // of the rectangle, in rendered pixels
  float depth = -1.0f;      // normalised depth of the volume's nearest point; < 0: none
  int factor = 1;           // display pixels per rendered pixel
  int converge = 0;         // a converging frame's index (core::convergeOffsets); 0: ordinary
  double renderMs = 0.0;    // what computing it took
  core::RenderStats stats;
  std::string plan;
  std::size_t derivedBytes = 0;
};

class FrameJob {
public:
  struct Input {
    core::RenderParams params;
    core::FrameGeometry geometry;
    std::vector<float> depthLimits; // per rendered pixel, size[0] per row; empty: none
    FrameImage frame;               // key, quality, placement and size; the pixels are filled in
    int threads = 0;                // 0: all cores
    // Keeps the volume's scalars alive while the worker reads them.
    vtkSmartPointer<vtkObject> keepAlive;
  };
  using Hook = std::function<void(const std::atomic<bool>& cancelled)>;

  FrameJob() = default;
  ~FrameJob() { cancel(); }
  FrameJob(const FrameJob&) = delete;
  FrameJob& operator=(const FrameJob&) = delete;

  // Starts computing `input` with `caster` (any previous job is cancelled first).
  void start(core::RayCaster& caster, Input input, std::function<void()> done);
  // Stops the job at its next tile and waits for the worker; its image is discarded.
  void cancel();
  // Blocks until the job is over; false when it is still running after `seconds`.
  bool wait(double seconds);
  bool running() const;        // started, not yet finished or cancelled
  std::uint64_t key() const;   // of the running or finished job; 0 when none
  bool full() const;           // the running or finished job computes a full-quality frame
  // Moves the finished image out (true once per job); false while running or after cancel().
  bool take(FrameImage& out);
  bool hasResult() const;

  // Tests: runs on the worker after prepare, before the first tile (to hold a job open).
  void setHookForTesting(Hook hook) { hook_ = std::move(hook); }

private:
  void run(core::RayCaster& caster, Input input, std::function<void()> done);
  void joinWorker();

  std::thread worker_;
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  std::condition_variable finishedCv_;
  bool running_ = false;
  bool haveResult_ = false;
  std::uint64_t key_ = 0;
  bool full_ = false;
  FrameImage result_;
  Hook hook_;
};

} // namespace voxlab
