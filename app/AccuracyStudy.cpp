#include "AccuracyStudy.h"

#include "AccuracyCutPlane.h"
#include "AccuracyVariants.h"
#include "OffscreenRender.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/AnalyticField.h"
#include "core/ImageMetrics.h"
#include "vtk/BuiltinMappers.h"
#include "vtk/RayCastMapper.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkCamera.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace voxlab {

void markParetoFront(std::vector<AccuracyPoint>& points) {
  for (AccuracyPoint& p : points) {
    p.pareto = true;
    for (const AccuracyPoint& q : points) {
      if (&p == &q || q.dataset != p.dataset || q.mode != p.mode) continue;
      const bool noWorse = q.ms <= p.ms && q.meanDeltaE <= p.meanDeltaE;
      const bool better = q.ms < p.ms || q.meanDeltaE < p.meanDeltaE;
      if (noWorse && better) {
        p.pareto = false;
        break;
      }
    }
  }
}

namespace {

// Nearest-neighbour enlargement of an RGB image by an integer factor, cropped to w x h.
RgbImage enlarge(const RgbImage& in, int factor, int w, int h) {
  RgbImage out;
  out.width = w;
  out.height = h;
  out.pixels.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int sx = std::min(in.width - 1, x / factor), sy = std::min(in.height - 1, y / factor);
      for (int c = 0; c < 3; ++c)
        out.pixels[(static_cast<std::size_t>(y) * w + x) * 3 + c] = in.pixels[(static_cast<std::size_t>(sy) * in.width + sx) * 3 + c];
    }
  return out;
}

double minSpacing(const LoadedVolume& v) {
  double s[3];
  v.image->GetSpacing(s);
  return std::min({std::fabs(s[0]), std::fabs(s[1]), std::fabs(s[2])});
}

} // namespace

std::vector<AccuracyPoint> studyScene(const LoadedVolume& vol, vtkVolumeProperty* sourceProperty, vtkCamera* camera,
                                      const std::string& mode, const StudyOptions& o,
                                      const StudyProgress& progress, vtkRenderWindow* sharedWindow,
                                      std::string& error, double* referenceMs) {
  error.clear();
  std::vector<AccuracyPoint> points;
  if (!vol.image || !sourceProperty) {
    error = "no volume or no transfer function to study";
    return points;
  }
  if (o.width < 16 || o.height < 16) {
    error = "the study's images must be at least 16x16";
    return points;
  }
  vtkNew<vtkRenderWindow> ownWindow;
  vtkRenderWindow* window = sharedWindow;
  if (!window) {
    ownWindow->SetOffScreenRendering(1);
    ownWindow->SetMultiSamples(0);
    window = ownWindow;
  }
  vtkNew<vtkVolumeProperty> property; // VTK's isosurface value goes on this copy
  property->DeepCopy(sourceProperty);
  const std::string dataset = vol.displayName.empty() ? vol.source : vol.displayName;
  const bool ml = vol.source.rfind("generated:marschner-lobb", 0) == 0;
  int dims[3];
  vol.image->GetDimensions(dims);
  std::function<double(double, double, double)> exact;
  if (ml) { // the analytic signal at index-space positions: the exact truth
    const double s = 2.0 / std::max(1, dims[0] - 1);
    exact = [s](double x, double y, double z) {
      return core::evaluateField(core::AnalyticFieldKind::MarschnerLobb, -1 + s * x, -1 + s * y, -1 + s * z);
    };
  }
  const double voxel = minSpacing(vol);
  const float iso = !std::isnan(o.isoValue) ? o.isoValue
                    : ml                    ? 0.5f
                                            : autoIsoValue(property, vol.info.range[0], vol.info.range[1]);
  core::RenderMode m = core::RenderMode::Composite;
  core::parseMode(mode, m);
  // A projection is never shaded (our mapper ignores the flag there; VTK's would be asked to
  // light the maximum's sample): every mapper and the reference project the same unlit colour.
  if (m == core::RenderMode::Mip || m == core::RenderMode::MinIp) property->SetShade(0);
  if (o.cutPlane && m != core::RenderMode::Composite) {
    error = "the cutting plane scene is composite only";
    return points;
  }
  const std::string modeLabel = o.cutPlane ? mode + "-cut" : mode;
  const StudyPlane plane = o.cutPlane ? studyCutPlane(vol, property, camera, window) : StudyPlane{};
  const std::vector<AccuracyVariant> variants = accuracyVariants(mode, o.quick, o.light);
  // The reference as a share of the study's work, the rest one part per variant.
  constexpr double kReferenceShare = 0.3;
  bool cancelled = false;
  auto report = [&](double fraction, const std::string& what) {
    if (cancelled) return false;
    if (progress && !progress(fraction, what)) cancelled = true;
    window->MakeCurrent(); // the caller's event loop may have made another context current
    return !cancelled;
  };
  auto render = [&](const AccuracyVariant& v, int frames) {
    OffscreenRequest req;
    req.leftMapper = v.mapper;
    req.width = (o.width + v.coarsen - 1) / v.coarsen;
    req.height = (o.height + v.coarsen - 1) / v.coarsen;
    req.timedFrames = frames;
    req.labels = false;
    req.window = window;
    req.camera = camera;
    req.technique[0] = v.technique;
    req.technique[0].sampleDistance = v.stepVoxels * voxel;
    req.technique[0].interactiveAdjust = false;
    req.technique[0].front.isoValue = iso; // VTK's GPU isosurface gets it too (applyIsoValue)
    if (o.cutPlane) applyStudyPlane(req.technique[0], v.mapper, plane);
    OffscreenResult r = renderOffscreen(vol, property, req);
    if (r.ok && v.coarsen > 1) r.image = enlarge(r.image, v.coarsen, o.width, o.height);
    return r;
  };
  // The reference: our mapper's reference mode at a quarter-voxel frame step.
  AccuracyVariant ref;
  ref.mapper = mapper_id::kVoxlab;
  ref.stepVoxels = 0.25;
  ref.technique.mode = m;
  ref.technique.reference = true;
  ref.technique.referenceSupersample = o.refSupersample;
  ref.technique.referenceStepScale = o.refStepScale;
  ref.technique.referenceField = exact;
  int lastPercent = -10;
  ref.technique.referenceProgress = [&](double f) {
    if (o.print) {
      const int p = static_cast<int>(f * 100);
      if (p >= lastPercent + 10) {
        std::fprintf(stderr, "  reference %s: %d%%\n", mode.c_str(), p);
        lastPercent = p;
      }
    }
    return report(f * kReferenceShare, "reference");
  };
  if (!report(0.0, "reference")) {
    error = "cancelled";
    return {};
  }
  const OffscreenResult reference = render(ref, 0);
  if (cancelled) {
    error = "cancelled";
    return {};
  }
  if (!reference.ok) {
    error = "reference failed: " + reference.error;
    return {};
  }
  if (o.print) std::printf("  %s reference: %.1f s\n", mode.c_str(), reference.firstFrameMs[0] / 1000.0);
  if (referenceMs) *referenceMs = reference.firstFrameMs[0];
  if (!o.referencePng.empty()) {
    std::string err;
    writePng(reference.image, o.referencePng, err);
  }
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const AccuracyVariant& v = variants[i];
    if (!report(kReferenceShare + (1.0 - kReferenceShare) * static_cast<double>(i) / variants.size(), v.name)) {
      error = "cancelled";
      return {};
    }
    const OffscreenResult r = render(v, o.frames);
    if (!r.ok) {
      if (o.print) std::printf("  %-40s FAILED: %s\n", v.name.c_str(), r.error.c_str());
      continue;
    }
    const core::ImageComparison c = core::compareImagesDetailed(r.image.pixels.data(), reference.image.pixels.data(),
                                                                o.width, o.height, 3, 3);
    AccuracyPoint p;
    p.dataset = dataset;
    p.mode = modeLabel;
    p.mapper = v.mapper;
    p.variant = v.name;
    p.interpolation = v.interpolation;
    p.stepVoxels = v.stepVoxels;
    p.ms = r.medianFrameMs[0];
    p.psnr = c.psnr;
    p.ssim = c.ssim;
    p.meanDeltaE = c.meanDeltaE;
    p.maxDeltaE = c.maxDeltaE;
    points.push_back(p);
    if (o.print) {
      std::printf("  %-44s %8.1f ms  PSNR %5.1f dB  SSIM %.4f  mean dE %.2f\n", v.name.c_str(), p.ms, p.psnr, p.ssim,
                  p.meanDeltaE);
      std::fflush(stdout);
    }
  }
  report(1.0, "done");
  markParetoFront(points);
  return points;
}

} // namespace voxlab
