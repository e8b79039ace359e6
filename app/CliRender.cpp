// `voxlab render`: its arguments, parsed and validated before anything loads, and the command.
#include "Cli.h"

#include "CliArgs.h"
#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "SceneSetup.h"
#include "Session.h"
#include "Slab.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "vtk/MapperCatalog.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkTimerLog.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

namespace voxlab {
namespace {

using cli::fail;

// `render --session FILE --out PNG [--size WxH]`: everything else comes from the session.
int renderSessionCommand(const RenderArgs& a) {
  Session session;
  QString error;
  if (!loadSession(QString::fromStdString(a.session), session, error)) return fail(error.toStdString());
  LoadOptions options;
  options.modalityHint = session.modality;
  options.dicomSeries = session.dicomSeries;
  LoadResult loaded = loadVolume(session.source, options);
  if (!loaded.ok) return fail("the session's volume: " + loaded.error);
  OffscreenResult r = renderSession(session, loaded.volume, a.request.width, a.request.height);
  if (!r.ok) return fail(r.error);
  std::string writeError;
  if (!writePng(r.image, a.out, writeError)) return fail(writeError);
  std::printf("session %s: %s, left %s (%s) %.1f ms", a.session.c_str(), session.source.c_str(),
              session.sides[0].mapper.c_str(), core::modeName(session.sides[0].mode), r.firstFrameMs[0]);
  if (session.sideBySide) {
    std::printf(", right %s (%s) %.1f ms", session.sides[1].mapper.c_str(), core::modeName(session.sides[1].mode),
                r.firstFrameMs[1]);
  }
  std::printf("\nwrote %s\n", a.out.c_str());
  return 0;
}

std::string parseSessionArgs(const std::vector<std::string>& args, RenderArgs& out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    if (i + 1 >= args.size()) return f + " needs a value (with --session only --out and --size apply)";
    const std::string& v = args[++i];
    if (f == "--session") out.session = v;
    else if (f == "--out") out.out = v;
    else if (f == "--size") {
      if (!cli::parseSize(v, out.request.width, out.request.height)) return "--size needs WxH, got '" + v + "'";
    } else return "with --session only --out and --size apply, not '" + f + "'";
  }
  return out.out.empty() ? "--out FILE.png is required" : "";
}

} // namespace

namespace {
std::string mapperModesText() {
  std::string s;
  for (const MapperEntry& e : mapperCatalog()) {
    std::string modes;
    for (core::RenderMode m : e.modes) modes += (modes.empty() ? "" : ", ") + std::string(core::modeName(m));
    s += "  " + e.id + ": " + (modes.empty() ? "none, renders " + e.fallback : modes) + "\n";
  }
  return s;
}

// "composite", or what the mapper draws instead of a mode it lacks.
std::string renderedMode(const std::string& id, core::RenderMode mode) {
  const MapperEntry* e = findMapper(id);
  if (!e || e->supports(mode)) return core::modeName(mode);
  return e->fallback + ", it has no " + core::modeName(mode) + " mode";
}
} // namespace

std::string renderUsage() {
  return "usage: voxlab render [OPTIONS] --out FILE.png\n"
         "  renders one frame offscreen; without --mapper the window's default pair side by side\n"
         "  (" + defaultMapper(0).id + " left, " + defaultMapper(1).id + " right, both composite)\n"
         "  [--input FILE] [--mapper NAME] [--right NAME] [--preset NAME]\n"
         "  [--size WxH] [--azimuth DEG] [--elevation DEG] [--zoom F] [--frames N] [--series K]\n"
         "  [--mode MODE] [--right-mode MODE] [--iso V] [--shade|--no-shade] [--no-labels]\n"
         "  [--interpolation nearest|linear] [--step S] [--no-interactive]\n"
         "  [--slab MM]   both sides render only a slab MM thick (0.5 up to the volume's extent),\n"
         "                centred on --cut-plane's plane (without it the z plane through the centre)\n"
         "  [--cut-plane NX,NY,NZ[,OFFSET]] [--back-mode MODE] [--crop X0,X1,Y0,Y1,Z0,Z1]\n"
         "  [--print-plan] [--stats]\n"
         "usage: voxlab render --session FILE.json --out FILE.png [--size WxH]\n"
         "  renders a saved session (File > Save Session) as the window showed it\n"
         "  [--setting KEY=VALUE]   a setting of --mapper's (voxlab mappers lists them)\n"
         "MODE: what each mapper renders (others render its fallback):\n" + mapperModesText() +
         "The cut plane passes through the volume centre, moved OFFSET world units along its\n"
         "normal; the normal's side keeps --mode. FILE may also be generated:FIELD[:N] with FIELD one\n"
         "of marschner-lobb, ramp, sphere. --crop renders both sides only inside the box, in the\n"
         "data's coordinates (voxlab info prints origin and spacing; the window's View > Crop Box).\n"
         "mappers: " + mapperIdList() + "\n";
}

std::string parseRenderArgs(const std::vector<std::string>& args, RenderArgs& out) {
  if (std::find(args.begin(), args.end(), "--session") != args.end()) return parseSessionArgs(args, out);
  OffscreenRequest& req = out.request;
  req.leftMapper.clear();
  Technique& left = req.technique[0];
  Technique& right = req.technique[1];
  cli::ArgReader a{args, 0, {}};
  for (; !a.done(); ++a.i) {
    const std::string f = a.flag();
    std::optional<std::string> v;
    std::string error;
    double n = 0;
    if (f == "--input" && (v = a.value(f))) out.input = *v;
    else if (f == "--mapper" && (v = a.value(f))) error = checkMapper(f, req.leftMapper = *v);
    else if (f == "--right" && (v = a.value(f))) error = checkMapper(f, req.rightMapper = *v);
    else if (f == "--preset" && (v = a.value(f))) error = checkPreset(f, out.preset = *v);
    else if (f == "--out" && (v = a.value(f))) out.out = *v;
    else if (f == "--size" && (v = a.value(f))) {
      if (!cli::parseSize(*v, req.width, req.height)) error = "--size needs WxH, got '" + *v + "'";
    } else if (f == "--azimuth" && a.number(f, n)) req.move.azimuth = n;
    else if (f == "--elevation" && a.number(f, n)) req.move.elevation = n;
    else if (f == "--zoom" && a.number(f, n)) {
      if (n <= 0) error = "--zoom must be positive";
      req.move.zoom = n;
    } else if (f == "--frames" && a.number(f, n)) req.timedFrames = static_cast<int>(n);
    else if (f == "--series" && a.number(f, n)) out.load.dicomSeries = static_cast<int>(n);
    else if (f == "--no-labels") req.labels = false;
    else if (f == "--mode" && (v = a.value(f))) { error = checkMode(f, *v, &left.mode); out.leftModeGiven = true; }
    else if (f == "--right-mode" && (v = a.value(f))) { error = checkMode(f, *v, &right.mode); out.rightModeGiven = true; }
    else if (f == "--back-mode" && (v = a.value(f))) error = checkMode(f, *v, &left.backMode);
    else if (f == "--slab" && a.number(f, n)) {
      if (!(n >= kMinSlabThickness)) {
        char why[96];
        std::snprintf(why, sizeof why, "--slab needs a thickness of at least %g, got %g", kMinSlabThickness, n);
        error = why;
      }
      out.slab = n;
    }
    else if (f == "--iso" && a.number(f, n)) left.front.isoValue = left.back.isoValue = static_cast<float>(n);
    else if (f == "--step" && a.number(f, n)) {
      if (n <= 0) error = "--step must be positive";
      left.sampleDistance = n;
      out.stepGiven = true;
    } else if (f == "--shade") out.shade = 1;
    else if (f == "--no-shade") out.shade = 0;
    else if (f == "--no-interactive") { left.interactiveAdjust = false; out.interactiveGiven = true; }
    else if (f == "--setting" && (v = a.value(f))) {
      const std::size_t eq = v->find('=');
      std::vector<double> number;
      if (eq == std::string::npos || eq == 0 || !cli::parseNumbers(v->substr(eq + 1), number) || number.size() != 1) {
        error = "--setting needs KEY=VALUE, got '" + *v + "'";
      } else {
        left.mapperSettings.emplace_back(v->substr(0, eq), number[0]);
      }
    } else if (f == "--print-plan") out.printPlan = true;
    else if (f == "--stats") out.printStats = true;
    else if (f == "--interpolation" && (v = a.value(f))) {
      if (*v != "nearest" && *v != "linear") error = "--interpolation must be nearest or linear, got '" + *v + "'";
      out.interpolation = *v;
    } else if (f == "--cut-plane" && (v = a.value(f))) {
      const std::vector<double>& p = out.cutPlane;
      if (!cli::parseNumbers(*v, out.cutPlane) || (p.size() != 3 && p.size() != 4) || (p[0] == 0 && p[1] == 0 && p[2] == 0)) {
        error = "--cut-plane needs NX,NY,NZ[,OFFSET] with a non-zero normal, got '" + *v + "'";
      }
    } else if (f == "--crop" && (v = a.value(f))) {
      std::vector<double> c;
      const bool numbers = cli::parseNumbers(*v, c) && c.size() == 6;
      if (!numbers || !(c[0] < c[1] && c[2] < c[3] && c[4] < c[5])) {
        error = "--crop needs X0,X1,Y0,Y1,Z0,Z1 in data coordinates with each minimum below its maximum, got '" + *v + "'";
      } else {
        left.cropping = true;
        std::copy(c.begin(), c.end(), left.croppingPlanes);
      }
    } else if (a.error.empty()) error = "unknown option '" + f + "' (voxlab render --help lists them)";
    if (!a.error.empty()) return a.error;
    if (!error.empty()) return error;
  }
  if (out.out.empty()) return "--out FILE.png is required";
  if (const MapperEntry* e = left.mapperSettings.empty() ? nullptr : findMapper(req.leftMapper)) {
    for (const auto& [key, value] : left.mapperSettings) {
      const auto s = std::find_if(e->settings.begin(), e->settings.end(), [&](const MapperSetting& m) { return m.key == key; });
      if (s == e->settings.end()) return "--setting: mapper '" + e->id + "' has no setting '" + key + "' (voxlab mappers lists them)";
      if (!(value >= s->minValue && value <= s->maxValue)) {
        char range[64];
        std::snprintf(range, sizeof range, "%g and %g", s->minValue, s->maxValue);
        return "--setting " + key + " must be within " + range;
      }
    }
  } else if (!left.mapperSettings.empty()) {
    return "--setting needs --mapper";
  }
  if (req.leftMapper.empty()) {
    // The window's default pair, as it opens before anything is remembered.
    req.leftMapper = defaultMapper(0).id;
    if (req.rightMapper.empty()) req.rightMapper = defaultMapper(1).id;
  }
  return {};
}

namespace {
// What our mapper's last frame did (--stats); VTK's mappers report nothing of the kind.
void printStats(const std::string& name, const OffscreenResult& r, int s, const LoadedVolume& vol) {
  if (r.plan[s].empty()) {
    std::printf("stats (%s): VTK's mapper, no statistics\n", name.c_str());
    return;
  }
  const core::RenderStats& st = r.stats[s];
  const double voxels = static_cast<double>(vol.info.dims[0]) * vol.info.dims[1] * vol.info.dims[2];
  std::printf("stats (%s): %.1f ms, %llu rays, samples: %s; derived data %.1f MB (%.2f bytes a voxel)\n",
              name.c_str(), r.medianFrameMs[s], static_cast<unsigned long long>(st.rays), st.describe().c_str(),
              static_cast<double>(r.derivedBytes[s]) / 1e6, voxels > 0 ? static_cast<double>(r.derivedBytes[s]) / voxels : 0.0);
}
} // namespace

int runRenderCommand(const std::vector<std::string>& args) {
  RenderArgs a;
  const std::string parseError = parseRenderArgs(args, a);
  if (!parseError.empty()) return fail(parseError);
  if (!a.session.empty()) return renderSessionCommand(a);
  OffscreenRequest& req = a.request;
  Technique& left = req.technique[0];
  Technique& right = req.technique[1];
  std::optional<TransferPreset> chosen;
  if (!a.preset.empty()) chosen = lookupPreset(a.preset);
  LoadOptions options = a.load;
  std::string input = a.input;
  if (input.empty()) {
    std::string why;
    SampleVolume s = defaultSample(why);
    if (!why.empty()) std::cerr << "voxlab: " << why << "\n";
    input = s.source;
    options.modalityHint = s.modality;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  LoadResult loaded = loadVolume(input, options);
  if (!loaded.ok) return fail(loaded.error);
  const double loadMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
  const LoadedVolume& vol = loaded.volume;
  if (left.cropping) {
    double b[6];
    vol.image->GetBounds(b);
    const double* c = left.croppingPlanes;
    for (int axis = 0; axis < 3; ++axis) {
      if (c[2 * axis + 1] < b[2 * axis] || c[2 * axis] > b[2 * axis + 1]) {
        char bounds[160];
        std::snprintf(bounds, sizeof bounds, "%g,%g,%g,%g,%g,%g", b[0], b[1], b[2], b[3], b[4], b[5]);
        return fail("--crop misses the volume along " + std::string(1, "xyz"[axis]) + ": its bounds are " + bounds);
      }
    }
  }
  const TransferPreset& tf = chosen ? *chosen : defaultPresetFor(vol.info.modality, vol.info.range[0]);
  // A named preset's technique applies where the command line does not say otherwise.
  bool rightModeGiven = a.rightModeGiven;
  if (chosen && chosen->mode && !a.leftModeGiven) left.mode = *chosen->mode;
  if (chosen && chosen->mode && !rightModeGiven) {
    right.mode = *chosen->mode;
    rightModeGiven = true;
  }
  if (chosen && chosen->stepVoxels > 0 && !a.stepGiven) {
    left.sampleDistance = chosen->stepVoxels * std::min({std::fabs(vol.info.spacing[0]), std::fabs(vol.info.spacing[1]), std::fabs(vol.info.spacing[2])});
  }
  if (chosen && chosen->interactive && !a.interactiveGiven) left.interactiveAdjust = *chosen->interactive;
  vtkNew<vtkVolumeProperty> property;
  applyPreset(tf, vol.info.range[0], vol.info.range[1], property);
  if (a.shade >= 0) property->SetShade(a.shade);
  if (a.interpolation == "nearest") property->SetInterpolationTypeToNearest();
  if (a.interpolation == "linear") property->SetInterpolationTypeToLinear();
  if (!a.cutPlane.empty()) {
    const std::vector<double>& p = a.cutPlane;
    const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double offset = p.size() == 4 ? p[3] : 0.0;
    left.cutPlane = true;
    for (int i = 0; i < 3; ++i) {
      const double centre = vol.info.origin[i] + 0.5 * (vol.info.dims[i] - 1) * vol.info.spacing[i];
      left.planeNormal[i] = p[static_cast<std::size_t>(i)] / len;
      left.planePoint[i] = centre + offset * left.planeNormal[i];
    }
  }
  if (a.slab > 0) {
    const double most = maxSlabThickness(vol.info);
    if (a.slab > most) {
      char why[128];
      std::snprintf(why, sizeof why, "--slab %g is thicker than the volume's extent (%g)", a.slab, most);
      return fail(why);
    }
    CutPlaneSettings plane; // z through the centre unless --cut-plane says otherwise
    if (!a.cutPlane.empty()) {
      plane.setNormal(a.cutPlane[0], a.cutPlane[1], a.cutPlane[2]);
      plane.offset = a.cutPlane.size() == 4 ? a.cutPlane[3] : 0.0;
    }
    left.clippingPlanes = slabPlanes(plane, SlabSettings{true, a.slab}, vol.info);
  }
  const core::RenderMode rightMode = right.mode;
  right = left; // the same technique on both sides unless --right-mode says otherwise
  right.mapperSettings.clear(); // --setting is --mapper's
  if (rightModeGiven) right.mode = rightMode;
  OffscreenResult r = renderOffscreen(vol, property, req);
  if (!r.ok) return fail(r.error);
  std::string error;
  if (!writePng(r.image, a.out, error)) return fail(error);
  std::printf("input: %s (%dx%dx%d %s), preset %s, load %.1f ms\n", input.c_str(), vol.info.dims[0],
              vol.info.dims[1], vol.info.dims[2], vol.info.scalarType.c_str(), tf.id.c_str(), loadMs);
  const std::string* names[2] = {&req.leftMapper, &req.rightMapper};
  for (int s = 0; s < (req.rightMapper.empty() ? 1 : 2); ++s) {
    std::printf("mapper %s (%s): frame %.1f ms (median of %d after a first frame of %.1f ms) at %dx%d\n",
                names[s]->c_str(), renderedMode(*names[s], req.technique[s].mode).c_str(), r.medianFrameMs[s],
                req.timedFrames, r.firstFrameMs[s], req.rightMapper.empty() ? req.width : req.width / 2,
                req.height);
    if (a.printPlan) {
      if (r.plan[s].empty()) {
        std::printf("plan (%s): VTK's mapper, no VoxLab render plan; %s\n", names[s]->c_str(), r.label[s].c_str());
      } else {
        std::printf("plan (%s):\n%s", names[s]->c_str(), r.plan[s].c_str());
      }
    }
    if (a.printStats) printStats(*names[s], r, s, vol);
  }
  std::printf("wrote %s\n", a.out.c_str());
  return 0;
}

} // namespace voxlab
