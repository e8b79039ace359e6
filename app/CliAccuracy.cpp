// `voxlab bench accuracy`'s usage and arguments (Cli.h); the command is AccuracyBench.cpp.
#include "AccuracyScenes.h"
#include "Cli.h"
#include "CliArgs.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace voxlab {

std::string accuracyUsage() {
  return "usage: voxlab bench accuracy [--input SRC]... [--modes composite,iso,mip,levoy,composite-cut] [--size WxH]\n"
         "       [--frames N] [--ref-supersample S] [--ref-step-scale F] [--no-shade] [--quick]\n"
         "       [--out DIR]\n"
         "Defaults: generated:marschner-lobb:64 (exact analytic reference), the default head CT and\n"
         "the MRI " + defaultMriPath() + " (mricron-data) where installed,\n"
         "modes composite, iso (shaded) and mip (and levoy on Marschner-Lobb, ours only: VTK has no\n"
         "Levoy weighting), and on the head CT composite-cut (composite behind a\n"
         "cutting plane through the centre), 256x256, 3 timed frames, reference 2x2 rays per pixel\n"
         "at a quarter of a quarter-voxel step, output in ./accuracy-results; the new scenes (MIP of\n"
         "the CT and the MRI, the cut plane, the MRI's composite and iso) take fewer variants and 1\n"
         "reference ray per pixel (docs/accuracy.md). --input or --modes alone: the default inputs or\n"
         "modes with the ones given. --quick: fewer variants, 128x128 and 1 reference ray per pixel\n"
         "unless --size or --ref-supersample say otherwise; without --input and --modes only\n"
         "Marschner-Lobb composite, the CT's cut plane and the MRI's MIP, with the fewest variants.\n";
}

namespace {

// --modes composite,iso,mip,composite-cut: the accuracy study's modes, in the order given.
std::string parseAccuracyModes(const std::string& list, std::vector<std::string>& modes) {
  modes.clear();
  std::stringstream ss(list);
  for (std::string m; std::getline(ss, m, ',');) {
    if (m != "composite" && m != "iso" && m != "mip" && m != "levoy" && m != "composite-cut")
      return "--modes takes composite, iso, mip, levoy and composite-cut, got '" + m + "'";
    modes.push_back(m);
  }
  return {};
}

} // namespace

std::string parseAccuracyArgs(const std::vector<std::string>& args, AccuracyArgs& out) {
  StudyOptions& s = out.study;
  std::vector<std::string> given; // the flags read, for --quick's defaults
  cli::ArgReader a{args, 0, {}};
  for (; !a.done(); ++a.i) {
    const std::string f = a.flag();
    std::optional<std::string> v;
    std::string error;
    double n = 0;
    // The numbers are clamped into range, as the study has always taken them.
    const auto clamped = [&](double lo, double hi) {
      if (std::isfinite(n)) return std::clamp(n, lo, hi);
      error = f + " needs a finite number, got '" + args[a.i] + "'";
      return lo;
    };
    if (f == "--quick") s.quick = true;
    else if (f == "--no-shade") out.shade = false;
    else if (f == "--input" && (v = a.value(f))) out.inputs.push_back(*v);
    else if (f == "--modes" && (v = a.value(f))) error = parseAccuracyModes(*v, out.modes);
    else if (f == "--size" && (v = a.value(f))) {
      if (!cli::parseSize(*v, s.width, s.height) || s.width < 16 || s.height < 16) error = "--size needs WxH of at least 16x16";
    } else if (f == "--frames" && a.number(f, n)) s.frames = static_cast<int>(clamped(1, 1e6));
    else if (f == "--ref-supersample" && a.number(f, n)) s.refSupersample = static_cast<int>(clamped(1, 8));
    else if (f == "--ref-step-scale" && a.number(f, n)) s.refStepScale = clamped(1e-3, 1.0);
    else if (f == "--out" && (v = a.value(f))) out.out = *v;
    else if (a.error.empty()) error = "unknown option '" + f + "'";
    if (!a.error.empty()) return a.error;
    if (!error.empty()) return error;
    given.push_back(f);
  }
  // --quick stays under a minute on a 2-core machine: a quarter of the pixels and one reference
  // ray per pixel, unless the size or the reference is given.
  auto has = [&](const char* flag) { return std::find(given.begin(), given.end(), flag) != given.end(); };
  if (s.quick) {
    if (!has("--size")) s.width = s.height = kQuickAccuracySize;
    if (!has("--ref-supersample")) s.refSupersample = 1;
  }
  return {};
}

} // namespace voxlab
