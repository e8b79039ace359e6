// A saved session renders headless (through `voxlab render --session`) to the same image as the
// same settings set up by hand. Needs an X server.
#include <vtkSMPTools.h> // before anything that defines `emit` (TBB uses the word)

#include "Cli.h"
#include "OffscreenRender.h"
#include "SceneSetup.h"
#include "Session.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "render_window.h"

#include <catch2/catch.hpp>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkVolumeProperty.h>

#include <cstring>
#include <filesystem>

using namespace voxlab;

namespace {
const std::filesystem::path kOut = VOXLAB_TEST_OUTPUT;
constexpr int kWidth = 240, kHeight = 160;

RgbImage readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  RgbImage out;
  out.width = dims[0];
  out.height = dims[1];
  REQUIRE(img->GetNumberOfScalarComponents() == 3);
  out.pixels.resize(static_cast<std::size_t>(dims[0]) * dims[1] * 3);
  std::memcpy(out.pixels.data(), img->GetScalarPointer(), out.pixels.size());
  return out;
}

// One side of a side-by-side image (0: left, 1: right).
RgbImage half(const RgbImage& img, int side) {
  RgbImage out;
  out.width = img.width / 2;
  out.height = img.height;
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  for (int y = 0; y < out.height; ++y) {
    const auto* row = img.pixels.data() + (static_cast<std::size_t>(y) * img.width + side * out.width) * 3;
    std::copy(row, row + out.width * 3, out.pixels.data() + static_cast<std::size_t>(y) * out.width * 3);
  }
  return out;
}
} // namespace

TEST_CASE("a saved session renders headless to the image of the same settings", "[render][gl][session]") {
  const LoadResult loaded = loadVolume("generated:marschner-lobb:48");
  REQUIRE(loaded.ok);
  const LoadedVolume& vol = loaded.volume;
  const TransferPreset& preset = *findPreset("grey-ramp");

  // The scene by hand: iso surface in front of an oblique plane, composite behind it, shaded;
  // on the right VTK's fixed-point mapper in MIP.
  vtkNew<vtkVolumeProperty> property;
  applyPreset(preset, vol.info.range[0], vol.info.range[1], property);
  property->SetShade(1);
  property->SetSpecular(0.5);
  OffscreenRequest req;
  req.leftMapper = "voxlab";
  req.rightMapper = "fixedpoint";
  req.width = kWidth;
  req.height = kHeight;
  req.timedFrames = 0;
  Technique& t = req.technique[0];
  t.mode = core::RenderMode::Isosurface;
  t.front.isoValue = 0.45f;
  t.front.isoColor = Rgb{0.9f, 0.6f, 0.3f};
  t.backMode = core::RenderMode::Composite;
  t.sampleDistance = 0.5;
  t.interactiveAdjust = false;
  t.cutPlane = true;
  const double n[3] = {0.6, 0.0, 0.8};
  for (int i = 0; i < 3; ++i) {
    const double centre = vol.info.origin[i] + 0.5 * (vol.info.dims[i] - 1) * vol.info.spacing[i];
    t.planeNormal[i] = n[i];
    t.planePoint[i] = centre + 3.0 * n[i];
  }
  req.technique[1].mode = core::RenderMode::Mip;
  req.technique[1].sampleDistance = 0.5;
  req.technique[1].interactiveAdjust = false;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(120, -60, 90);
  camera->SetFocalPoint(23.5, 23.5, 23.5);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  req.camera = camera;
  req.window = testing::sharedRenderWindow();
  const OffscreenResult direct = renderOffscreen(vol, property, req);
  REQUIRE(direct.ok);

  // The same as a session, saved, then rendered by the command line.
  Session s = defaultSession(vol, preset);
  s.source = "generated:marschner-lobb:48";
  s.camera = captureCamera(camera);
  for (SideSettings& side : s.sides) {
    side.shading.enabled = true;
    side.shading.specular = 0.5;
    side.stepVoxels = 0.5; // unit spacing
    side.interactive = false;
  }
  s.side(0).mapper = "voxlab";
  s.side(0).mode = core::RenderMode::Isosurface;
  s.side(0).front.isoValue = 0.45f;
  s.side(0).front.isoColor = Rgb{0.9f, 0.6f, 0.3f};
  s.side(0).backMode = core::RenderMode::Composite;
  s.side(1).mapper = "fixedpoint";
  s.side(1).mode = core::RenderMode::Mip;
  s.plane.enabled = true;
  REQUIRE(s.plane.setNormal(0.6, 0.0, 0.8));
  s.plane.offset = 3.0;
  const std::string sessionPath = (kOut / "session_render.json").string();
  QString error;
  REQUIRE(saveSession(QString::fromStdString(sessionPath), s, error));
  const std::string shot = (kOut / "session_render.png").string();
  std::filesystem::remove(shot);
  REQUIRE(runRenderCommand({"--session", sessionPath, "--out", shot, "--size",
                            std::to_string(kWidth) + "x" + std::to_string(kHeight)}) == 0);
  const RgbImage fromSession = readPng(shot);
  std::string writeError;
  writePng(direct.image, (kOut / "session_render_direct.png").string(), writeError);

  // Both are CPU renders of identical parameters; anything below 50 dB on our side means a
  // setting was lost or changed on the way through the file. VTK 9.1's fixed-point MIP is not
  // repeatable within one process (a second render of the same scene, in a new mapper, came
  // out 13.7 dB apart in about one of three tries, with one thread or several), so its side
  // is checked by what the session asks of it: its label, mapper and mode.
  constexpr double kSamePsnr = 50.0;
  const core::ImageDifference d = compare(half(direct.image, 0), half(fromSession, 0));
  INFO("our side: PSNR " << d.psnr << " dB");
  CHECK(d.psnr > kSamePsnr);
  CHECK_THAT(direct.label[1], Catch::Matchers::Contains("fixed-point") && Catch::Matchers::Contains("mip"));

  // One worker thread (vtkSMPTools::LocalScope) renders the very same image on our side.
  for (SideSettings& side : s.sides) side.threads = 1;
  const OffscreenResult oneThread = renderSession(s, vol, kWidth, kHeight, testing::sharedRenderWindow());
  REQUIRE(oneThread.ok);
  writePng(oneThread.image, (kOut / "session_render_one_thread.png").string(), writeError);
  CHECK(compare(half(direct.image, 0), half(oneThread.image, 0)).psnr > kSamePsnr);
  CHECK(oneThread.label[1] == direct.label[1]);

  // And the session is not trivially equal to any image: dropping the plane changes it.
  s.plane.enabled = false;
  const OffscreenResult uncut = renderSession(s, vol, kWidth, kHeight, testing::sharedRenderWindow());
  REQUIRE(uncut.ok);
  CHECK(compare(half(direct.image, 0), half(uncut.image, 0)).psnr < 35.0);
}
