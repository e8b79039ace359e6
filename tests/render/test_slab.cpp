// The slab (issue 11, item 3): two clipping planes around the cutting plane that every mapper
// honours. A MIP along z of a volume that rises along z shows the largest value in the slab,
// not the volume's. Needs an X server.
#include <vtkSMPTools.h> // before anything that defines `emit` (TBB uses the word)

#include "Cli.h"
#include "OffscreenRender.h"
#include "SceneSetup.h"
#include "Session.h"
#include "Slab.h"
#include "render_window.h"

#include <catch2/catch.hpp>

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cmath>
#include <string>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
constexpr int kN = 33; // values z / 32: 0 at the front face, 1 at the back one, spacing 1

LoadedVolume risingAlongZ() {
  LoadedVolume v;
  v.image = vtkSmartPointer<vtkImageData>::New();
  v.image->SetDimensions(kN, kN, kN);
  vtkNew<vtkFloatArray> a;
  a->SetNumberOfValues(kN * kN * kN);
  for (vtkIdType i = 0; i < kN * kN * kN; ++i) a->SetValue(i, static_cast<float>(i / (kN * kN)) / (kN - 1));
  v.image->GetPointData()->SetScalars(a);
  describeImage(v.image, v.info);
  v.source = "rising-z";
  return v;
}

// Grey from 0 to 1, opaque everywhere: a MIP pixel is 255 times the largest value on its ray.
Session mipSession(const LoadedVolume& v, const std::string& left, const std::string& right) {
  Session s;
  TransferFunction grey(0.0, 1.0);
  grey.moveOpacity(0, {0.0, 1.0});
  s.transfer = {grey, grey};
  for (SideSettings& side : s.sides) {
    side.mode = core::RenderMode::Mip;
    side.stepVoxels = 0.25;
    side.interactive = false;
  }
  s.sides[0].mapper = left;
  s.sides[1].mapper = right;
  s.source = v.source;
  return s;
}

// Mean red level in a 9x9 box at the centre of the left or right half: the ray along z.
double centre(const RgbImage& img, int half) {
  const int cx = img.width / 4 + half * (img.width / 2), cy = img.height / 2;
  double sum = 0;
  int n = 0;
  for (int y = cy - 4; y <= cy + 4; ++y)
    for (int x = cx - 4; x <= cx + 4; ++x, ++n) sum += img.pixels[(static_cast<std::size_t>(y) * img.width + x) * 3];
  return sum / n;
}
} // namespace

TEST_CASE("the slab's planes: the cutting plane's point +- half the thickness, facing each other", "[app][slab]") {
  const LoadedVolume v = risingAlongZ();
  CutPlaneSettings plane;
  plane.setNormal(0, 0, 1);
  plane.offset = 4;
  const auto planes = slabPlanes(plane, SlabSettings{true, 6.0}, v.info);
  REQUIRE(planes.size() == 2);
  CHECK(planes[0][2] == 16.0 + 4 - 3); // centre 16, offset 4, half 3
  CHECK(planes[0][5] == 1.0);
  CHECK(planes[1][2] == 16.0 + 4 + 3);
  CHECK(planes[1][5] == -1.0);
  CHECK(slabPlanes(plane, SlabSettings{false, 6.0}, v.info).empty());
  CHECK(clampSlabThickness(0.1, v.info) == kMinSlabThickness);
  CHECK_THAT(maxSlabThickness(v.info), WithinAbs(32.0 * std::sqrt(3.0), 1e-9));
}

TEST_CASE("a slab MIP shows the slab's largest value on VTK's mappers and ours", "[render][gl][slab]") {
  const LoadedVolume v = risingAlongZ();
  constexpr int kWidth = 240, kHeight = 120;
  constexpr double kTolerance = 10.0; // 8-bit levels: trilinear samples at the slab's faces, step 0.25 voxel
  for (const auto& [left, right] : {std::pair<std::string, std::string>{"fixedpoint", "voxlab"}}) {
    INFO(left << " | " << right);
    Session s = mipSession(v, left, right);
    const OffscreenResult whole = renderSession(s, v, kWidth, kHeight, testing::sharedRenderWindow());
    REQUIRE(whole.ok);
    s.plane.setNormal(0, 0, 1);
    s.slab = {true, 8.0}; // z in [12, 20]: the largest value is 20/32
    const OffscreenResult slab = renderSession(s, v, kWidth, kHeight, testing::sharedRenderWindow());
    REQUIRE(slab.ok);
    s.plane.offset = 6.0; // the slab follows the plane: z in [18, 26]
    const OffscreenResult moved = renderSession(s, v, kWidth, kHeight, testing::sharedRenderWindow());
    REQUIRE(moved.ok);
    for (int half = 0; half < 2; ++half) {
      INFO("half " << half);
      CHECK_THAT(centre(whole.image, half), WithinAbs(255.0, kTolerance));
      CHECK_THAT(centre(slab.image, half), WithinAbs(255.0 * 20 / 32, kTolerance));
      CHECK_THAT(centre(moved.image, half), WithinAbs(255.0 * 26 / 32, kTolerance));
    }
  }
}

TEST_CASE("voxlab render --slab takes a thickness of at least 0.5 and says so otherwise", "[app][slab][cli]") {
  RenderArgs ok;
  CHECK(parseRenderArgs({"--slab", "5", "--cut-plane", "0,1,0,20", "--out", "x.png"}, ok).empty());
  CHECK(ok.slab == 5.0);
  RenderArgs thin;
  CHECK(parseRenderArgs({"--slab", "0.1", "--out", "x.png"}, thin) == "--slab needs a thickness of at least 0.5, got 0.1");
  RenderArgs word;
  const std::string error = parseRenderArgs({"--slab", "thick", "--out", "x.png"}, word);
  CHECK(error.find("--slab") != std::string::npos);
  CHECK_FALSE(error.empty());
  CHECK(renderUsage().find("--slab MM") != std::string::npos);
}
