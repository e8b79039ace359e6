// First sight (issue 11, item 3): the grey window MIP, MinIP and the slicer open with, Levoy's
// triangle fitted to the histogram, and the document applying them only where nobody chose
// otherwise.
#include "Document.h"
#include "FirstSightLooks.h"
#include "GreyWindow.h"
#include "LevoyFit.h"
#include "MinIpCoverage.h"
#include "WindowLevel.h"

#include <catch2/catch.hpp>

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
// The window of generated:ramp:32 (values k/31, each on 32^2 voxels, 256 bins over [0, 1]):
// bin 0 holds 1/32 of the voxels, so the 1st percentile lies 0.32 into it, and the last bin
// (1.0) starts at 31/32, so the 99.5th lies 0.84 into it.
constexpr double kRampBottom = 0.32 / 256.0, kRampTop = 255.84 / 256.0;

// A sphere of `inside` in a background of 0, n^3 voxels, radius r voxels; with `blend` the
// surface is a linear partial-volume ramp one voxel wide.
vtkSmartPointer<vtkImageData> sphere(int n, double r, float inside, bool blend) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  vtkNew<vtkFloatArray> a;
  a->SetNumberOfValues(static_cast<vtkIdType>(n) * n * n);
  const double c = 0.5 * (n - 1);
  vtkIdType i = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x, ++i) {
        const double d = std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c));
        const double w = blend ? std::clamp(r - d + 0.5, 0.0, 1.0) : (d <= r ? 1.0 : 0.0);
        a->SetValue(i, static_cast<float>(inside * w));
      }
  image->GetPointData()->SetScalars(a);
  return image;
}

VolumeInfo ctInfo() {
  VolumeInfo info;
  info.scalarType = "short";
  info.range[0] = -1024;
  info.range[1] = 3072;
  info.histogram.minValue = -1024;
  info.histogram.maxValue = 3072; // 256 bins of 16 HU
  info.histogram.counts.assign(256, 0);
  info.histogram.counts[0] = 96000; // air: most of the volume
  for (int b = 64; b < 128; ++b) info.histogram.counts[static_cast<std::size_t>(b)] = 1000; // 0 .. 1024 HU
  return info;
}
} // namespace

TEST_CASE("the projection window: the file's, else percentiles of the voxels that are not background", "[app][first-sight]") {
  SECTION("CT: air is left out, the window spans the tissue between its 1st and 99.5th percentile") {
    const VolumeInfo ct = ctInfo();
    CHECK(firstForegroundBin(ct) == 33); // the first bin whose centre lies above -500 HU (-488)
    const WindowLevel w = projectionWindow(ct);
    const double bottom = -1024 + (64 + 0.01 * 64) * 16, top = -1024 + (64 + 0.995 * 64) * 16;
    CHECK_THAT(w.level - 0.5 * w.width, WithinAbs(bottom, 1e-9));
    CHECK_THAT(w.level + 0.5 * w.width, WithinAbs(top, 1e-9));
    // With air counted (the slice views' percentile) the 1st percentile would be air.
    CHECK(histogramPercentile(ct, kProjectionLowPercentile) < -1000);
  }
  SECTION("the file's window wins") {
    VolumeInfo ct = ctInfo();
    ct.hasWindow = true;
    ct.windowWidth = 2000;
    ct.windowLevel = 500;
    CHECK(projectionWindow(ct) == WindowLevel{2000, 500});
  }
  SECTION("zero padding: a lowest bin above kBackgroundShare is background, below it is data") {
    VolumeInfo mr;
    mr.scalarType = "unsigned short";
    mr.range[0] = 0;
    mr.range[1] = 256;
    mr.histogram.minValue = 0;
    mr.histogram.maxValue = 256;
    mr.histogram.counts.assign(256, 10);
    mr.histogram.counts[0] = 2000; // 2000 of 4550: background
    CHECK(firstForegroundBin(mr) == 1);
    mr.histogram.counts[0] = 10;
    CHECK(firstForegroundBin(mr) == 0);
  }
}

TEST_CASE("the grey window function: black to white over the window, transparent below it", "[app][first-sight]") {
  const TransferFunction tf = greyWindowTransfer(WindowLevel{100, 50}, -100, 300);
  REQUIRE(tf.color().size() == 2);
  CHECK(tf.color().front().x == 0.0);
  CHECK(tf.color().front().r == 0.0);
  CHECK(tf.color().back().x == 100.0);
  CHECK(tf.color().back().g == 1.0);
  CHECK(tf.opacityAt(-50) == 0.0);
  CHECK_THAT(tf.opacityAt(kOpacityRiseShare * 100 / 2), WithinAbs(0.5, 1e-12));
  CHECK(tf.opacityAt(250) == 1.0);
  const ColorPoint mid = tf.colorAt(25);
  CHECK_THAT(mid.r, WithinAbs(0.25, 1e-12));
  CHECK(isWindowedMode(core::RenderMode::Mip));
  CHECK(isWindowedMode(core::RenderMode::MinIp));
  CHECK(isWindowedMode(core::RenderMode::Slicer));
  CHECK_FALSE(isWindowedMode(core::RenderMode::Composite));
  CHECK_FALSE(isWindowedMode(core::RenderMode::Levoy));
}

TEST_CASE("Levoy's triangle fitted to a sphere of 100 in 0 has its apex at the boundary value 50", "[app][first-sight][levoy]") {
  SECTION("a hard step: no voxel between the modes, the apex is their midpoint") {
    const LevoyTriangleFit fit = fitLevoyTriangle(computeGradientHistogram(sphere(40, 12, 100.0f, false)));
    REQUIRE(fit.found);
    CHECK_THAT(fit.apex, WithinAbs(50.0, 1.0)); // half a bin of rounding at each mode
    CHECK_THAT(fit.modes[0], WithinAbs(0.0, 1.0));
    CHECK_THAT(fit.modes[1], WithinAbs(100.0, 1.0));
    CHECK_THAT(fit.radiusFraction, WithinAbs(kRadiusShareOfStep, 0.01));
  }
  SECTION("a partial-volume surface: the largest mean gradient lies mid-step") {
    const LevoyTriangleFit fit = fitLevoyTriangle(computeGradientHistogram(sphere(40, 12, 100.0f, true)));
    REQUIRE(fit.found);
    CHECK_THAT(fit.apex, WithinAbs(50.0, 10.0)); // central differences across a one-voxel ramp
    CHECK(fit.apex > fit.modes[0]);
    CHECK(fit.apex < fit.modes[1]);
  }
  SECTION("a constant volume has no boundary") {
    CHECK_FALSE(fitLevoyTriangle(computeGradientHistogram(sphere(16, 0, 0.0f, false))).found);
  }
}

TEST_CASE("the document gives a projection the data's grey window, and only where nobody chose otherwise", "[app][first-sight]") {
  Document doc;
  LoadResult ramp = loadVolume("generated:ramp:32");
  REQUIRE(ramp.ok);
  doc.setVolume(ramp.volume);
  const TransferFunction preset = doc.session().tf(TransferChoice::Front);
  auto switchTo = [&](int side, core::RenderMode mode) {
    Session s = doc.session();
    s.side(side).mode = mode;
    doc.setSession(s);
  };

  switchTo(0, core::RenderMode::Mip);
  const TransferFunction& grey = doc.session().tf(TransferChoice::Front);
  REQUIRE(grey.color().size() == 2);
  CHECK_THAT(grey.color().front().x, WithinAbs(kRampBottom, 1e-6));
  CHECK_THAT(grey.color().back().x, WithinAbs(kRampTop, 1e-6));
  CHECK(grey.color().back().r == 1.0);
  CHECK(doc.session().tf(TransferChoice::Back) == preset); // no side shows the back one in MIP

  switchTo(1, core::RenderMode::MinIp); // already windowed: unchanged
  CHECK(doc.session().tf(TransferChoice::Front) == grey);
  switchTo(0, core::RenderMode::Composite);
  CHECK(doc.session().tf(TransferChoice::Front) == grey); // the right side still shows it in MinIP
  switchTo(1, core::RenderMode::Composite);
  CHECK(doc.session().tf(TransferChoice::Front) == preset); // nobody edited the window: restored

  SECTION("a function the user edited stays when the mode changes") {
    TransferFunction mine = preset;
    mine.insertOpacity({0.5, 0.9});
    Session s = doc.session();
    s.tf(TransferChoice::Front) = mine;
    doc.setSession(s);
    switchTo(0, core::RenderMode::Mip);
    CHECK(doc.session().tf(TransferChoice::Front) == mine);
  }
  SECTION("an edit of the window stays when the mode is left") {
    switchTo(0, core::RenderMode::Slicer);
    TransferFunction edited = doc.session().tf(TransferChoice::Front);
    edited.insertOpacity({0.5, 0.2});
    Session s = doc.session();
    s.tf(TransferChoice::Front) = edited;
    doc.setSession(s);
    switchTo(0, core::RenderMode::Composite);
    CHECK(doc.session().tf(TransferChoice::Front) == edited);
  }
  SECTION("a preset made for MIP applies as given, and keeps its function on a mode round trip") {
    REQUIRE(doc.applyPreset("ct-mip"));
    const TransferFunction mip = doc.session().tf(TransferChoice::Front);
    REQUIRE(doc.session().sides[0].mode == core::RenderMode::Mip);
    switchTo(0, core::RenderMode::Composite);
    switchTo(1, core::RenderMode::Composite);
    switchTo(0, core::RenderMode::Mip);
    CHECK(doc.session().tf(TransferChoice::Front) == mip);
  }
  SECTION("a saved session applies as given: its function stays, then and on later mode changes") {
    Session saved = doc.session();
    saved.side(0).mode = core::RenderMode::Mip; // saved with the preset's function
    doc.setSession(saved, true);
    CHECK(doc.session().tf(TransferChoice::Front) == preset);
    switchTo(1, core::RenderMode::MinIp);
    CHECK(doc.session().tf(TransferChoice::Front) == preset);
  }
  SECTION("a volume loaded while a side is in MIP opens with its window") {
    switchTo(0, core::RenderMode::Mip);
    LoadResult again = loadVolume("generated:ramp:32");
    REQUIRE(again.ok);
    doc.setVolume(again.volume);
    CHECK_THAT(doc.session().tf(TransferChoice::Front).color().front().x, WithinAbs(kRampBottom, 1e-6));
  }
}

TEST_CASE("the document fits Levoy's triangle when Levoy is chosen and nobody placed it", "[app][first-sight][levoy]") {
  Document doc;
  LoadedVolume v;
  v.image = sphere(32, 10, 100.0f, false);
  describeImage(v.image, v.info);
  v.source = "sphere";
  doc.setVolume(v);
  Session s = doc.session();
  s.side(0).mode = core::RenderMode::Levoy;
  doc.setSession(s);
  const SideLook& look = doc.session().sides[0].front;
  CHECK_THAT(look.levoyBase, WithinAbs(50.0, 1.0));
  CHECK_THAT(look.levoyRadiusFraction, WithinAbs(kRadiusShareOfStep, 0.01));
  CHECK(levoyTriangleUnplaced(doc.session().sides[1].front)); // the right side stays composite

  // A triangle the user placed is kept when Levoy is chosen again.
  s = doc.session();
  s.side(0).mode = core::RenderMode::Composite;
  s.side(0).front.levoyBase = 80.0f;
  doc.setSession(s);
  s = doc.session();
  s.side(0).mode = core::RenderMode::Levoy;
  doc.setSession(s);
  CHECK(doc.session().sides[0].front.levoyBase == 80.0f);
}

TEST_CASE("a MinIP of the whole volume is empty when its faces hold only values the function hides", "[app][first-sight][minip]") {
  // A sphere of 100 in 0: every face voxel is 0.
  vtkSmartPointer<vtkImageData> image = sphere(20, 6, 100.0f, false);
  const core::Histogram faces = faceHistogram(image, 0.0, 100.0);
  std::uint64_t total = 0;
  for (auto c : faces.counts) total += c;
  CHECK(total == 3u * 20 * 20); // one entry per line along each axis
  CHECK(faces.counts[0] == total);

  const TransferFunction window = greyWindowTransfer(WindowLevel{50, 75}, 0.0, 100.0); // hides below 50
  CHECK_THAT(lowestVisibleValue(window), WithinAbs(50.0 + kTransparentOpacity * kOpacityRiseShare * 50, 1e-9));
  CHECK(visibleFaceShare(faces, window) == 0.0);
  CHECK(wholeVolumeMinIpIsEmpty(faces, window));

  TransferFunction air = window;
  air.insertOpacity({0.0, 0.5}); // the background shows: every ray's minimum is visible
  CHECK(visibleFaceShare(faces, air) == 1.0);
  CHECK_FALSE(wholeVolumeMinIpIsEmpty(faces, air));

  // A ramp along x: lines along x end at 0 (hidden); along y and z they hold x / 15, hidden at x = 0.
  LoadResult ramp = loadVolume("generated:ramp:16");
  REQUIRE(ramp.ok);
  const core::Histogram rampFaces = faceHistogram(ramp.volume.image, 0.0, 1.0);
  CHECK_THAT(visibleFaceShare(rampFaces, TransferFunction(0.0, 1.0)), WithinAbs(1.0 - (256.0 + 32.0) / 768.0, 1e-12));
  CHECK_FALSE(wholeVolumeMinIpIsEmpty(rampFaces, TransferFunction(0.0, 1.0)));
}
