// `voxlab bench speed`: the runner (scenes, modes, the interleaved frames). Tables: SpeedReport.cpp.
#include "SpeedBench.h"

#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "vtk/BuiltinMappers.h"
#include "vtk/RayCastMapper.h"
#include "vtk/Technique.h"

#include <vtkContourValues.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedShortArray.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace voxlab {

namespace {

const std::vector<std::string> kScenes = {"ct-skin-bone", "ct-bone", "ct-mip", "mri", "marschner-lobb", "sparse"};
const std::vector<std::string> kModes = {"mip", "composite", "shaded", "iso", "levoy", "drag"};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// A small object in a large empty volume: 256^3 uint16, zero but for a sphere of radius 20
// voxels (1000 inside, a one-voxel ramp at the surface) centred 40 voxels from one corner.
LoadedVolume sparseSphere(int n = 256) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  vtkNew<vtkUnsignedShortArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  unsigned short* v = values->GetPointer(0);
  std::fill(v, v + values->GetNumberOfTuples(), static_cast<unsigned short>(0));
  constexpr double c = 40.0, r = 20.0;
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const double d = std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c));
        const double a = std::clamp(r + 0.5 - d, 0.0, 1.0);
        v[(static_cast<std::size_t>(z) * n + y) * n + x] = static_cast<unsigned short>(std::lround(1000 * a));
      }
  image->GetPointData()->SetScalars(values);
  LoadedVolume vol;
  vol.image = image;
  describeImage(image, vol.info);
  vol.info.format = "generated in voxlab bench speed";
  vol.source = "bench:sparse-sphere:" + std::to_string(n);
  vol.displayName = "sphere r20 in an empty " + std::to_string(n) + "^3";
  return vol;
}

double minSpacing(const LoadedVolume& v) {
  const double s = std::min({std::fabs(v.info.spacing[0]), std::fabs(v.info.spacing[1]), std::fabs(v.info.spacing[2])});
  return s > 0 ? s : 1.0;
}

struct Scene {
  std::string id;
  std::shared_ptr<LoadedVolume> volume;
  const TransferPreset* preset = nullptr;
};

// One row: both mappers side by side in one window, so each window frame renders ours then
// VTK's (A B A B) after a warm-up frame of both.
struct Case {
  std::string mode;
  double stepVoxels = 0; // 0: the equal default step (effectiveSampleDistance)
  int width = 512, height = 512;
  int frames = 5;
};

struct Pair {
  bool ok = false;
  std::string error, vtkMapper, vtkMode;
  OffscreenResult r;
  bool vtkGradients = false;
};

Pair renderPair(const LoadedVolume& vol, const TransferPreset& preset, const Case& c, vtkRenderWindow* window) {
  Pair p;
  core::RenderMode mode = core::RenderMode::Composite;
  // "drag": shaded composite as the window renders it while the camera moves (VTK's
  // interactor asks 15 frames/s): our coarse frame against fixed-point's own adjustment.
  const bool drag = c.mode == "drag";
  const bool shade = c.mode == "shaded" || c.mode == "iso" || c.mode == "levoy" || drag;
  if (c.mode == "mip") mode = core::RenderMode::Mip;
  else if (c.mode == "iso") mode = core::RenderMode::Isosurface;
  else if (c.mode == "levoy") mode = core::RenderMode::Levoy;
  vtkNew<vtkVolumeProperty> property;
  applyPreset(preset, vol.info.range[0], vol.info.range[1], property);
  property->SetShade(shade ? 1 : 0);
  vtkNew<vtkVolumeProperty> vtkProperty; // VTK's side: the same, plus what its nearest mode needs
  vtkProperty->DeepCopy(property);
  Technique t;
  t.mode = mode;
  t.interactiveAdjust = drag;
  if (c.stepVoxels > 0) t.sampleDistance = c.stepVoxels * minSpacing(vol);
  p.vtkMapper = mapper_id::kFixedPoint;
  p.vtkMode = c.mode == "mip" ? "mip" : (drag ? "composite, interactive" : "composite");
  if (mode == core::RenderMode::Isosurface) {
    const float iso = autoIsoValue(property, vol.info.range[0], vol.info.range[1]);
    t.front.isoValue = iso;
    vtkProperty->GetIsoSurfaceValues()->SetValue(0, iso);
    p.vtkMapper = mapper_id::kGpu;
    p.vtkMode = "iso " + std::to_string(static_cast<int>(std::lround(iso)));
  } else if (mode == core::RenderMode::Levoy) {
    // Opacity weighted by gradient magnitude: 0 on flat regions, full at a tenth of the value
    // range per voxel (scalar units per world unit, as VTK's gradient opacity takes them).
    vtkNew<vtkPiecewiseFunction> g;
    g->AddPoint(0.0, 0.0);
    g->AddPoint(0.1 * (vol.info.range[1] - vol.info.range[0]) / minSpacing(vol), 1.0);
    vtkProperty->SetGradientOpacity(g);
    p.vtkMode = "composite + gradient opacity";
  }
  // The fixed-point mapper computes its encoded normals and magnitudes for shading or gradient
  // opacity, never for MIP.
  p.vtkGradients = p.vtkMapper == mapper_id::kFixedPoint && mode != core::RenderMode::Mip &&
                   (shade || mode == core::RenderMode::Levoy || !preset.gradientOpacity.empty());
  OffscreenRequest req;
  req.leftMapper = mapper_id::kVoxlab;
  req.rightMapper = p.vtkMapper;
  req.width = 2 * c.width;
  req.height = c.height;
  req.timedFrames = c.frames;
  req.labels = false;
  req.technique[0] = req.technique[1] = t;
  req.rightProperty = vtkProperty;
  req.window = window;
  if (drag) req.desiredUpdateRate = 15.0;
  p.r = renderOffscreen(vol, property, req);
  p.ok = p.r.ok;
  p.error = p.r.error;
  if (p.ok && std::fabs(p.r.step[0] - p.r.step[1]) > 1e-9 * p.r.step[0]) {
    p.ok = false; // never report a row whose sides stepped apart
    p.error = "the sides' steps differ";
  }
  return p;
}

SpeedRow rowFrom(const Scene& s, const std::string& mode, const Pair& p, const MachineInfo& m) {
  SpeedRow row;
  row.scene = s.id;
  row.preset = s.preset->id;
  row.mode = mode;
  row.vtkMapper = p.vtkMapper;
  row.vtkMode = p.vtkMode;
  row.ok = p.ok;
  row.error = p.error;
  if (!p.ok) return row;
  const LoadedVolume& vol = *s.volume;
  row.step = p.r.step[0];
  row.stepVoxels = row.step / minSpacing(vol);
  row.ours = summarize(p.r.frameMs[0]);
  row.vtk = summarize(p.r.frameMs[1]);
  row.ratio = row.ours.median > 0 ? row.vtk.median / row.ours.median : 0;
  row.stats = p.r.stats[0];
  if (row.stats.samplesInterpolated > 0) {
    row.nsPerSample = row.ours.median * 1e6 * m.smpThreads / static_cast<double>(row.stats.samplesInterpolated);
    if (m.ceiling.nsPerSample > 0) row.ceilingPercent = 100.0 * m.ceiling.nsPerSample / row.nsPerSample;
  }
  row.voxels = vol.info.voxelCount();
  if (row.voxels > 0) row.oursBytesPerVoxel = static_cast<double>(p.r.derivedBytes[0]) / static_cast<double>(row.voxels);
  row.vtkBytesPerVoxel = p.vtkMapper == mapper_id::kFixedPoint ? fixedPointBytesPerVoxel(vol.info.dims, p.vtkGradients) : -1;
  return row;
}

ScalingRow scalingFrom(const std::string& axis, const std::string& value, const Pair& p) {
  ScalingRow row;
  row.axis = axis;
  row.value = value;
  row.ok = p.ok;
  row.error = p.error;
  if (!p.ok) return row;
  row.ours = summarize(p.r.frameMs[0]);
  row.vtk = summarize(p.r.frameMs[1]);
  row.ratio = row.ours.median > 0 ? row.vtk.median / row.ours.median : 0;
  row.stats = p.r.stats[0];
  return row;
}

std::string parse(const std::vector<std::string>& args, SpeedOptions& o) {
  bool framesGiven = false, scenesGiven = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string* { return i + 1 < args.size() ? &args[++i] : nullptr; };
    const std::string* v = nullptr;
    if (a == "--quick") o.quick = true;
    else if (a == "--scaling") o.scaling = true;
    else if (a == "--frames" || a == "--size" || a == "--scenes" || a == "--modes" || a == "--out") {
      if (!(v = value())) return a + " needs a value";
      if (a == "--frames") {
        char* end = nullptr;
        const long n = std::strtol(v->c_str(), &end, 10);
        if (*end || n < 1 || n > 1000) return "--frames needs a whole number 1..1000, got '" + *v + "'";
        o.frames = static_cast<int>(n);
        framesGiven = true;
      } else if (a == "--size") {
        char x = 0, extra = 0;
        if (std::sscanf(v->c_str(), "%d%c%d%c", &o.width, &x, &o.height, &extra) != 3 || x != 'x' || o.width < 16 ||
            o.height < 16 || o.width > 4096 || o.height > 4096)
          return "--size needs WxH per side, 16..4096 each, got '" + *v + "'";
      } else if (a == "--scenes") {
        o.scenes = splitList(*v);
        scenesGiven = true;
        for (const auto& s : o.scenes)
          if (std::find(kScenes.begin(), kScenes.end(), s) == kScenes.end())
            return "--scenes: unknown scene '" + s + "'";
      } else if (a == "--modes") {
        o.modes = splitList(*v);
        for (const auto& m : o.modes)
          if (std::find(kModes.begin(), kModes.end(), m) == kModes.end()) return "--modes: unknown mode '" + m + "'";
      } else {
        o.outDir = *v;
      }
    } else return "unknown option '" + a + "'";
  }
  if (o.quick && !framesGiven) o.frames = 2;
  if (o.quick && !scenesGiven) o.scenes = {"ct-skin-bone"};
  if (o.scenes.empty()) o.scenes = kScenes;
  if (o.modes.empty()) o.modes = kModes;
  return {};
}

} // namespace

std::string speedUsage() {
  return "usage: voxlab bench speed [--frames N] [--size WxH] [--scenes a,b] [--modes a,b] [--quick] [--scaling]\n"
         "                          [--out DIR]\n"
         "Times our ray caster against VTK's mappers on every scene x mode in one process, at the same step,\n"
         "camera, light, transfer function and image size; both mappers' frames interleave after a warm-up.\n"
         "Prints a Markdown table (median, min, max ms, VTK/ours, our samples, ns per interpolated sample,\n"
         "share of the sampler ceiling measured at the start, derived bytes per voxel); never asserts.\n"
         "  --frames N    timed frames per side (default 5)\n"
         "  --size WxH    image size of each side (default 512x512)\n"
         "  --scenes      of ct-skin-bone, ct-bone, ct-mip (the default head CT with that preset), mri\n"
         "                (mricron-data's ch2), marschner-lobb (256^3), sparse (a sphere of radius 20 in an\n"
         "                empty 256^3); default all\n"
         "  --modes       of mip, composite, shaded, iso (against the GPU mapper's isosurface), levoy\n"
         "                (against fixed-point with gradient opacity), drag (shaded composite as rendered\n"
         "                while the camera moves: our coarse frame, fixed-point's own adjustment);\n"
         "                default all\n"
         "  --quick       the first scene only and 2 frames (unless --scenes / --frames say otherwise)\n"
         "  --scaling     also the cost against pixels (256^2..1024^2), volume size (128^3..512^3, Marschner-\n"
         "                Lobb) and step (1..0.25 voxel): ours and fixed-point, composite\n"
         "  --out DIR     also write DIR/speed.md and DIR/speed.json\n";
}

int runSpeedBench(const std::vector<std::string>& args) {
  SpeedReport report;
  if (const std::string e = parse(args, report.options); !e.empty()) {
    std::fprintf(stderr, "voxlab bench speed: %s\n%s", e.c_str(), speedUsage().c_str());
    return 2;
  }
  const SpeedOptions& o = report.options;
  std::fprintf(stderr, "measuring the sampler ceiling...\n");
  report.machine = describeMachine(true);
  const MachineInfo& m = report.machine;

  // Scenes, each volume loaded once.
  std::map<std::string, std::shared_ptr<LoadedVolume>> loaded;
  auto load = [&](const std::string& key, const std::string& source) -> std::shared_ptr<LoadedVolume> {
    if (auto it = loaded.find(key); it != loaded.end()) return it->second;
    std::shared_ptr<LoadedVolume> v;
    if (key == "sparse") {
      v = std::make_shared<LoadedVolume>(sparseSphere());
    } else {
      LoadResult r = loadVolume(source);
      if (r.ok) v = std::make_shared<LoadedVolume>(std::move(r.volume));
      else report.notes.push_back("Skipped " + key + ": " + r.error);
    }
    return loaded[key] = v;
  };
  std::vector<Scene> scenes;
  for (const std::string& id : o.scenes) {
    Scene s;
    s.id = id;
    if (id.rfind("ct-", 0) == 0) {
      std::string why;
      const SampleVolume ct = defaultSample(why);
      if (!why.empty()) {
        report.notes.push_back("Skipped " + id + ": " + why);
        continue;
      }
      s.volume = load("ct", ct.source);
      s.preset = findPreset(id);
    } else if (id == "mri") {
      const auto samples = sampleVolumes();
      const SampleVolume* ch2 = findSample(samples, "ch2");
      std::string source = ch2 && ch2->available ? ch2->source : "";
      if (source.empty() && std::filesystem::exists("../shared/data/mri/ch2.nii.gz")) source = "../shared/data/mri/ch2.nii.gz";
      if (source.empty()) {
        report.notes.push_back("Skipped mri: mricron-data's ch2.nii.gz is not installed");
        continue;
      }
      s.volume = load("mri", source);
      if (s.volume && s.volume->info.modality.empty()) s.volume->info.modality = "MR";
    } else if (id == "marschner-lobb") {
      s.volume = load(id, "generated:marschner-lobb:256");
    } else {
      s.volume = load("sparse", "");
    }
    if (!s.volume) continue;
    if (!s.preset) s.preset = &defaultPresetFor(s.volume->info.modality, s.volume->info.range[0]);
    scenes.push_back(s);
  }

  vtkNew<vtkRenderWindow> window; // one X connection and GL context for every row
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  const std::size_t total = scenes.size() * o.modes.size();
  std::size_t done = 0;
  for (const Scene& s : scenes) {
    for (const std::string& mode : o.modes) {
      Case c;
      c.mode = mode;
      c.width = o.width;
      c.height = o.height;
      c.frames = o.frames;
      const SpeedRow row = rowFrom(s, mode, renderPair(*s.volume, *s.preset, c, window), m);
      ++done;
      if (row.ok) {
        std::fprintf(stderr, "[%zu/%zu] %s %s: ours %.1f ms, %s %.1f ms, VTK/ours %.2f, step %.3g\n", done, total,
                     s.id.c_str(), mode.c_str(), row.ours.median, row.vtkMapper.c_str(), row.vtk.median, row.ratio,
                     row.step);
      } else {
        std::fprintf(stderr, "[%zu/%zu] %s %s: FAILED: %s\n", done, total, s.id.c_str(), mode.c_str(),
                     row.error.c_str());
      }
      report.rows.push_back(row);
    }
  }

  if (o.scaling) {
    const TransferPreset* preset = nullptr;
    auto run = [&](const std::string& axis, const std::string& value, int n, int px, double stepVoxels) {
      auto vol = load("ml" + std::to_string(n), "generated:marschner-lobb:" + std::to_string(n));
      if (!vol) return;
      if (!preset) preset = &defaultPresetFor(vol->info.modality, vol->info.range[0]);
      Case c;
      c.mode = "composite";
      c.width = c.height = px;
      c.frames = o.frames;
      c.stepVoxels = stepVoxels;
      report.scaling.push_back(scalingFrom(axis, value, renderPair(*vol, *preset, c, window)));
      const ScalingRow& r = report.scaling.back();
      if (r.ok) {
        std::fprintf(stderr, "[scaling] %s %s: ours %.1f ms, fixedpoint %.1f ms\n", axis.c_str(), value.c_str(),
                     r.ours.median, r.vtk.median);
      } else {
        std::fprintf(stderr, "[scaling] %s %s: FAILED: %s\n", axis.c_str(), value.c_str(), r.error.c_str());
      }
    };
    for (int px : o.quick ? std::vector<int>{256, 512} : std::vector<int>{256, 512, 768, 1024})
      run("pixels per side", std::to_string(px) + "x" + std::to_string(px), 256, px, 0.5);
    for (int n : o.quick ? std::vector<int>{64, 128} : std::vector<int>{128, 256, 384, 512}) {
      run("volume", std::to_string(n) + "^3", n, 512, 0.5);
      if (n != 256) loaded.erase("ml" + std::to_string(n)); // free the big ones as we go
    }
    for (double st : o.quick ? std::vector<double>{1, 0.5} : std::vector<double>{1, 0.5, 0.25}) {
      char v[32];
      std::snprintf(v, sizeof v, "%g voxel", st);
      run("step", v, 256, 512, st);
    }
  }

  const std::string md = speedMarkdown(report);
  std::fputs(md.c_str(), stdout);
  if (!o.outDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    std::ofstream(o.outDir + "/speed.md") << md;
    std::ofstream(o.outDir + "/speed.json") << speedJson(report);
    if (!std::ifstream(o.outDir + "/speed.json")) {
      std::fprintf(stderr, "voxlab bench speed: cannot write into '%s'\n", o.outDir.c_str());
      return 1;
    }
    std::fprintf(stderr, "wrote %s/speed.md and %s/speed.json\n", o.outDir.c_str(), o.outDir.c_str());
  }
  return 0;
}

} // namespace voxlab
