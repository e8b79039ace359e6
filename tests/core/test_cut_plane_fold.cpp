// A cutting plane one of whose sides shows nothing clips instead (core/CutPlaneFold.h): the same
// image as the split rays give, on the packet path, with the plane turned into a clip plane of
// the frame in index space (a rotated view checks the transform).
#include "core/CutPlaneFold.h"
#include "core/ImageMetrics.h"
#include "core/RayCaster.h"
#include "core/RenderPlan.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

using namespace voxlab::core;
using namespace voxlab::core::testing;

namespace {
constexpr int kW = 48, kH = 40;

struct Shot {
  std::vector<std::uint8_t> image;
  RenderPlan plan;
  bool packets = false;
};

Shot render(RenderParams p, bool simd) {
  RayCaster rc;
  bind(rc, blobs());
  p.simdKernels = simd;
  rc.prepare(p, rotatedView(blobs().dims, kW, kH));
  return {renderWhole(rc, kW, kH), rc.plan(), rc.usesPackets()};
}

int maxDiff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  int m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(int(a[i]) - int(b[i])));
  return m;
}

TransferTable transparent() { return constantTable({1, 1, 1, 0.0f}); }
// Shows something in principle (so the plane stays a plane) but too little to change a pixel.
TransferTable faint() { return constantTable({1, 1, 1, 1e-9f}); }
} // namespace

TEST_CASE("a cutting plane whose far side shows nothing clips, with the split rays' image", "[core][cutplane]") {
  RenderParams cut = busyScene(); // shaded composite in front of an oblique plane
  cut.back.mode = RenderMode::Composite;
  cut.back.transfer = transparent();
  RenderParams split = cut;
  split.back.transfer = faint();
  const Shot truth = render(split, false);
  REQUIRE(truth.plan.cutPlane);
  REQUIRE_FALSE(truth.packets);
  REQUIRE(coveredPixels(truth.image) > 100);
  const Shot scalar = render(cut, false), packets = render(cut, true);
  CHECK(scalar.plan.cutPlaneClips);
  CHECK_FALSE(scalar.plan.cutPlane);
  CHECK(scalar.plan.describe().find("one side shows nothing, so the plane clips") != std::string::npos);
  CHECK(maxDiff(scalar.image, truth.image) <= 1); // the same samples, from the plane on
  CHECK(packets.packets);
  const ImageDifference d = compareImages(packets.image.data(), truth.image.data(), kW * kH, 4, 4);
  INFO("packets against the split rays: " << d.psnr << " dB");
  CHECK(d.psnr >= 45.0);
  // And it is really cut: the whole volume's composite differs.
  RenderParams whole = cut;
  whole.plane.enabled = false;
  CHECK(maxDiff(render(whole, false).image, truth.image) > 20);
}

TEST_CASE("a cutting plane whose near side shows nothing keeps the far side's mode", "[core][cutplane]") {
  RenderParams cut = busyScene(); // shaded Levoy behind the plane
  cut.front.transfer = transparent();
  RenderParams split = cut;
  split.front.transfer = faint();
  const Shot truth = render(split, false), scalar = render(cut, false), packets = render(cut, true);
  REQUIRE(coveredPixels(truth.image) > 100);
  CHECK(scalar.plan.cutPlaneClips);
  CHECK(scalar.plan.front.mode == RenderMode::Levoy);
  CHECK(maxDiff(scalar.image, truth.image) <= 1);
  CHECK(packets.packets);
  CHECK(compareImages(packets.image.data(), truth.image.data(), kW * kH, 4, 4).psnr >= 45.0);
}

TEST_CASE("a cutting plane with two visible sides stays a plane", "[core][cutplane]") {
  const Shot busy = render(busyScene(), true);
  CHECK(busy.plan.cutPlane);
  CHECK_FALSE(busy.plan.cutPlaneClips);
  CHECK_FALSE(busy.packets);
  // Iso and the projections always show their samples: never folded.
  RenderParams iso = busyScene();
  iso.back.mode = RenderMode::Isosurface;
  iso.back.transfer = transparent();
  FrameGeometry g = rotatedView(blobs().dims, kW, kH);
  CHECK_FALSE(foldCutPlane(iso, g));
  CHECK(g.clip.planeCount == 0);
  CHECK(iso.plane.enabled);
}
