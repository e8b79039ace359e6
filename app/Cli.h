#pragma once
// The command line: the subcommands (`info`, `render`, `bench accuracy`), their usage, and the
// viewer's options. Arguments are parsed and validated here, before any display or Qt
// application exists, so the viewer and `render` reject the same bad values with the same
// messages and every subcommand answers --help. Exit codes: 0 done, 1 failed, 2 bad arguments.
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "AccuracyStudy.h"
#include "OffscreenRender.h"
#include "VolumeLoader.h"
#include "core/RenderParams.h"

namespace voxlab {

struct Subcommand {
  std::string name;                                        // the words after `voxlab`: "bench accuracy"
  std::string summary;                                     // its line in `voxlab --help`
  std::function<std::string()> usage;                      // what `voxlab NAME --help` prints
  std::function<int(const std::vector<std::string>&)> run; // gets the arguments after the name
  bool needsDisplay = false; // renders through VTK's X window: main re-executes under Xvfb without one
  bool needsGui = false;     // paints with QPainter: main makes a QGuiApplication (offscreen)
};

// Every subcommand, in the order `voxlab --help` lists them. A new one is one entry here.
const std::vector<Subcommand>& subcommands();

// The viewer's options (`voxlab [FILE] --left gpu ...`), validated.
struct ViewerArgs {
  std::string source; // empty: the default volume
  std::string leftMapper, rightMapper, leftMode, rightMode; // empty: as last time
  std::string preset;
  std::string screenshot;
  bool single = false;
};

// What main() does first: picks the subcommand (null: the viewer, whose options it parses into
// `viewer`), and answers --help / -h (anywhere after a subcommand's name), --version, a bench
// group without its member and bad viewer options by printing and setting `exitCode`.
struct Dispatch {
  const Subcommand* command = nullptr;
  std::vector<std::string> args; // after the subcommand's name
  ViewerArgs viewer;
  std::optional<int> exitCode;   // set: exit now with it
};
Dispatch dispatchCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// The checks `render` and the viewer share: "" when valid, else the message, e.g.
// "--left: unknown mapper 'nope' (one of voxlab, gpu, fixedpoint, smart)" or
// "--left-mode must be one of slicer, mip, minip, composite, iso, levoy; got 'x'".
std::string checkMapper(const std::string& flag, const std::string& id);

// `voxlab mappers` (CliMappers.cpp).
std::string mappersUsage();
int runMappersCommand(const std::vector<std::string>& args);
std::string checkMode(const std::string& flag, const std::string& name, core::RenderMode* mode = nullptr);
std::string checkPreset(const std::string& flag, const std::string& id);

// `render`'s arguments. Without --mapper it renders the window's default pair (defaultMapper(0)
// and (1), composite, side by side); --mapper alone renders one view.
struct RenderArgs {
  std::string session; // --session FILE: everything but --out and --size comes from the file
  std::string input;   // empty: the default sample
  std::string preset, out, interpolation;
  OffscreenRequest request; // mappers, size, camera move, frames, labels, both techniques
  LoadOptions load;
  bool printStats = false;
  bool printPlan = false, leftModeGiven = false, rightModeGiven = false, stepGiven = false,
       interactiveGiven = false;
  int shade = -1; // -1: as the preset says
  std::vector<double> cutPlane;
  double slab = 0; // --slab: thickness around the cut plane; 0: none
};
// "" when the arguments are valid, else the message.
std::string parseRenderArgs(const std::vector<std::string>& args, RenderArgs& out);

// `bench accuracy`'s arguments (runAccuracyBench in AccuracyBench.cpp runs them).
struct AccuracyArgs {
  // Both empty: the default scenes (AccuracyScenes.h); one empty: the default inputs, or the
  // default modes, for every one of the other.
  std::vector<std::string> inputs;
  std::vector<std::string> modes;
  StudyOptions study; // --size, --frames, --ref-supersample, --ref-step-scale, --quick
  bool shade = true;  // shaded composite and iso, so the gradient knobs matter
  std::string out = "accuracy-results";
};
// --quick's image size (square) unless --size is given; it also takes 1 reference ray per pixel
// unless --ref-supersample is given.
constexpr int kQuickAccuracySize = 128;
// "" when the arguments are valid, else the message.
std::string parseAccuracyArgs(const std::vector<std::string>& args, AccuracyArgs& out);

int runInfoCommand(const std::vector<std::string>& args);
int runRenderCommand(const std::vector<std::string>& args);
std::string usageText();  // `voxlab --help`: the viewer, every subcommand, mappers and presets
std::string viewerUsage();
std::string infoUsage();
std::string renderUsage();
std::string accuracyUsage();

} // namespace voxlab
