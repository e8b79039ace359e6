// The crop box (issue 11, item 6) reaches the mappers through vtkVolumeMapper's cropping API
// (sub-volume flags). With the camera on the volume's axis, the plane x = centre projects onto
// the image's middle column: cropped to x <= centre, the right half of the image must turn to
// background and the left half (whose rays never reach x > centre) must stay as it was.
#include "OffscreenRender.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"

#include <catch2/catch.hpp>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace voxlab;

namespace {
const std::filesystem::path kOut = VOXLAB_TEST_OUTPUT;
constexpr int kSize = 160;
// Columns this close to the middle are left out: the crop plane's own pixels and rounding.
constexpr int kSeam = 3;
// A pixel within this summed |RGB difference| of the background counts as background (the
// mappers' early-termination and 8-bit rounding leave a level or two).
constexpr int kBackgroundTolerance = 6;

struct Columns {
  double coveredFraction = 0; // pixels unlike the background
  double meanAbsDiff = 0;     // against another image, per channel (0..255)
};

// Over the columns [x0, x1) of every row.
Columns measure(const RgbImage& img, const RgbImage& other, int x0, int x1) {
  const std::uint8_t* bg = img.pixels.data(); // the corner is background
  std::size_t covered = 0, n = 0;
  double diff = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * img.width + x);
      int d = 0;
      for (int c = 0; c < 3; ++c) {
        d += std::abs(img.pixels[i + c] - bg[c]);
        diff += std::abs(img.pixels[i + c] - other.pixels[i + c]);
      }
      covered += d > kBackgroundTolerance;
      ++n;
    }
  }
  return {static_cast<double>(covered) / n, diff / (3.0 * n)};
}

RgbImage render(const LoadedVolume& vol, vtkVolumeProperty* property, const std::string& mapper, const double* crop,
                const char* name) {
  OffscreenRequest req;
  req.leftMapper = mapper;
  req.width = req.height = kSize;
  req.timedFrames = 0;
  req.labels = false; // the corner label would read as volume
  if (crop) {
    req.technique[0].cropping = true;
    std::copy(crop, crop + 6, req.technique[0].croppingPlanes);
  }
  const OffscreenResult r = renderOffscreen(vol, property, req);
  REQUIRE(r.ok);
  std::string error;
  writePng(r.image, (kOut / ("crop_" + mapper + "_" + name + ".png")).string(), error);
  return r.image;
}
} // namespace

TEST_CASE("cropped to half the volume, every mapper blanks that half and keeps the other", "[render][gl][crop]") {
  const std::string mapper = GENERATE(as<std::string>{}, "fixedpoint", "gpu", "voxlab");
  const LoadResult loaded = loadVolume("generated:marschner-lobb:48");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("grey-ramp"), loaded.volume.info.range[0], loaded.volume.info.range[1], property);
  double half[6];
  loaded.volume.image->GetBounds(half);
  half[1] = 0.5 * (half[0] + half[1]); // keep x <= centre: the left of the default view

  const RgbImage whole = render(loaded.volume, property, mapper, nullptr, "whole");
  const RgbImage cropped = render(loaded.volume, property, mapper, half, "left_half");
  REQUIRE(whole.width == kSize);
  REQUIRE(cropped.width == kSize);
  INFO(mapper);
  const int middle = kSize / 2;
  const Columns rightWhole = measure(whole, cropped, middle + kSeam, kSize);
  const Columns rightCropped = measure(cropped, whole, middle + kSeam, kSize);
  const Columns leftCropped = measure(cropped, whole, 0, middle - kSeam);
  INFO("right half covered: whole " << rightWhole.coveredFraction << ", cropped " << rightCropped.coveredFraction
                                    << "; left half mean |diff| " << leftCropped.meanAbsDiff);
  CHECK(rightWhole.coveredFraction > 0.3);    // the volume is there without the crop (negative control)
  CHECK(rightCropped.coveredFraction < 0.002); // and cropped away with it
  CHECK(leftCropped.coveredFraction > 0.3);
  CHECK(leftCropped.meanAbsDiff < 1.0);        // the kept half renders as before
}
