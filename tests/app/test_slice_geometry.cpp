// Slice-view geometry (app/SliceGeometry): index <-> world with spacing, origin and direction,
// which index axis each view slices and how it lies (radiological convention, RAS world), the
// orientation letters, slice stepping and the pixel <-> world mapping of a fitted view.
#include "SliceGeometry.h"

#include <catch2/catch.hpp>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
constexpr double kTol = 1e-12;

void checkVec(const Vec3& got, const Vec3& want) {
  INFO("got (" << got[0] << ", " << got[1] << ", " << got[2] << "), want (" << want[0] << ", " << want[1] << ", "
               << want[2] << ")");
  for (std::size_t a = 0; a < 3; ++a) CHECK_THAT(got[a], WithinAbs(want[a], kTol));
}
} // namespace

TEST_CASE("index and world positions map both ways through spacing and origin", "[app][slices]") {
  const SliceGeometry g({4, 5, 6}, {0.5, 2, 3}, {10, -20, 30});
  checkVec(g.indexToWorld(Index3{1, 2, 3}), {10.5, -16, 39});
  checkVec(g.worldToIndex({10.5, -16, 39}), {1, 2, 3});
  checkVec(g.worldToIndex({10.74, -16.9, 40.4}), {1.48, 1.55, 10.4 / 3.0});
  CHECK(g.nearestVoxel({10.74, -16.9, 40.4}) == Index3{1, 2, 3});
  CHECK(g.nearestVoxel({-1e9, 1e9, 0}) == Index3{0, 4, 0}); // clamped into the volume
  CHECK(g.clamp({-3, 7, 5}) == Index3{0, 4, 5});
  CHECK(g.inside({10.0 - 0.25, -20.0 - 1.0, 30.0 - 1.5})); // the first voxel's outer corner
  CHECK_FALSE(g.inside({10.0 - 0.26, -20, 30}));
  CHECK_THAT(g.extent(0), WithinAbs(2.0, kTol));
  CHECK_THAT(g.extent(2), WithinAbs(18.0, kTol));
}

TEST_CASE("with the identity direction the views lie as in radiology, RAS world", "[app][slices]") {
  const SliceGeometry g({4, 5, 6}, {1, 1, 1}, {0, 0, 0});
  SECTION("axial: seen from the feet, the patient's right on the left, anterior at the top") {
    const SliceFrame f = g.frame(SliceOrientation::Axial);
    CHECK(f.sliceAxis == 2);
    CHECK(f.rightAxis == 0);
    CHECK(f.rightSign == -1);
    CHECK(f.upAxis == 1);
    CHECK(f.upSign == 1);
    checkVec(f.right, {-1, 0, 0});
    checkVec(f.up, {0, 1, 0});
    checkVec(f.viewDirection, {0, 0, 1});
    const EdgeLabels e = g.edgeLabels(SliceOrientation::Axial);
    CHECK(e.left == "R");
    CHECK(e.right == "L");
    CHECK(e.top == "A");
    CHECK(e.bottom == "P");
  }
  SECTION("coronal: seen from the front, superior at the top") {
    const SliceFrame f = g.frame(SliceOrientation::Coronal);
    CHECK(f.sliceAxis == 1);
    CHECK(f.rightAxis == 0);
    CHECK(f.upAxis == 2);
    checkVec(f.viewDirection, {0, -1, 0});
    const EdgeLabels e = g.edgeLabels(SliceOrientation::Coronal);
    CHECK((e.left + e.right + e.top + e.bottom) == "RLSI");
  }
  SECTION("sagittal: seen from the patient's left, anterior on the left") {
    const SliceFrame f = g.frame(SliceOrientation::Sagittal);
    CHECK(f.sliceAxis == 0);
    CHECK(f.rightAxis == 1);
    CHECK(f.rightSign == -1);
    CHECK(f.upAxis == 2);
    checkVec(f.viewDirection, {1, 0, 0});
    const EdgeLabels e = g.edgeLabels(SliceOrientation::Sagittal);
    CHECK((e.left + e.right + e.top + e.bottom) == "APSI");
  }
}

TEST_CASE("the direction matrix decides the axes and letters, the patient stays the right way up", "[app][slices]") {
  SECTION("LPS-stored data (i towards the left, j towards the back)") {
    const SliceGeometry g({4, 5, 6}, {1, 1, 1}, {0, 0, 0}, {-1, 0, 0, 0, -1, 0, 0, 0, 1});
    checkVec(g.indexToWorld(Index3{1, 2, 3}), {-1, -2, 3});
    checkVec(g.worldToIndex({-1, -2, 3}), {1, 2, 3});
    const SliceFrame f = g.frame(SliceOrientation::Axial);
    CHECK(f.rightSign == 1); // increasing i runs to the patient's left: screen right
    CHECK(f.upSign == -1);   // increasing j runs to the back: screen down
    checkVec(f.right, {-1, 0, 0});
    checkVec(f.up, {0, 1, 0});
    const EdgeLabels e = g.edgeLabels(SliceOrientation::Axial);
    CHECK((e.left + e.right + e.top + e.bottom) == "RLAP");
  }
  SECTION("a volume turned 90 degrees about z (i anterior, j towards the left)") {
    const SliceGeometry g({4, 5, 6}, {1, 1, 1}, {0, 0, 0}, {0, -1, 0, 1, 0, 0, 0, 0, 1});
    CHECK(g.indexAxisAlong(0) == 1);
    CHECK(g.indexAxisAlong(1) == 0);
    CHECK(g.indexAxisAlong(2) == 2);
    const SliceFrame axial = g.frame(SliceOrientation::Axial);
    CHECK(axial.rightAxis == 1);
    CHECK(axial.rightSign == 1);
    CHECK(axial.upAxis == 0);
    CHECK(axial.upSign == 1);
    CHECK(g.frame(SliceOrientation::Sagittal).sliceAxis == 1);
    CHECK(g.frame(SliceOrientation::Coronal).sliceAxis == 0);
    const EdgeLabels e = g.edgeLabels(SliceOrientation::Axial);
    CHECK((e.left + e.right + e.top + e.bottom) == "RLAP");
  }
  SECTION("30 degrees about z: oblique edges carry two letters") {
    const double c = std::sqrt(3.0) / 2.0, s = 0.5;
    const SliceGeometry g({4, 5, 6}, {1, 1, 1}, {0, 0, 0}, {c, -s, 0, s, c, 0, 0, 0, 1});
    const EdgeLabels e = g.edgeLabels(SliceOrientation::Axial);
    CHECK(e.right == "LP"); // -(c, s, 0): mostly left, a half towards the back
    CHECK(e.left == "RA");
    CHECK(e.top == "AL"); // (-s, c, 0)
    CHECK(e.bottom == "PR");
  }
  SECTION("a singular matrix falls back to the identity") {
    const SliceGeometry g({4, 5, 6}, {1, 1, 1}, {0, 0, 0}, {1, 0, 0, 1, 0, 0, 0, 0, 1});
    CHECK_FALSE(g.directionValid());
    checkVec(g.indexToWorld(Index3{1, 2, 3}), {1, 2, 3});
  }
}

TEST_CASE("orientation letters name the patient directions, the largest first", "[app][slices]") {
  CHECK(orientationLetters({1, 0, 0}) == "R");
  CHECK(orientationLetters({0, -2, 0}) == "P");
  CHECK(orientationLetters({0.1, 0, -1}) == "I"); // 0.0995 of the unit vector: below kObliqueShare
  CHECK(orientationLetters({1, 1, 0}) == "RA");
  CHECK(orientationLetters({-0.3, 0.2, 1}) == "SL");
  CHECK(orientationLetters({0, 0, 0}).empty());
}

TEST_CASE("slices step along the view's axis and stop at the ends", "[app][slices]") {
  const SliceGeometry g({4, 5, 6}, {1, 1, 1}, {0, 0, 0});
  CHECK(g.stepSlice(SliceOrientation::Axial, {1, 2, 3}, 2) == Index3{1, 2, 5});
  CHECK(g.stepSlice(SliceOrientation::Axial, {1, 2, 3}, 5) == Index3{1, 2, 5});
  CHECK(g.stepSlice(SliceOrientation::Axial, {1, 2, 3}, -10) == Index3{1, 2, 0});
  CHECK(g.stepSlice(SliceOrientation::Coronal, {1, 2, 3}, 1) == Index3{1, 3, 3});
  CHECK(g.stepSlice(SliceOrientation::Sagittal, {1, 2, 3}, -1) == Index3{0, 2, 3});
  checkVec(g.sliceCentre(SliceOrientation::Axial, {1, 2, 3}), {1.5, 2, 3});
}

TEST_CASE("a fitted view maps pixel centres to world positions and back", "[app][slices]") {
  const SliceGeometry g({10, 20, 5}, {1, 1, 1}, {0, 0, 0});
  // 10 x 20 voxels in 200 x 100 pixels: the height decides, 20 / 100 world units a pixel.
  const SliceScreen s = fitSlice(g, SliceOrientation::Axial, {0, 0, 3}, 200, 100);
  CHECK_THAT(s.worldPerPixel, WithinAbs(0.2 * kSliceFitMargin, kTol));
  CHECK_THAT(s.parallelScale(), WithinAbs(10.0 * kSliceFitMargin, kTol));
  checkVec(s.centre, {4.5, 9.5, 3});
  const double d = 0.5 * s.worldPerPixel;
  checkVec(s.worldAt(99, 49), {4.5 + d, 9.5 + d, 3}); // up and to the left of the centre: +x, +y
  checkVec(s.worldAt(100, 50), {4.5 - d, 9.5 - d, 3});
  const auto p = s.pixelOf({4.5 + d, 9.5 + d, 3});
  CHECK_THAT(p[0], WithinAbs(99, 1e-9));
  CHECK_THAT(p[1], WithinAbs(49, 1e-9));
  // Voxel (0, 19) sits at the screen's top right (i runs to the left, j up).
  const auto corner = s.pixelOf(g.indexToWorld(Index3{0, 19, 3}));
  CHECK(corner[0] > 100);
  CHECK(corner[1] < 50);
}
