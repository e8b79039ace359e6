// `voxlab mappers`: every mapper the catalogue holds (built-in and plugins), what each can do,
// where it came from, and the plugins that were skipped with the reason: how a plugin's author
// checks that VoxLab found the library.
#include "Cli.h"
#include "CliArgs.h"

#include "vtk/MapperCatalog.h"
#include "vtk/PluginLoader.h"

#include <cstdio>
#include <iostream>

namespace voxlab {

std::string mappersUsage() {
  return "usage: voxlab mappers\n"
         "  lists every mapper (id, label, modes, cutting plane, settings, where it came from) and\n"
         "  the mapper plugins that were skipped, with the reason. Plugins load from\n"
         "  " + installPluginFolder() + "\n"
         "  and from the folders and files in VOXLAB_PLUGIN_PATH (colon-separated).\n";
}

int runMappersCommand(const std::vector<std::string>& args) {
  if (!args.empty()) return cli::fail("mappers takes no arguments, got '" + args[0] + "'\n" + mappersUsage());
  for (const MapperEntry& e : mapperCatalog()) {
    std::string modes;
    for (core::RenderMode m : e.modes) modes += (modes.empty() ? "" : ", ") + std::string(core::modeName(m));
    std::printf("%-12s %s\n", e.id.c_str(), e.label.c_str());
    std::printf("  %s\n", e.description.c_str());
    std::printf("  modes: %s; other modes render %s; cutting plane: %s\n", modes.empty() ? "none" : modes.c_str(),
                e.fallback.c_str(), e.cutPlane ? "yes" : "no");
    for (const MapperSetting& s : e.settings) {
      std::printf("  setting %s = %g (%g to %g): %s\n", s.key.c_str(), s.defaultValue, s.minValue, s.maxValue,
                  s.description.c_str());
    }
    std::printf("  from: %s\n", e.origin.c_str());
  }
  for (const PluginProblem& p : pluginProblems()) {
    std::printf("%s\n", p.message().c_str()); // main() said it on stderr too
  }
  return 0;
}

} // namespace voxlab
