// Both sides of a comparison take the same step by default (issue 9, item 1): VTK's mappers get
// the sample distance our mapper steps at, a user-set step reaches every mapper, and each side's
// label says its mapper and step. Needs an X server for the render window (ctest runs under Xvfb).
#include "vtk/ComparisonScene.h"
#include "vtk/RayCastMapper.h"
#include "vtk/Technique.h"

#include <catch2/catch.hpp>

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkUnsignedShortArray.h>
#include <vtkVolume.h>
#include <vtkVolumeCollection.h>

using namespace voxlab;
using Catch::Matchers::Contains;

namespace {

// A small ramp with a different spacing on every axis; the smallest is y.
vtkSmartPointer<vtkImageData> anisotropic(double sx, double sy, double sz) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(12, 10, 8);
  image->SetSpacing(sx, sy, sz);
  vtkNew<vtkUnsignedShortArray> values;
  values->SetNumberOfTuples(12 * 10 * 8);
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i) values->SetValue(i, static_cast<unsigned short>(i % 997));
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkVolume* volumeOf(ComparisonScene& scene, Side side) {
  vtkVolumeCollection* volumes = scene.renderer(side)->GetVolumes();
  volumes->InitTraversal();
  return volumes->GetNextVolume();
}

double ourStep(ComparisonScene& scene) {
  auto* ours = RayCastMapper::SafeDownCast(scene.mapper(Side::Left));
  REQUIRE(ours != nullptr);
  return ours->BuildParams(volumeOf(scene, Side::Left), false).step;
}

double vtkStep(ComparisonScene& scene) {
  vtkVolumeMapper* m = scene.mapper(Side::Right);
  if (auto* fp = vtkFixedPointVolumeRayCastMapper::SafeDownCast(m)) return fp->GetSampleDistance();
  if (auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(m)) return gpu->GetSampleDistance();
  if (auto* smart = vtkSmartVolumeMapper::SafeDownCast(m)) return smart->GetSampleDistance();
  FAIL("right side is not one of VTK's mappers");
  return 0;
}

struct Scene {
  vtkNew<vtkRenderWindow> window;
  std::unique_ptr<ComparisonScene> scene;
  explicit Scene(vtkImageData* input) {
    window->SetOffScreenRendering(1);
    scene = std::make_unique<ComparisonScene>(window);
    scene->setInput(input);
  }
};

} // namespace

TEST_CASE("VTK's mappers step where ours does when the technique leaves the step at 0", "[render][step]") {
  auto image = anisotropic(0.9, 0.7, 2.5);
  Scene s(image);
  Technique t; // sampleDistance 0: half the smallest spacing
  t.mode = core::RenderMode::Composite;
  for (const char* id : {"fixedpoint", "gpu", "smart"}) {
    DYNAMIC_SECTION("right side " << id) {
      REQUIRE(s.scene->setMapper(Side::Left, "voxlab"));
      REQUIRE(s.scene->setMapper(Side::Right, id));
      s.scene->setTechnique(Side::Left, t);
      s.scene->setTechnique(Side::Right, t);
      CHECK(ourStep(*s.scene) == Approx(0.35));
      CHECK(vtkStep(*s.scene) == Approx(ourStep(*s.scene)).epsilon(1e-6));
      CHECK(effectiveSampleDistance(t, image) == Approx(0.35));
    }
  }
}

TEST_CASE("The GPU mapper's auto-adjust is off, or it would ignore the step", "[render][step]") {
  // VTK 9.1's GPU mapper steps at the smallest world spacing (a whole voxel) while auto-adjust is on.
  auto image = anisotropic(0.9, 0.7, 2.5);
  Scene s(image);
  Technique t;
  t.interactiveAdjust = true;
  REQUIRE(s.scene->setMapper(Side::Right, "gpu"));
  s.scene->setTechnique(Side::Right, t);
  auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(s.scene->mapper(Side::Right));
  REQUIRE(gpu != nullptr);
  CHECK(gpu->GetAutoAdjustSampleDistances() == 0);
  CHECK(gpu->GetSampleDistance() == Approx(0.35));
}

TEST_CASE("A step the user sets reaches both sides", "[render][step]") {
  auto image = anisotropic(0.9, 0.7, 2.5);
  Scene s(image);
  Technique t;
  t.sampleDistance = 1.25;
  t.interactiveAdjust = false;
  s.scene->setTechnique(Side::Left, t);
  s.scene->setTechnique(Side::Right, t);
  for (const char* id : {"fixedpoint", "gpu"}) {
    REQUIRE(s.scene->setMapper(Side::Right, id)); // the technique survives the mapper change
    CHECK(vtkStep(*s.scene) == Approx(1.25));
    CHECK(ourStep(*s.scene) == Approx(1.25));
  }
  auto* fp = vtkFixedPointVolumeRayCastMapper::New();
  applyTechnique(fp, t, image);
  CHECK(fp->GetSampleDistance() == Approx(1.25));
  CHECK(fp->GetAutoAdjustSampleDistances() == 0);
  fp->Delete();
}

TEST_CASE("Sides set apart keep their own steps", "[render][step]") {
  auto image = anisotropic(0.9, 0.7, 2.5);
  Scene s(image);
  Technique left, right;
  left.sampleDistance = 0.2;
  right.sampleDistance = 0.6;
  s.scene->setTechnique(Side::Left, left);
  s.scene->setTechnique(Side::Right, right);
  CHECK(ourStep(*s.scene) == Approx(0.2));
  CHECK(vtkStep(*s.scene) == Approx(0.6));
}

TEST_CASE("A new input re-applies the default step", "[render][step]") {
  auto first = anisotropic(0.9, 0.7, 2.5);
  Scene s(first);
  s.scene->setTechnique(Side::Right, Technique{});
  REQUIRE(vtkStep(*s.scene) == Approx(0.35));
  auto second = anisotropic(3.0, 2.0, 0.4);
  s.scene->setInput(second);
  CHECK(vtkStep(*s.scene) == Approx(0.2));
  CHECK(ourStep(*s.scene) == Approx(0.2));
  CHECK_THAT(s.scene->labelText(Side::Right), Contains("step 0.2"));
}

TEST_CASE("Each side's label states its mapper, mode and step", "[render][step]") {
  auto image = anisotropic(0.9, 0.7, 2.5);
  Scene s(image);
  Technique t;
  t.mode = core::RenderMode::Mip;
  s.scene->setTechnique(Side::Left, t);
  s.scene->setTechnique(Side::Right, t);
  CHECK(s.scene->labelText(Side::Left) == "VoxLab CPU ray caster \u00b7 mip \u00b7 step 0.35");
  CHECK(s.scene->labelText(Side::Right) == "VTK fixed-point CPU \u00b7 mip \u00b7 step 0.35");
  // A mode VTK's CPU mapper lacks: the label says what it renders instead.
  t.mode = core::RenderMode::Levoy;
  t.sampleDistance = 0.5;
  s.scene->setTechnique(Side::Right, t);
  CHECK(s.scene->labelText(Side::Right) == "VTK fixed-point CPU \u00b7 composite \u00b7 step 0.5");
  REQUIRE(s.scene->setMapper(Side::Right, "gpu"));
  CHECK_THAT(s.scene->labelText(Side::Right), Contains("VTK GPU ray cast") && Contains("step 0.5"));
}
