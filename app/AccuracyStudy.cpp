#include "AccuracyStudy.h"

#include "AccuracyPlot.h"
#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "core/AnalyticField.h"
#include "core/ImageMetrics.h"
#include "vtk/BuiltinMappers.h"
#include "vtk/RayCastMapper.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QSysInfo>

#include <vtkContourValues.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkCamera.h>
#include <vtkVolumeMapper.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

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

std::string accuracyUsage() {
  return "usage: voxlab bench accuracy [--input SRC]... [--modes composite,iso,mip] [--size WxH]\n"
         "       [--frames N] [--ref-supersample S] [--ref-step-scale F] [--no-shade] [--quick]\n"
         "       [--out DIR]\n"
         "Defaults: generated:marschner-lobb:64 (exact analytic reference) and the default head CT,\n"
         "modes composite and iso with shading, 256x256, 3 timed frames, reference 2x2 rays per pixel\n"
         "at a quarter of a quarter-voxel step, output in ./accuracy-results. --quick: fewer variants.\n";
}

namespace {

struct Options {
  std::vector<std::string> inputs;
  std::vector<std::string> modes{"composite", "iso"};
  int width = 256, height = 256, frames = 3, refSupersample = 2;
  double refStepScale = 0.25; // of the quarter-voxel frame step: 1/16 voxel
  bool quick = false;
  bool shade = true; // shaded composite and iso, so the gradient knobs matter
  std::string out = "accuracy-results";
};

bool parseOptions(const std::vector<std::string>& args, Options& o, std::string& error) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&](std::string& v) {
      if (i + 1 >= args.size()) {
        error = a + " needs a value";
        return false;
      }
      v = args[++i];
      return true;
    };
    std::string v;
    if (a == "--quick") {
      o.quick = true;
    } else if (a == "--no-shade") {
      o.shade = false;
    } else if (a == "--input") {
      if (!next(v)) return false;
      o.inputs.push_back(v);
    } else if (a == "--modes") {
      if (!next(v)) return false;
      o.modes.clear();
      std::stringstream ss(v);
      for (std::string m; std::getline(ss, m, ',');) {
        if (m != "composite" && m != "iso" && m != "mip") {
          error = "--modes takes composite, iso and mip, got '" + m + "'";
          return false;
        }
        o.modes.push_back(m);
      }
    } else if (a == "--size") {
      if (!next(v) || std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 16 || o.height < 16) {
        error = "--size needs WxH of at least 16x16";
        return false;
      }
    } else if (a == "--frames") {
      if (!next(v)) return false;
      o.frames = std::max(1, std::atoi(v.c_str()));
    } else if (a == "--ref-supersample") {
      if (!next(v)) return false;
      o.refSupersample = std::clamp(std::atoi(v.c_str()), 1, 8);
    } else if (a == "--ref-step-scale") {
      if (!next(v)) return false;
      o.refStepScale = std::clamp(std::atof(v.c_str()), 1e-3, 1.0);
    } else if (a == "--out") {
      if (!next(v)) return false;
      o.out = v;
    } else {
      error = "unknown option '" + a + "'";
      return false;
    }
  }
  if (o.inputs.empty()) {
    std::string why;
    o.inputs = {"generated:marschner-lobb:64", defaultSample(why).source};
  }
  return true;
}

// One configuration to time and compare.
struct Variant {
  std::string mapper, name, interpolation = "linear";
  double stepVoxels = 1.0;
  Technique technique;
  int coarsen = 1; // render at 1/coarsen of the size, shown enlarged (the interactive image factor)
};

std::vector<Variant> variantsFor(const std::string& mode, bool quick) {
  core::RenderMode m = core::RenderMode::Composite;
  core::parseMode(mode, m);
  std::vector<Variant> v;
  auto ours = [&](core::Interpolation interp, double step, const std::string& extra = {}) {
    Variant x;
    x.mapper = mapper_id::kVoxlab;
    x.interpolation = core::interpolationName(interp);
    x.stepVoxels = step;
    x.technique.mode = m;
    x.technique.interpolation = interp;
    std::ostringstream n;
    n << x.interpolation << " step " << step << (extra.empty() ? "" : " " + extra);
    x.name = n.str();
    return x;
  };
  const std::vector<double> steps = quick ? std::vector<double>{2, 0.5} : std::vector<double>{2, 1, 0.5, 0.25};
  std::vector<core::Interpolation> filters{core::Interpolation::Nearest, core::Interpolation::Trilinear,
                                           core::Interpolation::CatmullRom};
  if (!quick && m != core::RenderMode::Isosurface) filters.push_back(core::Interpolation::CubicBSpline);
  for (core::Interpolation f : filters)
    for (double s : steps) v.push_back(ours(f, s));
  // The other knobs, one at a time, at trilinear and a one-voxel step.
  const core::Interpolation lin = core::Interpolation::Trilinear;
  if (m == core::RenderMode::Composite) {
    Variant a = ours(lin, 1, "no opacity correction");
    a.technique.opacityCorrection = false;
    v.push_back(a);
    Variant b = ours(lin, 1, "jittered");
    b.technique.jitter = true;
    v.push_back(b);
    for (float et : {0.95f, 0.999f}) {
      Variant c = ours(lin, 1, "early termination " + std::to_string(et).substr(0, 5));
      c.technique.earlyTerminationAlpha = et;
      v.push_back(c);
    }
  }
  if (m == core::RenderMode::Isosurface) {
    for (double s : {2.0, 1.0}) {
      Variant a = ours(lin, s, "no hit refinement");
      a.technique.refineIsoHit = false;
      v.push_back(a);
    }
  }
  if (m != core::RenderMode::Mip) {
    Variant g = ours(lin, 1, "Sobel gradients");
    g.technique.gradientFilter = core::GradientFilter::Sobel;
    v.push_back(g);
  }
  Variant k = ours(lin, 1, "image / 2");
  k.coarsen = 2;
  v.push_back(k);
  // VTK's mappers at their sample distances (they interpolate linearly from the property).
  auto vtk = [&](const std::string& id, double s) {
    Variant x;
    x.mapper = id;
    x.stepVoxels = s;
    x.technique.mode = m;
    std::ostringstream n;
    n << id << " step " << s;
    x.name = n.str();
    return x;
  };
  for (double s : steps) {
    if (m != core::RenderMode::Isosurface) v.push_back(vtk(mapper_id::kFixedPoint, s));
  }
  for (double s : quick ? std::vector<double>{1} : std::vector<double>{2, 1, 0.5}) v.push_back(vtk(mapper_id::kGpu, s));
  return v;
}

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

QJsonObject toJson(const AccuracyPoint& p) {
  return QJsonObject{{"dataset", QString::fromStdString(p.dataset)},
                     {"mode", QString::fromStdString(p.mode)},
                     {"mapper", QString::fromStdString(p.mapper)},
                     {"variant", QString::fromStdString(p.variant)},
                     {"interpolation", QString::fromStdString(p.interpolation)},
                     {"step_voxels", p.stepVoxels},
                     {"ms", p.ms},
                     {"psnr_db", std::isfinite(p.psnr) ? p.psnr : 999.0},
                     {"ssim_lab", p.ssim},
                     {"mean_delta_e", p.meanDeltaE},
                     {"max_delta_e", p.maxDeltaE},
                     {"pareto", p.pareto}};
}

bool writeFile(const QString& path, const QByteArray& bytes, std::string& error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    error = "cannot write " + path.toStdString() + ": " + f.errorString().toStdString();
    return false;
  }
  return true;
}

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '-';
  return out;
}

} // namespace

std::string accuracyCsv(const std::vector<AccuracyPoint>& points) {
  std::ostringstream csv;
  csv << "dataset,mode,mapper,variant,interpolation,step_voxels,ms,psnr_db,ssim_lab,mean_delta_e,max_delta_e,pareto\n";
  for (const AccuracyPoint& p : points) {
    csv << '"' << p.dataset << "\"," << p.mode << ',' << p.mapper << ",\"" << p.variant << "\"," << p.interpolation
        << ',' << p.stepVoxels << ',' << p.ms << ',' << p.psnr << ',' << p.ssim << ',' << p.meanDeltaE << ','
        << p.maxDeltaE << ',' << (p.pareto ? 1 : 0) << '\n';
  }
  return csv.str();
}

bool writeAccuracyCsv(const std::vector<AccuracyPoint>& points, const std::string& path, std::string& error) {
  return writeFile(QString::fromStdString(path), QByteArray::fromStdString(accuracyCsv(points)), error);
}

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
  const std::vector<Variant> variants = variantsFor(mode, o.quick);
  // The reference as a share of the study's work, the rest one part per variant.
  constexpr double kReferenceShare = 0.3;
  bool cancelled = false;
  auto report = [&](double fraction, const std::string& what) {
    if (cancelled) return false;
    if (progress && !progress(fraction, what)) cancelled = true;
    window->MakeCurrent(); // the caller's event loop may have made another context current
    return !cancelled;
  };
  auto render = [&](const Variant& v, int frames) {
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
    OffscreenResult r = renderOffscreen(vol, property, req);
    if (r.ok && v.coarsen > 1) r.image = enlarge(r.image, v.coarsen, o.width, o.height);
    return r;
  };
  // The reference: our mapper's reference mode at a quarter-voxel frame step.
  Variant ref;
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
    const Variant& v = variants[i];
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
    p.mode = mode;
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

int runAccuracyBench(const std::vector<std::string>& args) {
  Options o;
  std::string error;
  if (!parseOptions(args, o, error)) {
    std::fprintf(stderr, "voxlab bench accuracy: %s\n%s", error.c_str(), accuracyUsage().c_str());
    return 2;
  }
  if (!QDir().mkpath(QString::fromStdString(o.out))) {
    std::fprintf(stderr, "voxlab bench accuracy: cannot create %s\n", o.out.c_str());
    return 1;
  }
  std::vector<AccuracyPoint> points;
  QJsonArray references;
  vtkNew<vtkRenderWindow> window; // one for all renders (one X connection, one GL context)
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  for (const std::string& input : o.inputs) {
    const LoadResult loaded = loadVolume(input);
    if (!loaded.ok) {
      std::fprintf(stderr, "voxlab bench accuracy: %s\n", loaded.error.c_str());
      return 1;
    }
    const LoadedVolume& vol = loaded.volume;
    const std::string dataset = vol.displayName.empty() ? input : vol.displayName;
    const TransferPreset& preset = defaultPresetFor(vol.info.modality, vol.info.range[0]);
    vtkNew<vtkVolumeProperty> property;
    applyPreset(preset, vol.info.range[0], vol.info.range[1], property);
    property->SetShade(o.shade ? 1 : 0);
    const bool ml = input.rfind("generated:marschner-lobb", 0) == 0;
    int dims[3];
    vol.image->GetDimensions(dims);
    const float iso = ml ? 0.5f : autoIsoValue(property, vol.info.range[0], vol.info.range[1]);
    std::printf("%s: %dx%dx%d, preset %s, iso %.4g, reference %s\n", dataset.c_str(), dims[0], dims[1], dims[2],
                preset.id.c_str(), iso, ml ? "exact analytic field" : "Catmull-Rom of the voxels");
    StudyOptions so;
    so.width = o.width;
    so.height = o.height;
    so.frames = o.frames;
    so.refSupersample = o.refSupersample;
    so.refStepScale = o.refStepScale;
    so.quick = o.quick;
    so.isoValue = iso;
    so.print = true;
    for (const std::string& mode : o.modes) {
      so.referencePng = o.out + "/" + slug(dataset) + "-" + mode + "-reference.png";
      double referenceMs = 0.0;
      const std::vector<AccuracyPoint> got =
          studyScene(vol, property, nullptr, mode, so, nullptr, window, error, &referenceMs);
      if (!error.empty()) {
        std::fprintf(stderr, "voxlab bench accuracy: %s\n", error.c_str());
        return 1;
      }
      references.append(QJsonObject{{"dataset", QString::fromStdString(dataset)},
                                    {"mode", QString::fromStdString(mode)},
                                    {"seconds", referenceMs / 1000.0},
                                    {"exact_field", ml}});
      points.insert(points.end(), got.begin(), got.end());
    }
  }
  markParetoFront(points);
  // Tables.
  QJsonArray rows;
  for (const AccuracyPoint& p : points) rows.append(toJson(p));
  const QJsonObject doc{{"generated", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                        {"machine", QSysInfo::prettyProductName() + " " + QSysInfo::currentCpuArchitecture()},
                        {"size", QJsonArray{o.width, o.height}},
                        {"frames", o.frames},
                        {"references", references},
                        {"results", rows}};
  const QString out = QString::fromStdString(o.out);
  if (!writeFile(out + "/accuracy.csv", QByteArray::fromStdString(accuracyCsv(points)), error) ||
      !writeFile(out + "/accuracy.json", QJsonDocument(doc).toJson(), error)) {
    std::fprintf(stderr, "voxlab bench accuracy: %s\n", error.c_str());
    return 1;
  }
  // One plot per data set and mode, the fronts as text, and all of it as Markdown tables.
  std::ostringstream md;
  md << "Size " << o.width << "x" << o.height << ", median of " << o.frames
     << " frames; error against the reference (" << o.refSupersample << "x" << o.refSupersample
     << " rays per pixel, step " << o.refStepScale << " of a quarter voxel). * = on the Pareto front.\n";
  std::vector<std::pair<std::string, std::string>> groups;
  for (const AccuracyPoint& p : points) {
    if (std::find(groups.begin(), groups.end(), std::make_pair(p.dataset, p.mode)) == groups.end())
      groups.emplace_back(p.dataset, p.mode);
  }
  for (const auto& [dataset, mode] : groups) {
    std::vector<AccuracyPoint> g;
    for (const AccuracyPoint& p : points)
      if (p.dataset == dataset && p.mode == mode) g.push_back(p);
    const std::string file = o.out + "/" + slug(dataset) + "-" + mode + ".png";
    if (!writeAccuracyPlot(g, dataset + ", " + mode + ": mean dE76 against the reference vs frame time", file, error)) {
      std::fprintf(stderr, "voxlab bench accuracy: %s\n", error.c_str());
      return 1;
    }
    std::sort(g.begin(), g.end(), [](const AccuracyPoint& a, const AccuracyPoint& b) { return a.ms < b.ms; });
    std::printf("\nPareto front, %s, %s (ms -> mean dE):\n", dataset.c_str(), mode.c_str());
    for (const AccuracyPoint& p : g)
      if (p.pareto) std::printf("  %8.1f ms  %6.2f  %s\n", p.ms, p.meanDeltaE, p.variant.c_str());
    md << "\n### " << dataset << ", " << mode << "\n\n| configuration | ms | mean dE76 | PSNR dB | SSIM (Lab) | front |\n"
       << "|---|---|---|---|---|---|\n";
    for (const AccuracyPoint& p : g) {
      char row[256];
      std::snprintf(row, sizeof row, "| %s | %.1f | %.2f | %.1f | %.4f | %s |\n", p.variant.c_str(), p.ms, p.meanDeltaE,
                    p.psnr, p.ssim, p.pareto ? "*" : "");
      md << row;
    }
  }
  if (!writeFile(out + "/accuracy.md", QByteArray::fromStdString(md.str()), error)) {
    std::fprintf(stderr, "voxlab bench accuracy: %s\n", error.c_str());
    return 1;
  }
  std::printf("\nwrote %s/accuracy.csv, accuracy.json, accuracy.md and %zu plots\n", o.out.c_str(), groups.size());
  return 0;
}

} // namespace voxlab
