// VTK's GPU mapper as VoxLab configures it (renderers/vtk/GpuMapper.h, Technique.cpp), on
// minimal scenes small enough for llvmpipe: an unshaded constant medium against Beer-Lambert,
// and a shaded analytic volume against the exact reference, with VTK 9.1's own headlight shading
// (the catalogue settings vtk_ambient, vtk_point_light) as the control that must fail the bound.
// Needs an X server (ctest runs under Xvfb). docs/accuracy.md, "VTK's GPU mapper: configuration
// and remaining error", has the table these print.
#include "OffscreenRender.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/AnalyticField.h"
#include "core/ImageMetrics.h"
#include "vtk/BuiltinMappers.h"

#include <catch2/catch.hpp>

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

using namespace voxlab;

namespace {

using Settings = std::vector<std::pair<std::string, double>>;

OffscreenResult renderSide(vtkRenderWindow* window, const LoadedVolume& vol, vtkVolumeProperty* property,
                           const std::string& mapper, const Technique& t, int size, vtkCamera* camera = nullptr) {
  OffscreenRequest req;
  req.leftMapper = mapper;
  req.width = req.height = size;
  req.timedFrames = 0;
  req.labels = false;
  req.window = window;
  req.camera = camera;
  req.technique[0] = t;
  req.technique[0].interactiveAdjust = false;
  return renderOffscreen(vol, property, req);
}

} // namespace

TEST_CASE("VTK's GPU mapper: an unshaded constant medium follows Beer-Lambert", "[render][gl][gpu-config]") {
  // A 16^3 volume of ones, one colour and opacity a per unit distance u; the centre ray of a
  // parallel view down z crosses L = 15 world units: colour c (1 - T) + background T with
  // T = (1 - a)^(L / u), whatever the step (opacity correction) and the unit distance.
  constexpr int n = 16;
  LoadedVolume vol;
  vol.image = vtkSmartPointer<vtkImageData>::New();
  vol.image->SetDimensions(n, n, n);
  vtkNew<vtkFloatArray> ones;
  ones->SetNumberOfValues(n * n * n);
  for (vtkIdType i = 0; i < n * n * n; ++i) ones->SetValue(i, 1.0f);
  vol.image->GetPointData()->SetScalars(ones);
  const double c[3] = {1.0, 0.6, 0.3}, bg[3] = {0.08, 0.09, 0.11}; // bg: ComparisonScene's background
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(7.5, 7.5, 7.5);
  camera->SetPosition(7.5, 7.5, 200);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelProjection(1);
  camera->SetParallelScale(12);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  struct Case {
    double alpha, unit, stepVoxels;
  };
  for (const Case k : {Case{0.05, 1.0, 0.5}, Case{0.05, 1.0, 1.0}, Case{0.2, 4.0, 0.3}, Case{0.02, 0.5, 0.7}}) {
    vtkNew<vtkVolumeProperty> p;
    vtkNew<vtkColorTransferFunction> ctf;
    ctf->AddRGBPoint(0, c[0], c[1], c[2]);
    ctf->AddRGBPoint(2, c[0], c[1], c[2]);
    vtkNew<vtkPiecewiseFunction> otf;
    otf->AddPoint(0, k.alpha);
    otf->AddPoint(2, k.alpha);
    p->SetColor(ctf);
    p->SetScalarOpacity(otf);
    p->SetScalarOpacityUnitDistance(k.unit);
    p->SetInterpolationTypeToLinear();
    Technique t;
    t.sampleDistance = k.stepVoxels;
    const OffscreenResult r = renderSide(window, vol, p, mapper_id::kGpu, t, 64, camera);
    REQUIRE(r.ok);
    const std::uint8_t* px = &r.image.pixels[3 * (32 * 64 + 32)];
    // VTK's GPU mapper takes whole steps from the entry and stops at the last one inside, so
    // it may integrate up to one step less than L: the pixel must lie between the values for
    // lengths L - step and L, widened by 8-bit rounding (0.5) and llvmpipe's float (0.25).
    // Measured here: within 0.5 of the value at L at steps of 0.5 and 1 voxel; 1.4 below it at
    // 0.3 (50 steps in exact arithmetic, one fewer in float) and 2.0 below at 0.7 (21.4 steps),
    // both inside the band; a tolerance of 1 around L alone fails those two.
    const double L = n - 1;
    auto value = [&](double length, int ch) {
      const double T = std::pow(1.0 - k.alpha, length / k.unit);
      return 255.0 * (c[ch] * (1.0 - T) + bg[ch] * T);
    };
    for (int ch = 0; ch < 3; ++ch) {
      const double full = value(L, ch), short1 = value(L - k.stepVoxels, ch);
      INFO("alpha " << k.alpha << " unit " << k.unit << " step " << k.stepVoxels << " channel " << ch << ": "
                    << int(px[ch]) << " against " << full << " (one step less: " << short1 << ")");
      CHECK(px[ch] >= std::min(full, short1) - 0.75);
      CHECK(px[ch] <= std::max(full, short1) + 0.75);
    }
  }
}

TEST_CASE("VTK's GPU mapper: shaded Marschner-Lobb against the exact reference", "[render][gl][gpu-config]") {
  // Marschner-Lobb 64^3 (the study's), grey ramp, shaded with the CT preset's coefficients (ambient 0.25,
  // diffuse 0.75, specular 0.25, power 20), the default anterior view, 96x96 pixels. The
  // reference is our mapper's reference mode on the analytic field (as `voxlab bench accuracy`).
  const LoadResult loaded = loadVolume("generated:marschner-lobb:64");
  REQUIRE(loaded.ok);
  const LoadedVolume& vol = loaded.volume;
  vtkNew<vtkVolumeProperty> property;
  constexpr int size = 96;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);

  Technique ref;
  ref.reference = true;
  ref.referenceSupersample = 2;
  ref.referenceStepScale = 0.25;
  ref.sampleDistance = 0.25;
  int dims[3];
  vol.image->GetDimensions(dims);
  const double s = 2.0 / (dims[0] - 1);
  ref.referenceField = [s](double x, double y, double z) { // the analytic signal: exact truth
    return core::evaluateField(core::AnalyticFieldKind::MarschnerLobb, -1 + s * x, -1 + s * y, -1 + s * z);
  };
  applyPreset(*findPreset("grey-ramp"), 0.0, 1.0, property);
  property->SetShade(1);
  property->SetAmbient(0.25);
  property->SetDiffuse(0.75);
  property->SetSpecular(0.25);
  property->SetSpecularPower(20);
  const OffscreenResult reference = renderSide(window, vol, property, mapper_id::kVoxlab, ref, size);
  REQUIRE(reference.ok);
  std::string error;
  const std::string out = VOXLAB_TEST_OUTPUT;
  writePng(reference.image, out + "/gpu_config_reference.png", error);

  auto gpuError = [&](const Settings& settings, double stepVoxels, const char* name) {
    Technique t;
    t.sampleDistance = stepVoxels;
    t.mapperSettings = settings;
    const OffscreenResult r = renderSide(window, vol, property, mapper_id::kGpu, t, size);
    REQUIRE(r.ok);
    writePng(r.image, out + "/gpu_config_" + name + ".png", error);
    return core::compareImagesDetailed(r.image.pixels.data(), reference.image.pixels.data(), size, size, 3, 3)
        .meanDeltaE;
  };
  const double stock = gpuError({{"vtk_ambient", 1}, {"vtk_point_light", 1}}, 0.5, "stock");
  const double pointLight = gpuError({{"vtk_point_light", 1}}, 0.5, "ambient"); // ambient corrected only
  const double vtkAmbient = gpuError({{"vtk_ambient", 1}}, 0.5, "direction");     // direction corrected only
  const double fair = gpuError({}, 0.5, "default");
  std::printf("GPU mapper, shaded Marschner-Lobb 64^3, %dx%d, mean dE76 against the exact reference:\n"
              "  VTK 9.1's headlight shading       %.2f\n  ambient from the light only       %.2f\n"
              "  directional headlight only        %.2f\n  both (VoxLab's default)           %.2f\n",
              size, size, stock, pointLight, vtkAmbient, fair);
  for (const char* other : {mapper_id::kVoxlab, mapper_id::kFixedPoint}) {
    Technique t;
    t.sampleDistance = 0.5;
    const OffscreenResult r = renderSide(window, vol, property, other, t, size);
    REQUIRE(r.ok);
    writePng(r.image, out + "/gpu_config_" + other + ".png", error);
    std::printf("  %-32s  %.2f\n", other,
                core::compareImagesDetailed(r.image.pixels.data(), reference.image.pixels.data(), size, size, 3, 3)
                    .meanDeltaE);
  }
  for (double step : {1.0, 0.25}) std::printf("  both, step %.2g voxel              %.2f\n", step, gpuError({}, step, "step"));
  // Measured here (Mesa llvmpipe, 96x96, 2026-12-15): VTK's shading 2.96, ambient corrected
  // only 0.62, direction corrected only 2.47, both 0.34 (our mapper 0.06, fixed-point 0.51 at
  // the same step); with the reference of an hour earlier 3.33, 1.00, 2.84 and 0.67. The bound
  // 1.0 passes the default and fails VTK's shading and the direction-only correction.
  constexpr double kBound = 1.0;
  CHECK(fair < kBound);
  CHECK(stock > kBound);
  CHECK(pointLight > fair);
  CHECK(vtkAmbient > kBound);
}

TEST_CASE("VTK's GPU mapper: what remains, unshaded and without specular (prints only)", "[.][gpu-ablation]") {
  // Hidden (run with "[gpu-ablation]"): the rows of docs/accuracy.md's remaining-error table.
  const LoadResult loaded = loadVolume("generated:marschner-lobb:64");
  REQUIRE(loaded.ok);
  const LoadedVolume& vol = loaded.volume;
  constexpr int size = 96;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  const double s = 2.0 / 63.0;
  struct Look {
    const char* name;
    bool shade;
    double ka, kd, ks;
  };
  for (const Look look : {Look{"unshaded", false, 0, 0, 0}, Look{"diffuse only (kd 1)", true, 0, 1, 0},
                          Look{"specular only (ks 1, power 20)", true, 0, 0, 1}}) {
    vtkNew<vtkVolumeProperty> property;
    applyPreset(*findPreset("grey-ramp"), 0.0, 1.0, property);
    property->SetShade(look.shade ? 1 : 0);
    property->SetAmbient(look.ka);
    property->SetDiffuse(look.kd);
    property->SetSpecular(look.ks);
    property->SetSpecularPower(20);
    Technique ref;
    ref.reference = true;
    ref.referenceSupersample = 2;
    ref.referenceStepScale = 0.25;
    ref.sampleDistance = 0.25;
    ref.referenceField = [s](double x, double y, double z) {
      return core::evaluateField(core::AnalyticFieldKind::MarschnerLobb, -1 + s * x, -1 + s * y, -1 + s * z);
    };
    const OffscreenResult reference = renderSide(window, vol, property, mapper_id::kVoxlab, ref, size);
    REQUIRE(reference.ok);
    for (const char* m : {mapper_id::kGpu, mapper_id::kVoxlab, mapper_id::kFixedPoint}) {
      Technique t;
      t.sampleDistance = 0.5;
      const OffscreenResult r = renderSide(window, vol, property, m, t, size);
      REQUIRE(r.ok);
      std::printf("  %-32s %-10s %.2f\n", look.name, m,
                  core::compareImagesDetailed(r.image.pixels.data(), reference.image.pixels.data(), size, size, 3, 3)
                      .meanDeltaE);
    }
  }
}
