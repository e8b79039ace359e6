#include "SideComparison.h"

#include "core/AnalyticField.h"

#include "vtk/RayCastMapper.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstring>

namespace voxlab {
namespace {
constexpr int kMinSide = 16; // renderOffscreen's smallest image
constexpr int kMaxSide = 4096;

bool checkSize(int width, int height, std::string& error) {
  if (width < kMinSide || height < kMinSide || width > kMaxSide || height > kMaxSide) {
    error = "each side must be between " + std::to_string(kMinSide) + " and " + std::to_string(kMaxSide) +
            " pixels wide and high (got " + std::to_string(width) + "x" + std::to_string(height) + ")";
    return false;
  }
  return true;
}

// What both renders need before anything is set up: a volume, a camera and a sane size.
bool checkScene(const LoadedVolume& volume, vtkCamera* camera, int width, int height, std::string& error) {
  if (!volume.image) {
    error = "no volume is open";
    return false;
  }
  if (!camera) {
    error = "no camera to render with";
    return false;
  }
  return checkSize(width, height, error);
}

// Still quality in every frame: the comparison is about the image the user gets when the view rests.
Technique stillTechnique(Technique t) {
  t.interactiveAdjust = false;
  t.reference = false;
  t.referenceProgress = nullptr;
  return t;
}
} // namespace

RgbImage cropColumns(const RgbImage& image, int x0, int width) {
  RgbImage out;
  x0 = std::clamp(x0, 0, image.width);
  width = std::clamp(width, 0, image.width - x0);
  out.width = width;
  out.height = image.height;
  out.pixels.resize(static_cast<std::size_t>(width) * image.height * 3);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* src = image.pixels.data() + (static_cast<std::size_t>(y) * image.width + x0) * 3;
    std::memcpy(out.pixels.data() + static_cast<std::size_t>(y) * width * 3, src, static_cast<std::size_t>(width) * 3);
  }
  return out;
}

SidesResult renderSides(const LoadedVolume& volume, const SidesRequest& request) {
  SidesResult result;
  if (!checkScene(volume, request.camera, request.width, request.height, result.error)) return result;
  OffscreenRequest o;
  o.leftMapper = request.sides[0].mapper;
  o.rightMapper = request.sides[1].mapper;
  o.width = 2 * request.width;
  o.height = request.height;
  o.camera = request.camera;
  o.timedFrames = std::max(0, request.timedFrames);
  o.labels = false;
  o.technique[0] = stillTechnique(request.sides[0].technique);
  o.technique[1] = stillTechnique(request.sides[1].technique);
  o.rightProperty = request.sides[1].property;
  OffscreenResult r = renderOffscreen(volume, request.sides[0].property, o);
  if (!r.ok) {
    result.error = r.error;
    return result;
  }
  result.image[0] = cropColumns(r.image, 0, request.width);
  result.image[1] = cropColumns(r.image, request.width, request.width);
  for (int s = 0; s < 2; ++s) {
    result.firstFrameMs[s] = r.firstFrameMs[s];
    result.medianFrameMs[s] = r.medianFrameMs[s];
  }
  result.timedFrames = o.timedFrames;
  result.ok = true;
  return result;
}

ReferenceResult renderReference(const LoadedVolume& volume, const ReferenceRequest& request) {
  ReferenceResult result;
  if (!checkScene(volume, request.camera, request.width, request.height, result.error)) return result;
  // Its own window rather than renderOffscreen: the progress callback may run the caller's event
  // loop (a progress dialog), which can make another GL context current; this window's context
  // is made current again before the mapper goes on to draw.
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(request.width, request.height);
  ComparisonScene scene(window);
  scene.setMapper(Side::Left, mapper_id::kVoxlab); // the reference is our mapper's
  scene.setLayout(ViewLayout::Single);
  scene.setShowLabels(false);
  Technique t = stillTechnique(request.side.technique);
  t.reference = true;
  t.referenceSupersample = std::clamp(request.supersample, 1, 8);
  t.referenceStepScale = std::clamp(request.stepScale, 1e-3, 1.0);
  if (volume.source.rfind("generated:marschner-lobb", 0) == 0) {
    int dims[3];
    volume.image->GetDimensions(dims);
    const double s = 2.0 / std::max(1, dims[0] - 1); // the analytic signal at index-space positions
    t.referenceField = [s](double x, double y, double z) {
      return core::evaluateField(core::AnalyticFieldKind::MarschnerLobb, -1 + s * x, -1 + s * y, -1 + s * z);
    };
  }
  bool cancelled = false;
  vtkRenderWindow* w = window;
  t.referenceProgress = [&cancelled, &request, w](double fraction) {
    if (cancelled) return false;
    if (request.progress && !request.progress(fraction)) cancelled = true;
    w->MakeCurrent();
    return !cancelled;
  };
  scene.setTechnique(Side::Left, t);
  if (request.side.property) scene.setProperty(request.side.property);
  scene.setInput(volume.image);
  scene.camera()->DeepCopy(request.camera);
  scene.renderer(Side::Left)->ResetCameraClippingRange();
  window->Render();
  auto* ours = RayCastMapper::SafeDownCast(scene.mapper(Side::Left));
  if (cancelled || (ours && !ours->GetLastReferenceComplete())) {
    result.cancelled = true;
    result.error = "cancelled";
    return result;
  }
  result.image = captureWindow(window);
  result.ms = scene.lastFrameMs(Side::Left);
  result.ok = result.image.width == request.width && result.image.height == request.height;
  if (!result.ok) result.error = "the reference window could not be read back";
  return result;
}

DifferenceResult compareRgbImages(const RgbImage& a, const RgbImage& b, core::DifferenceMode mode,
                                  float heatMax) {
  DifferenceResult result;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  if (a.width != b.width || a.height != b.height || pixels == 0 || a.pixels.size() != pixels * 3 ||
      b.pixels.size() != pixels * 3) {
    result.error = "the images differ in size (" + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                   std::to_string(b.width) + "x" + std::to_string(b.height) + "): render them again";
    return result;
  }
  result.metrics = core::compareImagesDetailed(a.pixels.data(), b.pixels.data(), a.width, a.height, 3, 3);
  const std::vector<float> diff = core::differenceMap(a.pixels.data(), b.pixels.data(), pixels, 3, 3, mode);
  result.largest = diff.empty() ? 0.0f : *std::max_element(diff.begin(), diff.end());
  result.heat = core::differenceHeatMap(diff.data(), pixels, heatMax);
  result.width = a.width;
  result.height = a.height;
  result.ok = true;
  return result;
}

} // namespace voxlab
