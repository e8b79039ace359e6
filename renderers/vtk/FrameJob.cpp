#include "vtk/FrameJob.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>
#include <vtkTimerLog.h>

#include <algorithm>
#include <chrono>

namespace voxlab {
namespace {
constexpr int kTile = 32; // as the synchronous path: the image does not depend on the tiling
}

void FrameJob::start(core::RayCaster& caster, Input input, std::function<void()> done) {
  cancel();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = true;
    haveResult_ = false;
    key_ = input.frame.key;
    full_ = input.frame.full;
    result_ = {};
  }
  cancelled_ = false;
  worker_ = std::thread([this, &caster, in = std::move(input), done = std::move(done)]() mutable {
    run(caster, std::move(in), std::move(done));
  });
}

void FrameJob::run(core::RayCaster& caster, Input in, std::function<void()> done) {
  const double start = vtkTimerLog::GetUniversalTime();
  caster.prepare(in.params, in.geometry);
  const int iw = in.frame.size[0], ih = in.frame.size[1];
  caster.setDepthLimits(in.depthLimits.empty() ? nullptr : in.depthLimits.data(), iw);
  FrameImage& f = in.frame;
  f.rgba.assign(static_cast<std::size_t>(iw) * ih * 4, 0);
  if (hook_) hook_(cancelled_);
  const int tilesX = (iw + kTile - 1) / kTile, tilesY = (ih + kTile - 1) / kTile;
  unsigned char* image = f.rgba.data();
  vtkSMPThreadLocal<core::RenderStats> stats;
  auto castTiles = [&] {
    vtkSMPTools::For(0, static_cast<vtkIdType>(tilesX) * tilesY, [&](vtkIdType b, vtkIdType e) {
      core::RenderStats& local = stats.Local();
      for (vtkIdType t = b; t < e; ++t) {
        if (cancelled_.load(std::memory_order_relaxed)) return; // cooperative: one tile at most
        const int tx = static_cast<int>(t % tilesX) * kTile, ty = static_cast<int>(t / tilesX) * kTile;
        caster.renderTile(tx, ty, std::min(iw, tx + kTile), std::min(ih, ty + kTile), image, iw, &local);
      }
    });
  };
  if (!cancelled_) {
    if (in.threads > 0) {
      vtkSMPTools::LocalScope(vtkSMPTools::Config{in.threads}, castTiles);
    } else {
      castTiles();
    }
  }
  caster.setDepthLimits(nullptr, 0); // the job's array dies with it
  for (const core::RenderStats& s : stats) f.stats += s;
  f.plan = caster.plan().describe();
  f.derivedBytes = caster.derivedBytes();
  f.renderMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
  const bool completed = !cancelled_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    if (completed) {
      result_ = std::move(f);
      haveResult_ = true;
    }
  }
  finishedCv_.notify_all();
  if (completed && done) done();
}

void FrameJob::joinWorker() {
  if (worker_.joinable()) worker_.join();
}

void FrameJob::cancel() {
  cancelled_ = true;
  joinWorker();
  std::lock_guard<std::mutex> lock(mutex_);
  running_ = false;
  haveResult_ = false;
  key_ = 0;
  result_ = {};
}

bool FrameJob::wait(double seconds) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto limit = std::chrono::duration<double>(std::max(0.0, seconds));
    if (!finishedCv_.wait_for(lock, limit, [this] { return !running_; })) return false;
  }
  joinWorker(); // the worker is past its last use of the caster
  return true;
}

bool FrameJob::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

std::uint64_t FrameJob::key() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return key_;
}

bool FrameJob::full() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return key_ != 0 && full_;
}

bool FrameJob::hasResult() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return haveResult_;
}

bool FrameJob::take(FrameImage& out) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_ || !haveResult_) return false;
    out = std::move(result_);
    result_ = {};
    haveResult_ = false;
    key_ = 0;
  }
  joinWorker();
  return true;
}

} // namespace voxlab
