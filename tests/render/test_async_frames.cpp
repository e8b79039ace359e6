// Our mapper's full frames off the render thread (issue 11): the frame the async path finally
// shows equals the synchronous render of the same camera; a job that a camera change cancels
// never shows its image, and neither does one that finished for the old camera; frames while
// the camera moves are coarse and computed on the worker too. Needs an X server.
#include <vtkSMPTools.h> // before anything that defines `emit` (TBB uses the word)

#include "OffscreenRender.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "vtk/ComparisonScene.h"
#include "vtk/RayCastMapper.h"

#include <catch2/catch.hpp>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeCollection.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <thread>

using namespace voxlab;

namespace {
constexpr double kJobTimeoutSeconds = 120.0;
constexpr double kStillRate = 0.0001;    // VTK's still update rate: full quality
constexpr double kInteractiveRate = 15.0; // VTK's interactor while the camera moves

struct TestScene {
  vtkNew<vtkRenderWindow> window;
  std::unique_ptr<ComparisonScene> scene;
  std::atomic<int> ready{0}; // frame-ready callbacks

  TestScene(const LoadedVolume& volume, vtkVolumeProperty* property, bool async) {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(160, 120);
    window->SetDesiredUpdateRate(kStillRate);
    scene = std::make_unique<ComparisonScene>(window);
    scene->setMapper(Side::Left, "voxlab");
    scene->setLayout(ViewLayout::Single);
    scene->setShowLabels(false);
    Technique t;
    t.mode = core::RenderMode::Composite; // interactiveAdjust on: the coarse frame is the placeholder
    scene->setTechnique(Side::Left, t);
    scene->setProperty(property);
    scene->setInput(volume.image);
    placeCamera(*scene, volume, CameraMove{30.0, 20.0, 1.0});
    if (async) scene->setAsyncFrames([this] { ++ready; });
  }
  RayCastMapper* ours() const { return RayCastMapper::SafeDownCast(scene->mapper(Side::Left)); }
  vtkRenderer* renderer() const { return scene->renderer(Side::Left); }
  vtkVolume* volume() const {
    vtkVolumeCollection* volumes = renderer()->GetVolumes();
    volumes->InitTraversal();
    return volumes->GetNextVolume();
  }
  std::uint64_t currentKey() const { return ours()->FrameKey(renderer(), volume()); }
  RgbImage shot() {
    window->Render();
    return captureWindow(window);
  }
  void orbit(double degrees) {
    scene->camera()->Azimuth(degrees);
    renderer()->ResetCameraClippingRange();
  }
};

int maxChannelDifference(const RgbImage& a, const RgbImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) return 256;
  int worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
  return worst;
}

// The synchronous render of `camera` in a scene of its own, with a property of its own (a
// scene may write to its property, which would be a new key for the async scene).
RgbImage syncShot(const LoadedVolume& volume, vtkVolumeProperty* property, vtkCamera* camera) {
  TestScene sync(volume, property, false);
  sync.scene->camera()->DeepCopy(camera);
  sync.renderer()->ResetCameraClippingRange();
  return sync.shot();
}

struct Fixture {
  LoadResult loaded = loadVolume("generated:marschner-lobb:48");
  vtkNew<vtkVolumeProperty> property, syncProperty;
  Fixture() {
    REQUIRE(loaded.ok);
    applyPreset(*findPreset("grey-ramp"), 0.0, 1.0, property);
    syncProperty->DeepCopy(property); // before any render: DeepCopy adds defaults to its source
  }
};
} // namespace

TEST_CASE("async full frames: the shown frame equals the synchronous render", "[render][gl][async]") {
  Fixture f;
  TestScene async(f.loaded.volume, f.property, true);
  REQUIRE(async.ours()->GetAsyncFullFrames());
  const RgbImage coarse = async.shot(); // the coarse frame at once, the full one on a worker
  CHECK_FALSE(async.ours()->GetShownFrameFull());
  CHECK(async.ours()->GetShownFrameKey() == async.currentKey());
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  CHECK(async.ready == 1);
  CHECK(async.ours()->HasUnshownFullFrame());
  const RgbImage full = async.shot();
  CHECK(async.ours()->GetShownFrameFull());
  CHECK_FALSE(async.ours()->HasUnshownFullFrame());
  CHECK_FALSE(async.ours()->IsFullFramePending()); // shown: nothing more to compute

  const RgbImage sync = syncShot(f.loaded.volume, f.syncProperty, async.scene->camera());
  CHECK(maxChannelDifference(full, sync) <= 1);
  CHECK(maxChannelDifference(coarse, sync) > 1); // the placeholder really is another image
  // Rendering again with nothing changed shows the same full frame and starts nothing.
  CHECK(maxChannelDifference(async.shot(), sync) <= 1);
  CHECK_FALSE(async.ours()->IsFullFramePending());
  CHECK(async.ready == 1);
}

TEST_CASE("async full frames: a camera change cancels the job and its image is never shown", "[render][gl][async]") {
  Fixture f;
  TestScene async(f.loaded.volume, f.property, true);
  std::atomic<bool> release{false};
  std::atomic<int> entered{0}, cancelled{0};
  async.ours()->SetFrameJobHookForTesting([&](const std::atomic<bool>& cancel) {
    ++entered;
    while (!release && !cancel) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (cancel) ++cancelled;
  });
  async.shot(); // camera A: its job starts and waits in the hook
  const std::uint64_t keyA = async.ours()->GetShownFrameKey();
  for (int i = 0; i < 10000 && entered == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(entered == 1);
  CHECK(async.ours()->IsFullFramePending());

  async.orbit(40.0); // camera B, mid-job
  const std::uint64_t keyB = async.currentKey();
  REQUIRE(keyB != keyA);
  async.shot();
  CHECK(cancelled == 1);
  CHECK(async.ours()->GetShownFrameKey() == keyB); // B's coarse frame, not A's anything
  CHECK_FALSE(async.ours()->GetShownFrameFull());
  release = true;
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  CHECK(entered == 2);
  CHECK(async.ready == 1); // only B's job delivered a frame
  const RgbImage shown = async.shot();
  CHECK(async.ours()->GetShownFrameKey() == keyB);
  CHECK(async.ours()->GetShownFrameFull());
  CHECK(maxChannelDifference(shown, syncShot(f.loaded.volume, f.syncProperty, async.scene->camera())) <= 1);
}

TEST_CASE("async full frames: a job finished for an old camera is not shown", "[render][gl][async]") {
  Fixture f;
  TestScene async(f.loaded.volume, f.property, true);
  async.shot();
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  REQUIRE(async.ours()->HasUnshownFullFrame()); // A's full frame, waiting for a render
  async.orbit(-25.0);
  const std::uint64_t keyB = async.currentKey();
  async.shot();
  CHECK(async.ours()->GetShownFrameKey() == keyB);
  CHECK_FALSE(async.ours()->GetShownFrameFull());
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  const RgbImage shown = async.shot();
  CHECK(async.ours()->GetShownFrameFull());
  CHECK(maxChannelDifference(shown, syncShot(f.loaded.volume, f.syncProperty, async.scene->camera())) <= 1);
}

TEST_CASE("async full frames: frames while the camera moves are coarse and computed on the worker", "[render][gl][async]") {
  Fixture f;
  TestScene async(f.loaded.volume, f.property, true);
  async.shot();
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  async.shot();
  REQUIRE(async.ours()->GetShownFrameFull());
  const std::uint64_t rest = async.ours()->GetShownFrameKey();
  async.window->SetDesiredUpdateRate(kInteractiveRate);
  for (int step = 0; step < 3; ++step) {
    async.orbit(5.0);
    async.shot(); // shows the newest finished frame and starts a coarse job: never a full one
    CHECK_FALSE(async.ours()->IsFullFramePending());
    REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
    async.shot(); // the coarse frame of this camera
    CHECK_FALSE(async.ours()->GetShownFrameFull());
    CHECK(async.ours()->GetShownFrameKey() == async.currentKey());
    CHECK(async.ours()->GetShownFrameKey() != rest);
  }
  // Released before the last position's coarse frame is in (the jobs held open by the hook):
  // that frame still comes from the worker, the render computes nothing, then the full frame.
  std::atomic<bool> open{true};
  std::atomic<int> entered{0};
  async.ours()->SetFrameJobHookForTesting([&](const std::atomic<bool>& cancel) {
    ++entered;
    while (open && !cancel) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  auto waitEntered = [&](int n) {
    for (int i = 0; i < 100000 && entered < n; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return entered >= n;
  };
  const std::uint64_t lagging = async.ours()->GetShownFrameKey();
  async.orbit(5.0);
  async.shot();
  REQUIRE(waitEntered(1)); // the coarse job of the last position, held
  async.window->SetDesiredUpdateRate(kStillRate);
  async.shot();
  CHECK(async.ours()->GetShownFrameKey() == lagging);
  CHECK(async.ours()->IsFramePending());
  CHECK_FALSE(async.ours()->IsFullFramePending()); // the coarse frame first
  open = false;
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  open = true;
  async.shot(); // the coarse frame of the rest position; the full job starts and is held
  const std::uint64_t key = async.ours()->GetShownFrameKey();
  CHECK(key == async.currentKey());
  CHECK_FALSE(async.ours()->GetShownFrameFull());
  REQUIRE(waitEntered(2));
  CHECK(async.ours()->IsFullFramePending());
  async.shot(); // nothing new while it computes
  CHECK(async.ours()->GetShownFrameKey() == key);
  CHECK_FALSE(async.ours()->GetShownFrameFull());
  open = false;
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  const RgbImage shown = async.shot();
  CHECK(async.ours()->GetShownFrameFull());
  CHECK(async.ours()->GetShownFrameKey() == key);
  CHECK(entered == 2);
  CHECK(maxChannelDifference(shown, syncShot(f.loaded.volume, f.syncProperty, async.scene->camera())) <= 1);
  async.ours()->SetFrameJobHookForTesting({});
  // A parameter change is a new key as well.
  Technique t = async.scene->technique(Side::Left);
  t.mode = core::RenderMode::Mip;
  async.scene->setTechnique(Side::Left, t);
  CHECK(async.currentKey() != key);
}

namespace {
double meanAbsDifference(const RgbImage& a, const RgbImage& b) {
  REQUIRE(a.pixels.size() == b.pixels.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
  return sum / static_cast<double>(a.pixels.size());
}
} // namespace

TEST_CASE("converging frames: the resting view approaches the reference and restarts on a move",
          "[render][gl][async][converge]") {
  Fixture f;
  TestScene async(f.loaded.volume, f.property, true);
  async.ours()->SetConverge(true, 12, 0.0); // threshold 0: all 12 frames
  async.shot();
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  const RgbImage first = async.shot(); // the full frame: frame 1 of the average
  CHECK(async.ours()->GetConvergedFrames() == 1);
  CHECK(async.ours()->IsConverging());
  RgbImage last = first;
  for (int i = 0; i < 40 && async.ours()->IsConverging(); ++i) {
    REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
    last = async.shot();
  }
  CHECK(async.ours()->GetConvergedFrames() == 12);
  CHECK_FALSE(async.ours()->IsConverging());
  CHECK_FALSE(async.ours()->IsFramePending()); // done: nothing more is computed
  CHECK(async.ours()->GetConvergeSeconds() > 0.0);

  // The reference of the same camera (3x3 rays per pixel, step / 8), in a scene of its own.
  TestScene ref(f.loaded.volume, f.syncProperty, false);
  Technique t;
  t.mode = core::RenderMode::Composite;
  t.reference = true;
  t.referenceSupersample = 3;
  ref.scene->setTechnique(Side::Left, t);
  ref.scene->camera()->DeepCopy(async.scene->camera());
  ref.renderer()->ResetCameraClippingRange();
  const RgbImage reference = ref.shot();
  const double before = meanAbsDifference(first, reference), after = meanAbsDifference(last, reference);
  // Measured: 1.86 for the full frame, 1.72 after 12 frames (8-bit units). Most of what is left
  // is the reconstruction filter (trilinear here, Catmull-Rom in the reference), which moving
  // rays and samples cannot change; tests/core/test_converge.cpp shows the sampling part fall
  // by more than half.
  INFO("mean abs difference to the reference: full frame " << before << ", 12 frames " << after);
  CHECK(after < 0.95 * before);

  async.orbit(5.0); // a new camera starts over from its own full frame
  async.shot();
  REQUIRE(async.ours()->WaitForFullFrame(kJobTimeoutSeconds));
  async.shot();
  CHECK(async.ours()->GetConvergedFrames() == 1);
}
