// The accuracy study's scenes (issue 12 item 5): the default scene list, the MIP reference
// against the analytic maximum, the cut-plane reference on both sides of the plane, and the
// MIP and cut-plane scenes studied end to end.
#include <catch2/catch.hpp>

#include "../core/core_test_helpers.h"
#include "../test_skip.h"

#include "AccuracyScenes.h"
#include "AccuracyStudy.h"
#include "AccuracyVariants.h"
#include "Cli.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/ReferenceRender.h"

#include <vtkNew.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using voxlab::AccuracyPoint;
using voxlab::AccuracyScene;

namespace {
bool hasScene(const std::vector<AccuracyScene>& s, const std::string& input, const std::string& label) {
  return std::any_of(s.begin(), s.end(), [&](const AccuracyScene& a) { return a.input == input && a.label() == label; });
}

// Grey, opaque: a MIP pixel's red byte is 255 x the maximum value.
TransferTable greyOpaque() {
  return makeTable(0.0, 1.0, 256, [](double v) { return Rgba{float(v), float(v), float(v), 1.0f}; });
}
} // namespace

TEST_CASE("the default accuracy scenes cover the generated field, the head CT and the MRI in every mode",
          "[app][accuracy]") {
  const std::vector<AccuracyScene> s = voxlab::defaultAccuracyScenes();
  const std::string ml = "generated:marschner-lobb:64";
  for (const char* mode : {"composite", "iso", "mip", "levoy"}) CHECK(hasScene(s, ml, mode));
  CHECK_FALSE(hasScene(s, ml, "composite-cut"));
  const std::string ct = voxlab::defaultCtPath();
  if (std::filesystem::exists(ct)) {
    for (const char* mode : {"composite", "iso", "mip", "composite-cut"}) CHECK(hasScene(s, ct, mode));
  }
  const std::string mri = voxlab::defaultMriPath();
  CHECK(mri == "/usr/share/mricron/templates/ch2.nii.gz");
  if (std::filesystem::exists(mri)) { // Debian's mricron-data is installed (scripts/setup.sh lists it)
    for (const char* mode : {"composite", "iso", "mip"}) CHECK(hasScene(s, mri, mode));
    const auto it = std::find_if(s.begin(), s.end(), [&](const AccuracyScene& a) { return a.input == mri; });
    CHECK(it->modalityHint == "MR"); // NIfTI does not say: the MRI preset comes from the hint
  } else {
    CHECK_FALSE(std::any_of(s.begin(), s.end(), [&](const AccuracyScene& a) { return a.input == mri; }));
  }
  // The first study's scenes and the cheap Marschner-Lobb MIP keep the full variant set and
  // reference; the new ones are lighter.
  for (const AccuracyScene& a : s) {
    INFO(a.input << " " << a.label());
    const bool full = a.input == ml || (a.input == ct && (a.label() == "composite" || a.label() == "iso"));
    CHECK(a.quick != full);
    CHECK((a.maxRefSupersample == 0) == (full || a.label() == "mip")); // MIP: 2x2 rays (AccuracyScenes.cpp)
    CHECK(a.light == (a.label() == "composite-cut" || (a.input == mri && a.label() != "mip")));
    CHECK(a.minRefStepScale == (full ? 0.0 : 0.5)); // the new scenes' references step 1/8 voxel
  }
  // --quick: one light scene per data set.
  const std::vector<AccuracyScene> quick = voxlab::defaultAccuracyScenes(true);
  REQUIRE(!quick.empty());
  CHECK(quick[0].input == ml);
  CHECK(quick[0].label() == "composite");
  CHECK(quick.size() == std::size_t{1} + std::filesystem::exists(ct) + std::filesystem::exists(mri));
  for (const AccuracyScene& a : quick) {
    CHECK(a.light);
    CHECK(a.minRefStepScale == 0.5); // 1/8 voxel
  }
  if (std::filesystem::exists(ct)) CHECK(hasScene(quick, ct, "composite-cut"));
  if (std::filesystem::exists(mri)) CHECK(hasScene(quick, mri, "mip"));
  // Explicit inputs get the three modes; composite-cut is composite with the plane.
  const std::vector<AccuracyScene> one = voxlab::accuracyScenes({"generated:sphere:16"}, {});
  REQUIRE(one.size() == 3);
  CHECK(one[2].label() == "mip");
  const std::vector<AccuracyScene> cut = voxlab::accuracyScenes({"generated:sphere:16"}, {"composite-cut"});
  REQUIRE(cut.size() == 1);
  CHECK(cut[0].mode == "composite");
  CHECK(cut[0].cutPlane);
  voxlab::AccuracyArgs a;
  CHECK(voxlab::parseAccuracyArgs({"--modes", "levoy"}, a).empty());
  CHECK(voxlab::parseAccuracyArgs({"--modes", "mip,composite-cut"}, a).empty());
  CHECK(a.modes == std::vector<std::string>{"mip", "composite-cut"});
  CHECK_FALSE(voxlab::parseAccuracyArgs({"--modes", "minip"}, a).empty());
  // --quick: 128x128 and one reference ray per pixel, unless given.
  voxlab::AccuracyArgs q;
  REQUIRE(voxlab::parseAccuracyArgs({"--quick"}, q).empty());
  CHECK(q.study.width == 128);
  CHECK(q.study.height == 128);
  CHECK(q.study.refSupersample == 1);
  voxlab::AccuracyArgs q2;
  REQUIRE(voxlab::parseAccuracyArgs({"--size", "64x48", "--quick", "--ref-supersample", "2"}, q2).empty());
  CHECK(q2.study.width == 64);
  CHECK(q2.study.height == 48);
  CHECK(q2.study.refSupersample == 2);
  voxlab::AccuracyArgs full;
  REQUIRE(voxlab::parseAccuracyArgs({}, full).empty());
  CHECK(full.study.width == 256);
  CHECK(full.study.refSupersample == 2);
}

TEST_CASE("the light variant set: ours at three steps, Catmull-Rom, half size, VTK's at their steps",
          "[app][accuracy]") {
  auto names = [](const std::string& mode) {
    std::vector<std::string> n;
    for (const voxlab::AccuracyVariant& v : voxlab::accuracyVariants(mode, true, true)) n.push_back(v.name);
    return n;
  };
  const std::vector<std::string> mip{"linear step 2",      "linear step 1",      "linear step 0.5",
                                     "catmull-rom step 1", "linear step 1 image / 2", "fixedpoint step 2",
                                     "fixedpoint step 1",  "fixedpoint step 0.5", "gpu step 1"};
  CHECK(names("mip") == mip);
  // Composite adds the light at the voxels with the later termination, before VTK's.
  std::vector<std::string> composite = mip;
  composite.insert(composite.begin() + 5, {"linear step 1 lit at voxels", "linear step 1 lit at voxels early termination 0.999",
                                           "linear step 0.5 lit at voxels",
                                           "linear step 0.5 lit at voxels early termination 0.999"});
  CHECK(names("composite") == composite);
  const std::vector<std::string> iso{"linear step 2", "linear step 1", "linear step 0.5", "catmull-rom step 1",
                                     "linear step 1 image / 2", "gpu step 1"}; // fixed-point has no iso
  CHECK(names("iso") == iso);
  for (const voxlab::AccuracyVariant& v : voxlab::accuracyVariants("mip", false))
    CHECK(v.technique.mode == voxlab::core::RenderMode::Mip);
}

TEST_CASE("Levoy's study is ours only, with its pre-integration, and composite has the adaptive step",
          "[app][accuracy]") {
  auto find = [](const std::vector<voxlab::AccuracyVariant>& v, const std::string& name) {
    const auto it = std::find_if(v.begin(), v.end(), [&](const voxlab::AccuracyVariant& a) { return a.name == name; });
    return it == v.end() ? nullptr : &*it;
  };
  for (bool light : {false, true}) {
    const std::vector<voxlab::AccuracyVariant> levoy = voxlab::accuracyVariants("levoy", light, light);
    INFO("light set " << light);
    REQUIRE_FALSE(levoy.empty());
    for (const voxlab::AccuracyVariant& v : levoy) {
      CHECK(v.mapper == "voxlab"); // fixed-point's gradient opacity classifies another picture
      CHECK(v.technique.mode == voxlab::core::RenderMode::Levoy);
    }
  }
  const std::vector<voxlab::AccuracyVariant> full = voxlab::accuracyVariants("levoy", false);
  for (const char* name : {"linear step 2 pre-integrated", "linear step 1 pre-integrated"}) {
    INFO(name);
    REQUIRE(find(full, name));
    CHECK(find(full, name)->technique.preIntegration);
  }
  const std::vector<voxlab::AccuracyVariant> composite = voxlab::accuracyVariants("composite", false);
  REQUIRE(find(composite, "linear step 1 adaptive 0.02"));
  CHECK(find(composite, "linear step 1 adaptive 0.02")->technique.adaptiveStep == 0.02f);
  CHECK_FALSE(find(voxlab::accuracyVariants("composite", true), "linear step 1 adaptive 0.02")); // not quick
  REQUIRE(find(composite, "linear step 1 lit at voxels early termination 0.999"));
  CHECK(find(composite, "linear step 1 lit at voxels early termination 0.999")->technique.earlyTerminationAlpha == 0.999f);
}

TEST_CASE("the MIP reference is the field's maximum along each ray, between samples too", "[app][accuracy][reference]") {
  // f = x / 8 * (1 - ((z - 7.3) / 9)^2): along every ray down z the maximum is x / 8, at
  // z = 7.3, between voxels and between the reference's samples (step 1/16).
  const double zc = 7.3;
  auto f = [zc](double x, double, double z) { return x / 8.0 * (1.0 - (z - zc) * (z - zc) / 81.0); };
  const Grid<float> g = makeGrid<float>(9, 5, 17, [&](int x, int y, int z) { return f(x, y, z); });
  const double spacing[3] = {1, 1, 1};
  const int W = 18, H = 10;
  const FrameGeometry geo = orthoDownZ(g.dims, spacing, W, H, 0.0);
  RenderParams p;
  p.front.mode = RenderMode::Mip;
  p.front.transfer = greyOpaque();
  p.step = 1.0;
  for (bool analytic : {true, false}) {
    INFO((analytic ? "analytic field" : "Catmull-Rom of the voxels"));
    ReferenceOptions o;
    o.supersample = 2;
    o.stepScale = 1.0 / 16;
    o.threads = 1;
    if (analytic) o.field = f;
    std::vector<std::uint8_t> img(W * H * 4);
    REQUIRE(renderReference(g.view(), p, geo, 0.0f, 0, 0, W, H, o, img.data(), W));
    int checked = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        // The pixel's four rays sit at x +- a quarter pixel: their mean maximum is the centre's.
        const double xi = subpixelRay(geo, x + 0.5, y + 0.5, g.dims).origin.x;
        // Catmull-Rom repeats the border voxels, so it is exact (quadratic in z, linear in x)
        // one voxel in from the x faces; the analytic field everywhere.
        if (!analytic && (xi - 0.25 < 1.0 || xi + 0.25 > 7.0)) continue;
        INFO("pixel " << x << "," << y << " at x " << xi);
        const int expected = static_cast<int>(std::lround(255.0 * xi / 8.0));
        CHECK(std::abs(int(img[(y * W + x) * 4]) - expected) <= 1);
        CHECK(int(img[(y * W + x) * 4 + 3]) == 255);
        ++checked;
      }
    CHECK(checked >= (analytic ? W * H : W * H / 2));
  }
}

TEST_CASE("the cut-plane reference is unchanged on the kept side and empty on the removed side",
          "[app][accuracy][reference]") {
  const Grid<float> g = makeGrid<float>(17, 9, 17, [](int x, int y, int z) { return (x + y + z) / 40.0; });
  const double spacing[3] = {1, 1, 1};
  const int W = 34, H = 18;
  const FrameGeometry geo = orthoDownZ(g.dims, spacing, W, H, 0.0);
  RenderParams p = compositeParams(makeTable(0.0, 1.0, 64, [](double v) {
                                     return Rgba{float(v), 0.5f, float(1 - v), float(0.2 * v)};
                                   }),
                                   1.0);
  ReferenceOptions o;
  o.supersample = 2;
  o.stepScale = 0.25;
  o.threads = 1;
  std::vector<std::uint8_t> whole(W * H * 4), cut(W * H * 4);
  REQUIRE(renderReference(g.view(), p, geo, 0.0f, 0, 0, W, H, o, whole.data(), W));
  // The study's set-up: the near side composites through a table of opacity 0.
  RenderParams c = p;
  c.plane.enabled = true;
  c.plane.point = {8, 4, 8};
  c.back = c.front;
  c.back.transfer = constantTable({1, 1, 1, 0});
  SECTION("a plane across the image: the kept half equals the whole image there, the other half is empty") {
    c.plane.normal = {1, 0, 0}; // keeps x >= 8
    REQUIRE(renderReference(g.view(), c, geo, 0.0f, 0, 0, W, H, o, cut.data(), W));
    int kept = 0, removed = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const double xi = subpixelRay(geo, x + 0.5, y + 0.5, g.dims).origin.x;
        const std::size_t i = (static_cast<std::size_t>(y) * W + x) * 4;
        INFO("pixel " << x << "," << y << " at x " << xi);
        if (xi - 0.25 > 8.0) {
          for (int k = 0; k < 4; ++k) CHECK(cut[i + k] == whole[i + k]);
          CHECK(whole[i + 3] > 0);
          ++kept;
        } else if (xi + 0.25 < 8.0) {
          for (int k = 0; k < 4; ++k) CHECK(cut[i + k] == 0);
          ++removed;
        }
      }
    CHECK(kept >= W * H / 2 - H);
    CHECK(removed >= W * H / 2 - H);
  }
  SECTION("a plane facing away from the camera: only the far half composites, Beer-Lambert of half the depth") {
    const Grid<float> flat = makeGrid<float>(9, 9, 17, [](int, int, int) { return 0.5f; });
    const FrameGeometry fgeo = orthoDownZ(flat.dims, spacing, 8, 8, 0.0);
    RenderParams q = compositeParams(constantTable({1, 1, 1, 0.1f}), 1.0);
    q.plane.enabled = true;
    q.plane.point = {4, 4, 8};
    q.plane.normal = {0, 0, -1}; // the view direction: keeps z <= 8, the far half of 16
    q.back = q.front;
    q.back.transfer = constantTable({1, 1, 1, 0});
    std::vector<std::uint8_t> img(8 * 8 * 4);
    REQUIRE(renderReference(flat.view(), q, fgeo, 0.0f, 0, 0, 8, 8, o, img.data(), 8));
    CHECK(int(img[(4 * 8 + 4) * 4 + 3]) == static_cast<int>(beerLambert(0.1, 8.0) * 255.0 + 0.5));
  }
}

namespace {
std::vector<AccuracyPoint> studySmall(const std::string& mode, bool cutPlane, std::string& error) {
  // A smooth field (Marschner-Lobb this small is so under-sampled that every mapper is 5-20 dE
  // from its exact reference, which would hide a wrong plane); its reference is Catmull-Rom.
  const voxlab::LoadResult loaded = voxlab::loadVolume("generated:sphere:24");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  const voxlab::LoadedVolume& vol = loaded.volume;
  voxlab::applyPreset(voxlab::defaultPresetFor(vol.info.modality, vol.info.range[0]), vol.info.range[0],
                      vol.info.range[1], property);
  property->SetShade(1);
  voxlab::StudyOptions o;
  o.width = o.height = 48;
  o.frames = 1;
  o.refSupersample = 1;
  o.quick = true;
  o.cutPlane = cutPlane;
  return voxlab::studyScene(vol, property, nullptr, mode, o, nullptr, nullptr, error);
}

const AccuracyPoint* find(const std::vector<AccuracyPoint>& pts, const std::string& variant) {
  for (const AccuracyPoint& p : pts)
    if (p.variant == variant) return &p;
  return nullptr;
}
} // namespace

TEST_CASE("the MIP and cut-plane scenes study every mapper against their own reference", "[app][accuracy][gl]") {
  if (!std::getenv("DISPLAY")) VOXLAB_SKIP("no DISPLAY (run under xvfb-run)");
  std::string error;
  const std::vector<AccuracyPoint> mip = studySmall("mip", false, error);
  INFO(error);
  REQUIRE(error.empty());
  for (const AccuracyPoint& p : mip) {
    INFO(p.variant);
    CHECK(p.mode == "mip");
    CHECK(std::isfinite(p.meanDeltaE));
    // No knob that MIP does not have.
    for (const char* knob : {"Sobel", "opacity", "jitter", "early", "pre-integrated", "lit at", "normals"})
      CHECK(p.variant.find(knob) == std::string::npos);
  }
  REQUIRE(find(mip, "linear step 0.5"));
  REQUIRE(find(mip, "fixedpoint step 0.5"));
  REQUIRE(find(mip, "gpu step 1"));
  // Unshaded maxima: ours within 0.1 dE of the reference (measured 0.10), VTK's CPU mapper
  // within a few (measured 5.3: it samples the box faces, where this field peaks, differently).
  CHECK(find(mip, "linear step 0.5")->meanDeltaE < 0.5);
  CHECK(find(mip, "fixedpoint step 0.5")->meanDeltaE < 8.0);

  const std::vector<AccuracyPoint> cut = studySmall("composite", true, error);
  REQUIRE(error.empty());
  REQUIRE(find(cut, "linear step 0.5"));
  REQUIRE(find(cut, "fixedpoint step 0.5"));
  for (const AccuracyPoint& p : cut) CHECK(p.mode == "composite-cut");
  // VTK's mapper clips the same half-space ours cuts away (measured 0.14 ours, 0.20 VTK's; with
  // the plane off for VTK's mapper it was 26.6: the whole sphere instead of its cut face).
  CHECK(find(cut, "linear step 0.5")->meanDeltaE < 0.5);
  CHECK(find(cut, "fixedpoint step 0.5")->meanDeltaE < 0.6);
  // Iso has no cut-plane scene.
  CHECK(studySmall("iso", true, error).empty());
  CHECK(error == "the cutting plane scene is composite only");
}
