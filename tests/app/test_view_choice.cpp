// Which way a new volume faces the camera, and where each standard view puts the camera.
#include "ViewChoice.h"
#include "VolumeInfo.h"
#include "vtk/ComparisonScene.h"

#include <catch2/catch.hpp>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
VolumeInfo info(int nx, int ny, int nz, double sx, double sy, double sz, const char* modality) {
  VolumeInfo v;
  v.dims[0] = nx, v.dims[1] = ny, v.dims[2] = nz;
  v.spacing[0] = sx, v.spacing[1] = sy, v.spacing[2] = sz;
  v.modality = modality;
  return v;
}
} // namespace

TEST_CASE("a thin volume faces its largest side, others face front or down z", "[app][view]") {
  // A 3-slice axial CT series: 256 x 256 x 6 mm, viewed from above instead of edge-on.
  CHECK(initialOrientation(info(512, 512, 3, 0.5, 0.5, 2.0, "CT")) == ViewOrientation::Superior);
  // The default head CT's shape (256 x 256 x 108 at about 1 mm): from the front.
  CHECK(initialOrientation(info(256, 256, 108, 0.96, 0.96, 1.5, "CT")) == ViewOrientation::Anterior);
  // Thin along y (a coronal slab), along x (a sagittal slab), medical or not.
  CHECK(initialOrientation(info(200, 4, 180, 1, 1, 1, "MR")) == ViewOrientation::Anterior);
  CHECK(initialOrientation(info(3, 100, 120, 1, 1, 1, "")) == ViewOrientation::Right);
  // Not thin by voxel count but by spacing: 100 x 100 x 100 voxels, z spacing 0.01.
  CHECK(initialOrientation(info(100, 100, 100, 1, 1, 0.01, "")) == ViewOrientation::Superior);
  // Exactly an eighth is not thin; a cube without modality looks down z.
  CHECK(initialOrientation(info(80, 80, 10, 1, 1, 1, "CT")) == ViewOrientation::Anterior);
  CHECK(initialOrientation(info(64, 64, 64, 1, 1, 1, "")) == ViewOrientation::Default);
  // Degenerate sizes do not pick a thin axis out of nothing.
  CHECK(initialOrientation(info(0, 0, 0, 1, 1, 1, "")) == ViewOrientation::Default);
}

TEST_CASE("each standard view looks along its axis with the stated up direction", "[app][view]") {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  ComparisonScene scene(window);
  struct Expect {
    ViewOrientation o;
    double dop[3], up[3]; // direction of projection (camera to focal point), view up
  };
  const Expect cases[] = {{ViewOrientation::Default, {0, 0, -1}, {0, 1, 0}},
                          {ViewOrientation::Anterior, {0, -1, 0}, {0, 0, 1}},
                          {ViewOrientation::Posterior, {0, 1, 0}, {0, 0, 1}},
                          {ViewOrientation::Left, {1, 0, 0}, {0, 0, 1}},
                          {ViewOrientation::Right, {-1, 0, 0}, {0, 0, 1}},
                          {ViewOrientation::Superior, {0, 0, -1}, {0, 1, 0}},
                          {ViewOrientation::Inferior, {0, 0, 1}, {0, 1, 0}}};
  for (const Expect& e : cases) {
    scene.resetCamera(e.o);
    double dop[3], up[3];
    scene.camera()->GetDirectionOfProjection(dop);
    scene.camera()->GetViewUp(up);
    INFO("orientation " << static_cast<int>(e.o));
    for (int a = 0; a < 3; ++a) {
      CHECK_THAT(dop[a], WithinAbs(e.dop[a], 1e-12));
      CHECK_THAT(up[a], WithinAbs(e.up[a], 1e-12));
    }
  }
}
