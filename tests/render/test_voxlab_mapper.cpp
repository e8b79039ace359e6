// voxlab::RayCastMapper end to end: against VTK's fixed-point mapper on the same generated
// scene, bit-identical across thread counts, and its interactive mode. Needs an X server.
#include <vtkSMPTools.h> // before anything that defines `emit` (TBB uses the word)

#include "OffscreenRender.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "render_window.h"
#include "core/ImageMetrics.h"
#include "vtk/MapperCatalog.h"
#include "vtk/RayCastMapper.h"

#include <catch2/catch.hpp>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace voxlab;
using Catch::Matchers::Contains;

namespace {
const std::filesystem::path kOut = VOXLAB_TEST_OUTPUT;

OffscreenResult render(const LoadedVolume& vol, vtkVolumeProperty* property, const char* mapper,
                       core::RenderMode mode) {
  OffscreenRequest req;
  req.leftMapper = mapper;
  req.width = 200;
  req.height = 200;
  req.timedFrames = 0;
  req.move.azimuth = 30;
  req.move.elevation = 20;
  req.move.zoom = 0.7;
  req.technique[0].mode = mode;
  req.technique[0].sampleDistance = 0.5; // both mappers take the same samples
  req.technique[0].interactiveAdjust = false;
  OffscreenResult r = renderOffscreen(vol, property, req);
  REQUIRE(r.ok);
  std::string error;
  writePng(r.image, (kOut / (std::string("voxlab_vs_") + mapper + "_" + core::modeName(mode) + ".png")).string(), error);
  return r;
}

double psnr(const RgbImage& a, const RgbImage& b) { return compare(a, b).psnr; }
} // namespace

TEST_CASE("our MIP and composite agree with vtkFixedPointVolumeRayCastMapper", "[render][gl][voxlab]") {
  const LoadResult loaded = loadVolume("generated:marschner-lobb:64");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("grey-ramp"), 0.0, 1.0, property);
  // Unshaded, same step, same transfer function: what is left is VTK's 15-bit fixed-point
  // positions and weights, its table quantisation and where a grazing ray enters the box. On
  // the default CT these scenes measure 40 dB; 30 dB leaves room for the generated volume's
  // sharp rings while a camera 5 degrees off (see test_vtk_mappers.cpp) falls below 24 dB.
  constexpr double kAgreementPsnr = 30.0;
  for (core::RenderMode mode : {core::RenderMode::Mip, core::RenderMode::Composite}) {
    const double p = psnr(render(loaded.volume, property, "voxlab", mode).image,
                          render(loaded.volume, property, "fixedpoint", mode).image);
    INFO(core::modeName(mode) << ": PSNR " << p << " dB");
    CHECK(p > kAgreementPsnr);
  }
}

TEST_CASE("the mapper prints its render plan", "[render][gl][voxlab]") {
  const LoadResult loaded = loadVolume("generated:sphere:32");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("grey-ramp"), loaded.volume.info.range[0], loaded.volume.info.range[1], property);
  property->ShadeOn(); // MIP must still build no gradients
  const OffscreenResult r = render(loaded.volume, property, "voxlab", core::RenderMode::Mip);
  CHECK_THAT(r.plan[0], Contains("mip, no shading, no gradients, no early termination"));
  CHECK_THAT(r.plan[0], Contains("gradient volume: not built"));
  const OffscreenResult c = render(loaded.volume, property, "voxlab", core::RenderMode::Composite);
  CHECK_THAT(c.plan[0], Contains("composite, Phong shading, reads gradients, early ray termination"));
}

TEST_CASE("our mapper's accuracy settings reach its render plan", "[render][gl][voxlab][settings]") {
  const LoadResult loaded = loadVolume("generated:sphere:32");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("grey-ramp"), loaded.volume.info.range[0], loaded.volume.info.range[1], property);
  property->ShadeOn();
  auto plan = [&](core::RenderMode mode, std::vector<std::pair<std::string, double>> settings) {
    OffscreenRequest req;
    req.leftMapper = "voxlab";
    req.width = req.height = 64;
    req.timedFrames = 0;
    req.technique[0].mode = mode;
    req.technique[0].interactiveAdjust = false;
    req.technique[0].mapperSettings = std::move(settings);
    req.window = testing::sharedRenderWindow();
    const OffscreenResult r = renderOffscreen(loaded.volume, property, req);
    REQUIRE(r.ok);
    return r.plan[0];
  };
  const std::string levoy = plan(core::RenderMode::Levoy, {{"pre_integration", 1}, {"lit_at_voxels", 1}});
  CHECK_THAT(levoy, Contains("Phong shading lit at the cell's 8 voxels"));
  CHECK_THAT(levoy, Contains("pre-integrated triangle (closed form per segment)"));
  CHECK_THAT(plan(core::RenderMode::Composite, {{"adaptive_step", 0.05}}), Contains("adaptive step: a step is split"));
  CHECK_THAT(plan(core::RenderMode::Composite, {{"normals", 2}}), Contains("normals from the reconstruction filter's derivative"));
  const std::string plain = plan(core::RenderMode::Composite, {});
  CHECK_THAT(plain, !Contains("adaptive step") && !Contains("8 voxels") && !Contains("pre-integrated"));
  // The catalogue refuses what the settings table does not allow.
  const MapperEntry* ours = findMapper("voxlab");
  REQUIRE(ours);
  vtkNew<RayCastMapper> mapper;
  CHECK(ours->setSetting(mapper, "normals", 1));
  CHECK(mapper->GetTechnique().gradientFilter == core::GradientFilter::Sobel);
  CHECK_FALSE(ours->setSetting(mapper, "normals", 3));
  CHECK_FALSE(ours->setSetting(mapper, "no_such_knob", 1));
}

TEST_CASE("images are bit-identical for 1 and 2 threads", "[render][gl][voxlab]") {
  const LoadResult loaded = loadVolume("generated:marschner-lobb:48");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("mri"), 0.0, 1.0, property);
  vtkSMPTools::Initialize(1);
  const RgbImage one = render(loaded.volume, property, "voxlab", core::RenderMode::Composite).image;
  vtkSMPTools::Initialize(2);
  const RgbImage two = render(loaded.volume, property, "voxlab", core::RenderMode::Composite).image;
  vtkSMPTools::Initialize(0); // back to the default
  REQUIRE(one.pixels.size() == two.pixels.size());
  CHECK(one.pixels == two.pixels);
}

TEST_CASE("interactive mode renders a coarser image while the camera moves", "[render][gl][voxlab]") {
  const LoadResult loaded = loadVolume("generated:sphere:32");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("grey-ramp"), loaded.volume.info.range[0], loaded.volume.info.range[1], property);
  vtkNew<RayCastMapper> mapper;
  mapper->SetInputData(loaded.volume.image);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(120, 120);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->SetDesiredUpdateRate(15.0); // what the interactor asks for while dragging
  window->Render();
  CHECK(mapper->GetLastFrameInteractive());
  const core::RenderParams coarse = mapper->BuildParams(volume, true);
  const core::RenderParams fine = mapper->BuildParams(volume, false);
  CHECK(coarse.step == 2.0 * fine.step);
  window->SetDesiredUpdateRate(0.0001); // still
  window->Render();
  CHECK_FALSE(mapper->GetLastFrameInteractive());
}

TEST_CASE("opaque geometry inside the volume ends the rays where it is", "[render][gl][voxlab]") {
  // A constant 33^3 volume (box 32 units deep), white, 0.05 opacity per unit, with an opaque
  // flat red sphere of radius 4 at its centre, seen along -z. The centre ray crosses 12 units of
  // volume before the sphere: alpha 1 - 0.95^12 = 0.46, so green = 0.46 (white over red). If
  // the ray ignored the sphere it would cross 32 units: green 1 - 0.95^32 = 0.81.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(33, 33, 33);
  image->AllocateScalars(VTK_FLOAT, 1);
  std::fill_n(static_cast<float*>(image->GetScalarPointer()), 33 * 33 * 33, 1.0f);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1, 1, 1);
  color->AddRGBPoint(2.0, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.05);
  opacity->AddPoint(2.0, 0.05);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  vtkNew<RayCastMapper> mapper;
  mapper->SetInputData(image);
  Technique t;
  t.sampleDistance = 0.25;
  t.interactiveAdjust = false;
  t.skipEmptySpace = false;
  mapper->SetTechnique(t);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(16, 16, 16);
  sphere->SetRadius(4);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(sphereMapper);
  actor->GetProperty()->SetColor(1, 0, 0);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AddActor(actor);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(101, 101);
  window->AddRenderer(renderer);
  renderer->GetActiveCamera()->SetFocalPoint(16, 16, 16);
  renderer->GetActiveCamera()->SetPosition(16, 16, 120);
  renderer->ResetCameraClippingRange();
  window->Render();
  const RgbImage shot = captureWindow(window);
  const std::uint8_t* centre = &shot.pixels[(50 * 101 + 50) * 3];
  INFO("centre pixel " << int(centre[0]) << " " << int(centre[1]) << " " << int(centre[2]));
  CHECK(centre[0] >= 250);
  // Discrete steps and the sphere's tessellation move the crossing by well under a unit:
  // +-0.05 covers +-1 unit of path.
  CHECK_THAT(centre[1] / 255.0, Catch::Matchers::WithinAbs(1.0 - std::pow(0.95, 12.0), 0.05));
}
