// VTK's cropping (subvolume) and clipping planes reach our mapper as they reach VTK's
// fixed-point mapper: the same crop box and slab give the same picture on both, and a picture
// unlike the uncropped one. Needs an X server.
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/ImageMetrics.h"
#include "vtk/ImageCapture.h"
#include "vtk/RayCastMapper.h"
#include "vtk/Technique.h"

#include <catch2/catch.hpp>

#include <vtkCamera.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

using namespace voxlab;

namespace {
enum class Clip { None, Crop, Slab };

RgbImage shoot(vtkVolumeMapper* mapper, vtkImageData* image, vtkVolumeProperty* property, core::RenderMode mode, Clip clip) {
  Technique t;
  t.mode = mode;
  t.sampleDistance = 0.5;
  t.interactiveAdjust = false;
  mapper->SetInputData(image);
  applyTechnique(mapper, t, image);
  double b[6];
  image->GetBounds(b);
  vtkNew<vtkPlaneCollection> planes;
  if (clip == Clip::Crop) { // the left 60 % in x, the lower 70 % in z
    mapper->SetCropping(1);
    mapper->SetCroppingRegionPlanes(b[0], b[0] + 0.6 * (b[1] - b[0]), b[2], b[3], b[4], b[4] + 0.7 * (b[5] - b[4]));
    mapper->SetCroppingRegionFlagsToSubVolume();
  } else if (clip == Clip::Slab) { // 30 % of the box's width around its centre, oblique
    const double c[3] = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
    const double n[3] = {0.48, 0.6, 0.64}, half = 0.15 * (b[1] - b[0]);
    for (double s : {1.0, -1.0}) {
      vtkNew<vtkPlane> p;
      p->SetNormal(s * n[0], s * n[1], s * n[2]);
      p->SetOrigin(c[0] - s * half * n[0], c[1] - s * half * n[1], c[2] - s * half * n[2]);
      planes->AddItem(p);
    }
    mapper->SetClippingPlanes(planes);
  }
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  // One window for every shot: a window per shot lost the X connection after the first.
  static vtkSmartPointer<vtkRenderWindow> window = [] {
    auto w = vtkSmartPointer<vtkRenderWindow>::New();
    w->SetOffScreenRendering(1);
    w->SetSize(160, 160);
    return w;
  }();
  window->GetRenderers()->RemoveAllItems();
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCameraClippingRange();
  window->Render();
  return captureWindow(window);
}
} // namespace

TEST_CASE("a crop box and a slab of clipping planes look alike on our mapper and fixed-point", "[render][gl][clip]") {
  const LoadResult loaded = loadVolume("generated:marschner-lobb:64");
  REQUIRE(loaded.ok);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(*findPreset("grey-ramp"), 0.0, 1.0, property);
  // 30 dB is what the uncropped scenes of test_voxlab_mapper.cpp must reach; a crop or slab
  // applied on one side only, or with the planes' kept sides swapped, gives far less (checked
  // below against the unclipped image: under 20 dB).
  for (core::RenderMode mode : {core::RenderMode::Mip, core::RenderMode::Composite}) {
    for (Clip clip : {Clip::Crop, Clip::Slab}) {
      INFO(core::modeName(mode) << (clip == Clip::Crop ? " crop" : " slab"));
      vtkNew<RayCastMapper> ours;
      vtkNew<vtkFixedPointVolumeRayCastMapper> theirs;
      vtkNew<RayCastMapper> whole;
      const RgbImage a = shoot(ours, loaded.volume.image, property, mode, clip);
      const RgbImage b = shoot(theirs, loaded.volume.image, property, mode, clip);
      const RgbImage c = shoot(whole, loaded.volume.image, property, mode, Clip::None);
      const double same = compare(a, b).psnr, apart = compare(a, c).psnr;
      INFO("ours vs fixed-point " << same << " dB, clipped vs whole " << apart << " dB");
      CHECK(same > 30.0);
      CHECK(apart < 20.0);
    }
  }
}
