// The command line as main() runs it (dispatchCommand, parseRenderArgs, runRenderCommand), without
// spawning the process: --help everywhere, the window's default pair in `render`, and the
// viewer's and render's shared rejection of bad mappers and modes.
#include "Cli.h"
#include "ComparisonView.h"
#include "MainWindow.h"
#include "AccuracyStudy.h"
#include "Version.h"
#include "ui_test_helpers.h"
#include "vtk/MapperCatalog.h"

#include <catch2/catch.hpp>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QSettings>

#include <sstream>

using namespace voxlab;

namespace {
struct Run {
  Dispatch d;
  std::string out, err;
};
Run dispatch(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  Run r{dispatchCommand(args, out, err), {}, {}};
  r.out = out.str();
  r.err = err.str();
  return r;
}
} // namespace

TEST_CASE("--help on every subcommand prints its usage and exits 0", "[cli]") {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"render", "--help"}, {"render", "--mapper", "gpu", "-h"},
                                             {"info", "--help"}, {"bench", "accuracy", "--help"}}) {
    INFO(args[0] << " " << args[1]);
    const Run r = dispatch(args);
    REQUIRE(r.d.exitCode.has_value());
    CHECK(*r.d.exitCode == 0);
    CHECK(r.err.empty());
    REQUIRE(r.d.command != nullptr);
    CHECK(r.out == r.d.command->usage());
  }
  CHECK(dispatch({"render", "--help"}).out.find("usage: voxlab render") == 0);
  CHECK(dispatch({"bench", "accuracy", "--help"}).out == accuracyUsage());
  CHECK(dispatch({"info", "-h"}).out.find("usage: voxlab info") == 0);

  // The bench group: --help lists its members; without one it is an error naming them.
  const Run bench = dispatch({"bench", "--help"});
  REQUIRE(bench.d.exitCode);
  CHECK(*bench.d.exitCode == 0);
  CHECK(bench.out.find("accuracy") != std::string::npos);
  const Run bare = dispatch({"bench"});
  REQUIRE(bare.d.exitCode);
  CHECK(*bare.d.exitCode == 2);
  CHECK(bare.err.find("accuracy") != std::string::npos);
  const Run unknown = dispatch({"bench", "nope"});
  REQUIRE(unknown.d.exitCode);
  CHECK(*unknown.d.exitCode == 2);
  CHECK(unknown.err.find("no bench named 'nope'") != std::string::npos);
}

TEST_CASE("voxlab --help lists every subcommand and the viewer's options", "[cli]") {
  const Run r = dispatch({"--help"});
  REQUIRE(r.d.exitCode);
  CHECK(*r.d.exitCode == 0);
  for (const Subcommand& c : subcommands()) {
    INFO(c.name);
    CHECK(r.out.find("voxlab " + c.name + " ") != std::string::npos);
    CHECK(r.out.find(c.usage()) != std::string::npos);
  }
  for (const char* option : {"--left", "--right", "--left-mode", "--right-mode", "--single", "--preset", "--screenshot"}) {
    CHECK(r.out.find(option) != std::string::npos);
  }
  CHECK(r.out.find("bench accuracy") != std::string::npos);
  CHECK(dispatch({"--single", "--help"}).out == r.out);
  const Run version = dispatch({"--version"});
  CHECK(*version.d.exitCode == 0);
  CHECK(version.out == std::string("voxlab ") + VOXLAB_VERSION + "\n"); // project(VoxLab VERSION ...)
  CHECK(std::string(VOXLAB_VERSION).find('.') != std::string::npos);
}

TEST_CASE("the viewer rejects bad --left/--right/--left-mode/--right-mode with render's messages", "[cli]") {
  const std::string mappers = "(one of " + mapperIdList() + ")";
  for (const char* flag : {"--left", "--right"}) {
    const Run r = dispatch({"head.nii", flag, "nope"});
    REQUIRE(r.d.exitCode);
    CHECK(*r.d.exitCode == 2);
    CHECK(r.err.find(std::string("voxlab: ") + flag + ": unknown mapper 'nope' " + mappers) == 0);
  }
  for (const char* flag : {"--left-mode", "--right-mode"}) {
    const Run r = dispatch({flag, "sideways"});
    REQUIRE(r.d.exitCode);
    CHECK(*r.d.exitCode == 2);
    CHECK(r.err.find(std::string("voxlab: ") + flag +
                     " must be one of slicer, mip, minip, composite, iso, levoy; got 'sideways'") == 0);
  }
  // `render` says the same about the same values (after its own flag's name).
  RenderArgs ra;
  CHECK(parseRenderArgs({"--mapper", "nope", "--out", "x.png"}, ra) == "--mapper: unknown mapper 'nope' " + mappers);
  CHECK(parseRenderArgs({"--right", "nope", "--out", "x.png"}, ra) == checkMapper("--right", "nope"));
  RenderArgs rb;
  CHECK(parseRenderArgs({"--mode", "sideways", "--out", "x.png"}, rb) == checkMode("--mode", "sideways"));
  CHECK(checkMode("--left-mode", "sideways") ==
        "--left-mode must be one of slicer, mip, minip, composite, iso, levoy; got 'sideways'");
  const Run missing = dispatch({"--left"});
  REQUIRE(missing.d.exitCode);
  CHECK(*missing.d.exitCode == 2);
  CHECK(missing.err.find("--left needs a value") != std::string::npos);
  CHECK(*dispatch({"--lefty", "gpu"}).d.exitCode == 2);

  // Good values pass through to the window's options.
  const Run ok = dispatch({"scan.nii.gz", "--left", "gpu", "--right-mode", "mip", "--single"});
  CHECK_FALSE(ok.d.exitCode);
  CHECK(ok.d.command == nullptr);
  CHECK(ok.d.viewer.source == "scan.nii.gz");
  CHECK(ok.d.viewer.leftMapper == "gpu");
  CHECK(ok.d.viewer.rightMode == "mip");
  CHECK(ok.d.viewer.single);
}

TEST_CASE("render without --mapper renders the pair the window opens with", "[cli][ui][gl]") {
  testing::app();
  RenderArgs a;
  REQUIRE(parseRenderArgs({"--out", "x.png"}, a).empty());
  // A window with nothing remembered and nothing on its command line.
  QSettings settings;
  for (const char* key : {"view/leftMapper", "view/rightMapper", "view/leftMode", "view/rightMode", "view/layout"}) {
    settings.remove(key);
  }
  MainWindow window(WindowOptions{});
  ComparisonScene& scene = window.view()->scene();
  CHECK(a.request.leftMapper == scene.mapperId(Side::Left));
  CHECK(a.request.rightMapper == scene.mapperId(Side::Right));
  CHECK(a.request.leftMapper == "voxlab");
  CHECK(a.request.rightMapper == "fixedpoint");
  CHECK(a.request.technique[0].mode == scene.technique(Side::Left).mode);
  CHECK(a.request.technique[1].mode == scene.technique(Side::Right).mode);
  CHECK(scene.layout() == ViewLayout::SideBySide);
  // --mapper alone is one view; --right alone keeps the default left.
  RenderArgs one;
  REQUIRE(parseRenderArgs({"--mapper", "gpu", "--out", "x.png"}, one).empty());
  CHECK(one.request.rightMapper.empty());
  RenderArgs right;
  REQUIRE(parseRenderArgs({"--right", "gpu", "--out", "x.png"}, right).empty());
  CHECK(right.request.leftMapper == "voxlab");
  CHECK(right.request.rightMapper == "gpu");
  RenderArgs noOut;
  CHECK(parseRenderArgs({}, noOut) == "--out FILE.png is required");

  // And it really renders both sides into one image.
  const QString out = QDir(VOXLAB_TEST_OUTPUT).filePath("cli_default_pair.png");
  QFile::remove(out);
  REQUIRE(runRenderCommand({"--input", "generated:sphere:24", "--size", "96x48", "--frames", "0", "--out",
                            out.toStdString()}) == 0);
  const QImage image(out);
  REQUIRE_FALSE(image.isNull());
  CHECK(image.size() == QSize(96, 48));
  CHECK(testing::stddevOfLuma(image.copy(0, 0, 48, 48)) > 5.0);
  CHECK(testing::stddevOfLuma(image.copy(48, 0, 48, 48)) > 5.0);
}

TEST_CASE("render --crop takes six data coordinates, refuses anything else and crops both sides", "[ui][cli][crop]") {
  testing::app();
  RenderArgs ok;
  REQUIRE(parseRenderArgs({"--crop", "0,10.5,-2,3,4,5", "--out", "x.png"}, ok).empty());
  CHECK(ok.request.technique[0].cropping);
  const double expected[6] = {0, 10.5, -2, 3, 4, 5};
  for (int i = 0; i < 6; ++i) CHECK(ok.request.technique[0].croppingPlanes[i] == expected[i]);
  for (const char* bad : {"0,1,2,3,4", "0,1,2,3,4,5,6", "1,0,0,1,0,1", "0,1,a,1,0,1", "0,1,1,1,0,1", ""}) {
    RenderArgs r;
    INFO(bad);
    CHECK(parseRenderArgs({"--crop", bad, "--out", "x.png"}, r) ==
          std::string("--crop needs X0,X1,Y0,Y1,Z0,Z1 in data coordinates with each minimum below its maximum, got '") +
              bad + "'");
  }
  RenderArgs none;
  CHECK(parseRenderArgs({"--out", "x.png", "--crop"}, none) == "--crop needs a value");
  CHECK(renderUsage().find("[--crop X0,X1,Y0,Y1,Z0,Z1]") != std::string::npos);
  const QString out = QDir(VOXLAB_TEST_OUTPUT).filePath("cli_crop.png");
  // A box beside the volume (bounds 0..15) is refused once the volume is known.
  CHECK(runRenderCommand({"--input", "generated:sphere:16", "--crop", "20,30,0,15,0,15", "--frames", "0", "--out",
                          out.toStdString()}) == 2);
  // Cropped to its left half (x <= 7.5), both sides of the default pair leave their right half empty.
  QFile::remove(out);
  REQUIRE(runRenderCommand({"--input", "generated:sphere:16", "--crop", "0,7.5,0,15,0,15", "--size", "128x64",
                            "--frames", "0", "--no-labels", "--out", out.toStdString()}) == 0);
  const QImage image(out);
  REQUIRE(image.size() == QSize(128, 64));
  for (int side = 0; side < 2; ++side) {
    INFO("side " << side);
    const QImage view = image.copy(64 * side, 0, 64, 64);
    CHECK(testing::stddevOfLuma(view.copy(0, 0, 30, 64)) > 2.0);  // the kept half shows the volume
    CHECK(testing::stddevOfLuma(view.copy(35, 0, 29, 64)) < 0.5); // the cropped half is background
  }
}
