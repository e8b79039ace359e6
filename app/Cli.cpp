#include "Cli.h"

#include "AccuracyStudy.h"
#include "CliArgs.h"
#include "SpeedBench.h"
#include "TransferPreset.h"
#include "Version.h"
#include "VolumeInfo.h"
#include "vtk/MapperCatalog.h"

#include <vtkTimerLog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace voxlab {

namespace cli {

bool ArgReader::number(const std::string& flag, double& out) {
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

} // namespace cli

namespace {

std::string modeNameList() {
  std::string s;
  for (core::RenderMode m : {core::RenderMode::Slicer, core::RenderMode::Mip, core::RenderMode::MinIp,
                             core::RenderMode::Composite, core::RenderMode::Isosurface, core::RenderMode::Levoy}) {
    s += (s.empty() ? "" : ", ") + std::string(core::modeName(m));
  }
  return s;
}

bool isHelp(const std::string& a) { return a == "--help" || a == "-h"; }

// Subcommands whose name is "GROUP MEMBER", e.g. the benches of `voxlab bench`.
std::vector<const Subcommand*> groupMembers(const std::string& group) {
  std::vector<const Subcommand*> members;
  for (const Subcommand& c : subcommands()) {
    if (c.name.rfind(group + " ", 0) == 0) members.push_back(&c);
  }
  return members;
}

std::string groupUsage(const std::string& group) {
  std::string s = "usage: voxlab " + group + " NAME [OPTIONS]   (voxlab " + group + " NAME --help for its options)\n";
  for (const Subcommand* c : groupMembers(group)) {
    s += "  " + c->name.substr(group.size() + 1) + "   " + c->summary + "\n";
  }
  return s;
}

std::string parseViewerArgs(const std::vector<std::string>& args, ViewerArgs& v) {
  cli::ArgReader a{args, 0, {}};
  for (; !a.done(); ++a.i) {
    const std::string f = a.flag();
    std::optional<std::string> value;
    std::string error;
    if (f == "--single") v.single = true;
    else if (f == "--left" && (value = a.value(f))) error = checkMapper(f, v.leftMapper = *value);
    else if (f == "--right" && (value = a.value(f))) error = checkMapper(f, v.rightMapper = *value);
    else if (f == "--left-mode" && (value = a.value(f))) error = checkMode(f, v.leftMode = *value);
    else if (f == "--right-mode" && (value = a.value(f))) error = checkMode(f, v.rightMode = *value);
    else if (f == "--preset" && (value = a.value(f))) error = checkPreset(f, v.preset = *value);
    else if (f == "--screenshot" && (value = a.value(f))) v.screenshot = *value;
    else if (a.error.empty() && f.rfind("--", 0) == 0) error = "unknown option '" + f + "'";
    else if (a.error.empty()) {
      if (!v.source.empty()) error = "one FILE or FOLDER at a time, got '" + v.source + "' and '" + f + "'";
      v.source = f;
    }
    if (!a.error.empty()) return a.error;
    if (!error.empty()) return error;
  }
  return {};
}

} // namespace

std::string checkMapper(const std::string& flag, const std::string& id) {
  return findMapper(id) ? std::string() : flag + ": unknown mapper '" + id + "' (one of " + mapperIdList() + ")";
}

std::string checkMode(const std::string& flag, const std::string& name, core::RenderMode* mode) {
  core::RenderMode m{};
  if (!core::parseMode(name, m)) return flag + " must be one of " + modeNameList() + "; got '" + name + "'";
  if (mode) *mode = m;
  return {};
}

std::string checkPreset(const std::string& flag, const std::string& id) {
  return lookupPreset(id) ? std::string()
                          : flag + ": unknown preset '" + id + "' (one of " + presetIdList() + " or a user preset)";
}

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> list = {
      {"info", "print a volume's dimensions, spacing, origin, type and range", infoUsage, runInfoCommand},
      {"render", "render one frame offscreen (the window's default pair, or chosen mappers) to PNG", renderUsage,
       runRenderCommand, true},
      {"mappers", "list the mappers (built-in and plugins) and the plugins that were skipped", mappersUsage,
       runMappersCommand},
      {"bench accuracy", "the error-against-time study of every mapper and knob (CSV, JSON, plots)", accuracyUsage,
       runAccuracyBench, true, true},
      {"bench speed", "ours against VTK's mappers on every scene x mode, interleaved, at equal step (Markdown, JSON)",
       speedUsage, runSpeedBench, true},
  };
  return list;
}

Dispatch dispatchCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Dispatch d;
  if (!args.empty() && (isHelp(args[0]) || args[0] == "help")) {
    out << usageText();
    d.exitCode = 0;
    return d;
  }
  if (!args.empty() && args[0] == "--version") {
    out << "voxlab " << VOXLAB_VERSION << "\n";
    d.exitCode = 0;
    return d;
  }
  // The longest name that the arguments start with: "bench accuracy" rather than a group "bench".
  std::size_t words = 0;
  for (const Subcommand& c : subcommands()) {
    std::vector<std::string> name;
    for (std::size_t start = 0, space; start <= c.name.size(); start = space + 1) {
      space = c.name.find(' ', start);
      name.push_back(c.name.substr(start, space == std::string::npos ? std::string::npos : space - start));
      if (space == std::string::npos) break;
    }
    if (name.size() > words && name.size() <= args.size() && std::equal(name.begin(), name.end(), args.begin())) {
      d.command = &c;
      words = name.size();
    }
  }
  if (d.command) {
    d.args.assign(args.begin() + static_cast<std::ptrdiff_t>(words), args.end());
    if (std::any_of(d.args.begin(), d.args.end(), isHelp)) {
      out << d.command->usage();
      d.exitCode = 0;
    }
    return d;
  }
  if (!args.empty() && !groupMembers(args[0]).empty()) {
    const bool help = args.size() > 1 && isHelp(args[1]);
    (help ? out : err) << (help ? "" : "voxlab " + args[0] + ": " +
                                           (args.size() > 1 ? "no " + args[0] + " named '" + args[1] + "'" : "name one") + "\n")
                       << groupUsage(args[0]);
    d.exitCode = help ? 0 : 2;
    return d;
  }
  d.args = args;
  if (std::any_of(args.begin(), args.end(), isHelp)) {
    out << usageText();
    d.exitCode = 0;
    return d;
  }
  const std::string error = parseViewerArgs(args, d.viewer);
  if (!error.empty()) {
    err << "voxlab: " << error << "\n(voxlab --help lists the options)\n";
    d.exitCode = 2;
  }
  return d;
}

std::string viewerUsage() {
  return "usage: voxlab [FILE|FOLDER] [OPTIONS]    open the viewer (default: the head CT)\n"
         "  --left MAPPER, --right MAPPER           each side's mapper (default: as last time, first\n"
         "                                          " + defaultMapper(0).id + " beside " + defaultMapper(1).id + ")\n"
         "  --left-mode MODE, --right-mode MODE     each side's mode (default: as last time, first composite)\n"
         "  --single                                one view instead of two side by side\n"
         "  --preset NAME                           the transfer-function preset (default: suited to the data)\n"
         "  --screenshot OUT.png                    render once, save the window, quit\n";
}

std::string infoUsage() {
  return "usage: voxlab info FILE|FOLDER\n"
         "  prints dimensions, spacing, origin, scalar type, value range and the load time.\n"
         "FILE may also be generated:FIELD[:N] with FIELD one of marschner-lobb, ramp, sphere.\n";
}

std::string usageText() {
  std::string s = viewerUsage() + "\ncommands (voxlab COMMAND --help for one command's options):\n";
  for (const Subcommand& c : subcommands()) {
    s += "  voxlab " + c.name + std::string(c.name.size() < 16 ? 16 - c.name.size() : 1, ' ') + c.summary + "\n";
  }
  for (const Subcommand& c : subcommands()) {
    s += "\n" + c.usage();
  }
  s += "\nMODE: " + modeNameList() + "\nmappers: " + mapperIdList() + "\npresets: " + presetIdList() + "\n";
  return s;
}

int runInfoCommand(const std::vector<std::string>& args) {
  if (args.size() != 1) {
    return cli::fail("info takes exactly one FILE or FOLDER\n" + infoUsage());
  }
  const double start = vtkTimerLog::GetUniversalTime();
  LoadResult r = loadVolume(args[0]);
  if (!r.ok) {
    return cli::fail(r.error);
  }
  std::cout << formatInfo(r.volume.info, args[0]);
  std::printf("load time:   %.1f ms\n", 1000.0 * (vtkTimerLog::GetUniversalTime() - start));
  return 0;
}

} // namespace voxlab
