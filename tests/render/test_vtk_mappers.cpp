// Each VTK mapper renders the same generated scene offscreen; the images must agree with each
// other within a PSNR bound. Needs an X server (ctest runs under Xvfb).
#include "OffscreenRender.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/ImageMetrics.h"
#include "vtk/MapperCatalog.h"

#include <catch2/catch.hpp>

#include <vtkNew.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <filesystem>

using namespace voxlab;

namespace {
const std::filesystem::path kOut = VOXLAB_TEST_OUTPUT;

// Fraction of pixels that differ from the background colour: the volume must cover the view.
double coverage(const RgbImage& img) {
  const std::uint8_t* bg = img.pixels.data(); // the corner is background
  std::size_t covered = 0;
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &img.pixels[3 * i];
    if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 6) {
      ++covered;
    }
  }
  return static_cast<double>(covered) / static_cast<double>(n);
}

constexpr double kAzimuth = 30.0;

RgbImage render(const LoadedVolume& vol, vtkVolumeProperty* property, const std::string& mapper,
                double azimuth = kAzimuth) {
  OffscreenRequest req;
  req.leftMapper = mapper;
  req.width = 200;
  req.height = 200;
  req.timedFrames = 0;
  req.move.azimuth = azimuth;
  req.move.elevation = 20;
  req.move.zoom = 0.7; // keep the whole cube in view: silhouettes are where mappers differ most
  const OffscreenResult r = renderOffscreen(vol, property, req);
  REQUIRE(r.ok);
  std::string error;
  writePng(r.image, (kOut / ("mapper_" + mapper + "_az" + std::to_string(int(azimuth)) + ".png")).string(),
           error);
  return r.image;
}

double psnr(const RgbImage& a, const RgbImage& b) { return compare(a, b).psnr; }

// The mappers differ in sampling (15-bit fixed-point positions and weights vs float texture
// lookups), step placement and opacity correction, and in whether a ray grazing the box edge
// hits it, so they never match bit for bit. Measured here: 31.4 dB (GPU) and 32.4 dB (smart)
// against fixed-point. The bound leaves 3 dB for driver and build differences, and the negative
// control shows that the same scene turned by only 5 degrees falls under it, so the test
// catches a wrong camera, transfer function or input.
constexpr double kAgreementPsnr = 28.0;
} // namespace

TEST_CASE("VTK's mappers agree on a generated volume", "[render][gl]") {
  const LoadResult loaded = loadVolume("generated:marschner-lobb:64");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("grey-ramp"), 0.0, 1.0, property);

  const RgbImage reference = render(loaded.volume, property, "fixedpoint");
  REQUIRE(reference.width == 200);
  CHECK(coverage(reference) > 0.25);
  for (const char* other : {"gpu", "smart"}) {
    const double p = psnr(reference, render(loaded.volume, property, other));
    INFO("fixedpoint vs " << other << ": PSNR " << p << " dB");
    CHECK(p > kAgreementPsnr);
  }
  SECTION("negative control: the same mapper 5 degrees off is below the bound") {
    const double p = psnr(reference, render(loaded.volume, property, "fixedpoint", kAzimuth + 5.0));
    INFO("fixedpoint vs itself turned 5 degrees: PSNR " << p << " dB");
    CHECK(p < kAgreementPsnr);
  }
}

TEST_CASE("a mapper id the catalogue does not know is refused", "[render][gl]") {
  const LoadResult loaded = loadVolume("generated:ramp:8");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  OffscreenRequest req;
  req.leftMapper = "no-such-mapper";
  const OffscreenResult r = renderOffscreen(loaded.volume, property, req);
  CHECK_FALSE(r.ok);
  CHECK_THAT(r.error, Catch::Matchers::Contains("unknown mapper"));
}
