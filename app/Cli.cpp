#include "Cli.h"

#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"
#include "vtk/MapperCatalog.h"

#include <vtkNew.h>
#include <vtkTimerLog.h>
#include <vtkVolumeProperty.h>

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

} // namespace

std::string usageText() {
  return "usage:\n"
         "  voxlab [FILE|FOLDER]                  open the viewer (default: the head CT)\n"
         "      [--left MAPPER] [--right MAPPER] [--single] [--preset NAME]\n"
         "      [--screenshot OUT.png]           render once, save the window, quit\n"
         "  voxlab info FILE|FOLDER               print dimensions, spacing, range\n"
         "  voxlab render [--input FILE] --mapper NAME [--right NAME] [--preset NAME]\n"
         "      [--size WxH] [--azimuth DEG] [--elevation DEG] [--zoom F]\n"
         "      [--frames N] [--series K] --out FILE.png\n"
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
  std::string input, preset, out;
  OffscreenRequest req;
  req.leftMapper.clear();
  LoadOptions options;
  ArgReader a{args, 0, {}};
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
    else if (a.error.empty()) return fail("unknown option '" + f + "'\n" + usageText());
    if (!a.error.empty()) return fail(a.error);
  }
  if (req.leftMapper.empty()) return fail("--mapper is required (one of " + mapperIdList() + ")");
  if (out.empty()) return fail("--out FILE.png is required");
  for (const std::string& m : {req.leftMapper, req.rightMapper}) {
    if (!m.empty() && !findMapper(m)) return fail("unknown mapper '" + m + "' (one of " + mapperIdList() + ")");
  }
  if (!preset.empty() && !findPreset(preset)) {
    return fail("unknown preset '" + preset + "' (one of " + presetIdList() + ")");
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
  const TransferPreset& tf = preset.empty() ? defaultPresetFor(vol.info.modality, vol.info.range[0])
                                            : *findPreset(preset);
  vtkNew<vtkVolumeProperty> property;
  applyPreset(tf, vol.info.range[0], vol.info.range[1], property);
  OffscreenResult r = renderOffscreen(vol, property, req);
  if (!r.ok) return fail(r.error);
  std::string error;
  if (!writePng(r.image, out, error)) return fail(error);
  std::printf("input: %s (%dx%dx%d %s), preset %s, load %.1f ms\n", input.c_str(), vol.info.dims[0],
              vol.info.dims[1], vol.info.dims[2], vol.info.scalarType.c_str(), tf.id.c_str(), loadMs);
  const std::string* names[2] = {&req.leftMapper, &req.rightMapper};
  for (int s = 0; s < (req.rightMapper.empty() ? 1 : 2); ++s) {
    std::printf("mapper %s: frame %.1f ms (median of %d after a first frame of %.1f ms) at %dx%d\n",
                names[s]->c_str(), r.medianFrameMs[s], req.timedFrames, r.firstFrameMs[s],
                req.rightMapper.empty() ? req.width : req.width / 2, req.height);
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

} // namespace voxlab
