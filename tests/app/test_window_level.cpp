// Window/level of the slice views (app/WindowLevel) and the value readout (app/VoxelReadout):
// defaults from the data, the right-drag mapping, clamping, when data is CT, the status line.
#include "VolumeInfo.h"
#include "VoxelReadout.h"
#include "WindowLevel.h"

#include <catch2/catch.hpp>

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>

#include <cmath>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
VolumeInfo info(const char* type, double lo, double hi) {
  VolumeInfo i;
  i.scalarType = type;
  i.range[0] = lo;
  i.range[1] = hi;
  return i;
}
} // namespace

TEST_CASE("CT-like means values below -500 in short data or a file that says CT", "[app][window]") {
  CHECK(isCtLike(info("short", -1024, 3071)));
  CHECK_FALSE(isCtLike(info("short", 0, 4095)));
  CHECK_FALSE(isCtLike(info("float", -1000, 1000)));
  VolumeInfo ct = info("float", -1000, 1000);
  ct.modality = "CT";
  CHECK(isCtLike(ct));
  ct.range[0] = -400;
  CHECK_FALSE(isCtLike(ct));
}

TEST_CASE("the default window: the file's, CT soft tissue, else the 1st to 99th percentile", "[app][window]") {
  VolumeInfo file = info("short", -1024, 3071);
  file.hasWindow = true;
  file.windowWidth = 350;
  file.windowLevel = 50;
  CHECK(defaultWindow(file) == WindowLevel{350, 50});

  CHECK(defaultWindow(info("short", -1024, 3071)) == WindowLevel{400, 40});

  VolumeInfo ramp = info("float", 0, 100);
  ramp.histogram.minValue = 0;
  ramp.histogram.maxValue = 100;
  ramp.histogram.counts.assign(100, 1); // one value per unit: the percentiles are 1 and 99
  CHECK_THAT(histogramPercentile(ramp, 0.01), WithinAbs(1.0, 1e-12));
  CHECK_THAT(histogramPercentile(ramp, 0.99), WithinAbs(99.0, 1e-12));
  const WindowLevel w = defaultWindow(ramp);
  CHECK_THAT(w.width, WithinAbs(98.0, 1e-12));
  CHECK_THAT(w.level, WithinAbs(50.0, 1e-12));

  VolumeInfo skewed = info("float", 0, 4);
  skewed.histogram.minValue = 0;
  skewed.histogram.maxValue = 4;
  skewed.histogram.counts = {0, 90, 0, 10}; // 90 % in [1, 2), 10 % in [3, 4]
  CHECK_THAT(histogramPercentile(skewed, 0.01), WithinAbs(1.0 + 1.0 / 90.0, 1e-12));
  CHECK_THAT(histogramPercentile(skewed, 0.95), WithinAbs(3.5, 1e-12));

  const WindowLevel empty = defaultWindow(info("float", -2, 6)); // no histogram: the full range
  CHECK(empty == WindowLevel{8, 2});
}

TEST_CASE("a right-drag widens with x and raises the level with y, by the range per 1000 pixels", "[app][window]") {
  const double lo = -1024, hi = 3071; // 4095: 4.095 per pixel
  const WindowLevel w = dragWindow({400, 40}, 100, -50, lo, hi);
  CHECK_THAT(w.width, WithinAbs(400 + 409.5, 1e-9));
  CHECK_THAT(w.level, WithinAbs(40 - 204.75, 1e-9));
  CHECK(dragWindow({400, 40}, 0, 0, lo, hi) == WindowLevel{400, 40});
  // Clamped: never narrower than 1/1000 of the range, never wider than twice it.
  CHECK_THAT(dragWindow({400, 40}, -1000, 0, lo, hi).width, WithinAbs(4.095, 1e-9));
  CHECK_THAT(dragWindow({400, 40}, 5000, 0, lo, hi).width, WithinAbs(8190, 1e-9));
  CHECK_THAT(dragWindow({400, 40}, 0, 1e6, lo, hi).level, WithinAbs(hi + 0.5 * 4095, 1e-9));
  CHECK_THAT(dragWindow({400, 40}, 0, -1e6, lo, hi).level, WithinAbs(lo - 0.5 * 4095, 1e-9));
  // A constant volume (lo == hi) still has a usable window.
  const WindowLevel flat = clampWindow({0, 5}, 5, 5);
  CHECK_THAT(flat.width, WithinAbs(1e-3, 1e-15));
  CHECK(flat.level == 5);
  const WindowLevel nan = clampWindow({std::nan(""), std::nan("")}, 0, 10);
  CHECK(nan == WindowLevel{10, 5});
}

TEST_CASE("the readout names the voxel, its position in mm and its value, HU for CT", "[app][window]") {
  vtkNew<vtkImageData> image;
  image->SetExtent(2, 5, 0, 2, 10, 11); // extents need not start at 0
  image->SetSpacing(0.5, 1.0, 2.0);
  image->SetOrigin(1, 2, 3);
  image->AllocateScalars(VTK_SHORT, 1);
  for (int z = 10; z <= 11; ++z)
    for (int y = 0; y <= 2; ++y)
      for (int x = 2; x <= 5; ++x)
        *static_cast<short*>(image->GetScalarPointer(x, y, z)) = static_cast<short>(-1000 + 100 * (x - 2) + 10 * y + (z - 10));
  const SliceGeometry g = sliceGeometryOf(image);
  CHECK(g.dims() == Index3{4, 3, 2});
  CHECK(voxelValue(image, {3, 2, 1}) == -1000 + 300 + 20 + 1);
  CHECK(std::isnan(voxelValue(image, {4, 0, 0})));
  // The geometry uses the extent's first voxel as index 0, as the slice views count.
  const VoxelReadout r = readVoxel(image, g, {3, 2, 1}, true);
  CHECK(formatReadout(r) == "voxel (3, 2, 1) · (3.50, 4.00, 25.00) mm · -679 HU");
  VoxelReadout f;
  f.voxel = {1, 2, 3};
  f.world = {-1.004, 0, 12.5};
  f.value = 0.70710678;
  CHECK(formatReadout(f) == "voxel (1, 2, 3) · (-1.00, 0.00, 12.50) mm · 0.707107");
  f.value = std::nan("");
  CHECK(formatReadout(f) == "voxel (1, 2, 3) · (-1.00, 0.00, 12.50) mm · outside the volume");

  vtkNew<vtkMatrix3x3> lps;
  lps->SetElement(0, 0, -1);
  lps->SetElement(1, 1, -1);
  image->SetDirectionMatrix(lps);
  const SliceGeometry flipped = sliceGeometryOf(image);
  const Vec3 w = flipped.indexToWorld(Index3{3, 2, 1});
  CHECK_THAT(w[0], WithinAbs(1 - (2 + 3) * 0.5, 1e-12)); // i runs to -x from extent voxel 2
  CHECK_THAT(w[1], WithinAbs(2 - 2 * 1.0, 1e-12));
  CHECK_THAT(w[2], WithinAbs(3 + 11 * 2.0, 1e-12));
}
