#include "Cli.h"

#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "SceneSetup.h"
#include "Session.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "vtk/MapperCatalog.h"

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

struct ArgReader {
  const std::vector<std::string>& args;
  std::size_t i = 0;
  std::string error;

  bool done() const { return i >= args.size(); }
  std::optional<std::string> value(const std::string& flag) {
    if (i + 1 >= args.size()) {
      error = flag + " needs a value";
      return std::nullopt;
    }
    return args[++i];
  }
  bool number(const std::string& flag, double& out) {
    auto v = value(flag);
    if (!v) {
      return false;
    }
    try {
      std::size_t used = 0;
      out = std::stod(*v, &used);
      if (used != v->size()) {
        throw std::invalid_argument("trailing");
      }
      return true;
    } catch (...) {
      error = flag + " needs a number, got '" + *v + "'";
      return false;
    }
  }
};

bool parseNumbers(const std::string& s, std::vector<double>& out) {
  out.clear();
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto comma = s.find(',', start);
    const std::string part = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      std::size_t used = 0;
      out.push_back(std::stod(part, &used));
      if (used != part.size()) return false;
    } catch (...) {
      return false;
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return true;
}

bool parseSize(const std::string& s, int& w, int& h) {
  const auto x = s.find_first_of("xX");
  if (x == std::string::npos) {
    return false;
  }
  try {
    w = std::stoi(s.substr(0, x));
    h = std::stoi(s.substr(x + 1));
  } catch (...) {
    return false;
  }
  return w > 0 && h > 0;
}

int fail(const std::string& message) {
  std::cerr << "voxlab: " << message << "\n";
  return 2;
}

// `render --session FILE --out PNG [--size WxH]`: everything else comes from the session.
int renderSessionCommand(const std::vector<std::string>& args) {
  std::string sessionPath, out;
  int width = 800, height = 600;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    if (i + 1 >= args.size()) return fail(f + " needs a value (with --session only --out and --size apply)");
    const std::string& v = args[++i];
    if (f == "--session") sessionPath = v;
    else if (f == "--out") out = v;
    else if (f == "--size") {
      if (!parseSize(v, width, height)) return fail("--size needs WxH, got '" + v + "'");
    } else return fail("with --session only --out and --size apply, not '" + f + "'");
  }
  if (out.empty()) return fail("--out FILE.png is required");
  Session session;
  QString error;
  if (!loadSession(QString::fromStdString(sessionPath), session, error)) return fail(error.toStdString());
  LoadOptions options;
  options.modalityHint = session.modality;
  options.dicomSeries = session.dicomSeries;
  LoadResult loaded = loadVolume(session.source, options);
  if (!loaded.ok) return fail("the session's volume: " + loaded.error);
  OffscreenResult r = renderSession(session, loaded.volume, width, height);
  if (!r.ok) return fail(r.error);
  std::string writeError;
  if (!writePng(r.image, out, writeError)) return fail(writeError);
  std::printf("session %s: %s, left %s (%s) %.1f ms", sessionPath.c_str(), session.source.c_str(),
              session.sides[0].mapper.c_str(), core::modeName(session.sides[0].mode), r.firstFrameMs[0]);
  if (session.sideBySide) {
    std::printf(", right %s (%s) %.1f ms", session.sides[1].mapper.c_str(), core::modeName(session.sides[1].mode),
                r.firstFrameMs[1]);
  }
  std::printf("\nwrote %s\n", out.c_str());
  return 0;
}

} // namespace

std::string usageText() {
  return "usage:\n"
         "  voxlab [FILE|FOLDER]                  open the viewer (default: the head CT)\n"
         "      [--left MAPPER] [--right MAPPER] [--left-mode MODE] [--right-mode MODE]\n"
         "      [--single] [--preset NAME]\n"
         "      [--screenshot OUT.png]           render once, save the window, quit\n"
         "  voxlab info FILE|FOLDER               print dimensions, spacing, range\n"
         "  voxlab render --session FILE.json --out FILE.png [--size WxH]\n"
         "      renders a saved session (File > Save Session) as the window showed it\n"
         "  voxlab render [--input FILE] --mapper NAME [--right NAME] [--preset NAME]\n"
         "      [--size WxH] [--azimuth DEG] [--elevation DEG] [--zoom F]\n"
         "      [--frames N] [--series K] --out FILE.png\n"
         "      [--mode MODE] [--right-mode MODE] [--iso V] [--shade|--no-shade]\n"
         "      [--interpolation nearest|linear] [--step S] [--no-interactive]\n"
         "      [--cut-plane NX,NY,NZ[,OFFSET]] [--back-mode MODE] [--print-plan]\n"
         "MODE: slicer, mip, minip, composite, iso, levoy (all for --mapper voxlab; VTK's\n"
         "mappers take mip, minip and composite). The cut plane passes through the volume\n"
         "centre, moved OFFSET world units along its normal; the normal's side keeps --mode.\n"
         "FILE may also be generated:FIELD[:N] with FIELD one of marschner-lobb, ramp, sphere.\n"
         "mappers: " + mapperIdList() + "\n" +
         "presets: " + presetIdList() + "\n";
}

int runInfoCommand(const std::vector<std::string>& args) {
  if (args.size() != 1) {
    return fail("info takes exactly one FILE or FOLDER\n" + usageText());
  }
  const double start = vtkTimerLog::GetUniversalTime();
  LoadResult r = loadVolume(args[0]);
  if (!r.ok) {
    return fail(r.error);
  }
  std::cout << formatInfo(r.volume.info, args[0]);
  std::printf("load time:   %.1f ms\n", 1000.0 * (vtkTimerLog::GetUniversalTime() - start));
  return 0;
}

int runRenderCommand(const std::vector<std::string>& args) {
  if (std::find(args.begin(), args.end(), "--session") != args.end()) return renderSessionCommand(args);
  std::string input, preset, out, interpolation;
  OffscreenRequest req;
  req.leftMapper.clear();
  LoadOptions options;
  bool printPlan = false, rightModeGiven = false, leftModeGiven = false, stepGiven = false, interactiveGiven = false;
  int shadeOverride = -1; // -1: as the preset says
  std::vector<double> cutPlane;
  Technique& left = req.technique[0];
  Technique& right = req.technique[1];
  ArgReader a{args, 0, {}};
  auto mode = [&](const std::string& flag, core::RenderMode& m) {
    auto v = a.value(flag);
    if (v && !core::parseMode(*v, m)) {
      a.error = flag + " must be one of slicer, mip, minip, composite, iso, levoy; got '" + *v + "'";
    }
  };
  for (; !a.done(); ++a.i) {
    const std::string& f = args[a.i];
    std::optional<std::string> v;
    double n = 0;
    if (f == "--input" && (v = a.value(f))) input = *v;
    else if (f == "--mapper" && (v = a.value(f))) req.leftMapper = *v;
    else if (f == "--right" && (v = a.value(f))) req.rightMapper = *v;
    else if (f == "--preset" && (v = a.value(f))) preset = *v;
    else if (f == "--out" && (v = a.value(f))) out = *v;
    else if (f == "--size" && (v = a.value(f))) {
      if (!parseSize(*v, req.width, req.height)) return fail("--size needs WxH, got '" + *v + "'");
    } else if (f == "--azimuth" && a.number(f, n)) req.move.azimuth = n;
    else if (f == "--elevation" && a.number(f, n)) req.move.elevation = n;
    else if (f == "--zoom" && a.number(f, n)) {
      if (n <= 0) return fail("--zoom must be positive");
      req.move.zoom = n;
    } else if (f == "--frames" && a.number(f, n)) req.timedFrames = static_cast<int>(n);
    else if (f == "--series" && a.number(f, n)) options.dicomSeries = static_cast<int>(n);
    else if (f == "--no-labels") req.labels = false;
    else if (f == "--mode") { mode(f, left.mode); leftModeGiven = true; }
    else if (f == "--right-mode") { mode(f, right.mode); rightModeGiven = true; }
    else if (f == "--back-mode") mode(f, left.backMode);
    else if (f == "--iso" && a.number(f, n)) left.front.isoValue = left.back.isoValue = static_cast<float>(n);
    else if (f == "--step" && a.number(f, n)) {
      if (n <= 0) return fail("--step must be positive");
      left.sampleDistance = n;
      stepGiven = true;
    } else if (f == "--shade") shadeOverride = 1;
    else if (f == "--no-shade") shadeOverride = 0;
    else if (f == "--no-interactive") { left.interactiveAdjust = false; interactiveGiven = true; }
    else if (f == "--print-plan") printPlan = true;
    else if (f == "--interpolation" && (v = a.value(f))) {
      if (*v != "nearest" && *v != "linear") return fail("--interpolation must be nearest or linear");
      interpolation = *v;
    } else if (f == "--cut-plane" && (v = a.value(f))) {
      if (!parseNumbers(*v, cutPlane) || (cutPlane.size() != 3 && cutPlane.size() != 4) ||
          (cutPlane[0] == 0 && cutPlane[1] == 0 && cutPlane[2] == 0)) {
        return fail("--cut-plane needs NX,NY,NZ[,OFFSET] with a non-zero normal, got '" + *v + "'");
      }
    } else if (a.error.empty()) return fail("unknown option '" + f + "'\n" + usageText());
    if (!a.error.empty()) return fail(a.error);
  }
  if (req.leftMapper.empty()) return fail("--mapper is required (one of " + mapperIdList() + ")");
  if (out.empty()) return fail("--out FILE.png is required");
  for (const std::string& m : {req.leftMapper, req.rightMapper}) {
    if (!m.empty() && !findMapper(m)) return fail("unknown mapper '" + m + "' (one of " + mapperIdList() + ")");
  }
  std::optional<TransferPreset> chosen;
  if (!preset.empty() && !(chosen = lookupPreset(preset))) {
    return fail("unknown preset '" + preset + "' (one of " + presetIdList() + " or a user preset)");
  }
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
  const TransferPreset& tf = chosen ? *chosen : defaultPresetFor(vol.info.modality, vol.info.range[0]);
  // A named preset's technique applies where the command line does not say otherwise.
  if (chosen && chosen->mode && !leftModeGiven) left.mode = *chosen->mode;
  if (chosen && chosen->mode && !rightModeGiven) {
    right.mode = *chosen->mode;
    rightModeGiven = true;
  }
  if (chosen && chosen->stepVoxels > 0 && !stepGiven) {
    left.sampleDistance = chosen->stepVoxels * std::min({std::fabs(vol.info.spacing[0]), std::fabs(vol.info.spacing[1]), std::fabs(vol.info.spacing[2])});
  }
  if (chosen && chosen->interactive && !interactiveGiven) left.interactiveAdjust = *chosen->interactive;
  vtkNew<vtkVolumeProperty> property;
  applyPreset(tf, vol.info.range[0], vol.info.range[1], property);
  if (shadeOverride >= 0) property->SetShade(shadeOverride);
  if (interpolation == "nearest") property->SetInterpolationTypeToNearest();
  if (interpolation == "linear") property->SetInterpolationTypeToLinear();
  if (!cutPlane.empty()) {
    const double len = std::sqrt(cutPlane[0] * cutPlane[0] + cutPlane[1] * cutPlane[1] + cutPlane[2] * cutPlane[2]);
    const double offset = cutPlane.size() == 4 ? cutPlane[3] : 0.0;
    left.cutPlane = true;
    for (int i = 0; i < 3; ++i) {
      const double centre = vol.info.origin[i] + 0.5 * (vol.info.dims[i] - 1) * vol.info.spacing[i];
      left.planeNormal[i] = cutPlane[static_cast<std::size_t>(i)] / len;
      left.planePoint[i] = centre + offset * left.planeNormal[i];
    }
  }
  const core::RenderMode rightMode = right.mode;
  right = left; // the same technique on both sides unless --right-mode says otherwise
  if (rightModeGiven) right.mode = rightMode;
  OffscreenResult r = renderOffscreen(vol, property, req);
  if (!r.ok) return fail(r.error);
  std::string error;
  if (!writePng(r.image, out, error)) return fail(error);
  std::printf("input: %s (%dx%dx%d %s), preset %s, load %.1f ms\n", input.c_str(), vol.info.dims[0],
              vol.info.dims[1], vol.info.dims[2], vol.info.scalarType.c_str(), tf.id.c_str(), loadMs);
  const std::string* names[2] = {&req.leftMapper, &req.rightMapper};
  for (int s = 0; s < (req.rightMapper.empty() ? 1 : 2); ++s) {
    std::printf("mapper %s (%s): frame %.1f ms (median of %d after a first frame of %.1f ms) at %dx%d\n",
                names[s]->c_str(), core::modeName(req.technique[s].mode), r.medianFrameMs[s],
                req.timedFrames, r.firstFrameMs[s], req.rightMapper.empty() ? req.width : req.width / 2,
                req.height);
    if (printPlan) {
      std::printf("plan (%s):\n%s", names[s]->c_str(),
                  r.plan[s].empty() ? "  (VTK's mapper: no VoxLab render plan)\n" : r.plan[s].c_str());
    }
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

} // namespace voxlab
