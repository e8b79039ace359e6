#pragma once
// Finds and loads mapper plugins (plugin/MapperPlugin.h) with dlopen: no Qt here, so the
// command line and the window load them the same way. A library that cannot be opened, lacks
// the entry symbol, was built for another API version or repeats an id is skipped and
// reported, never fatal; a loaded library stays loaded for the life of the process.
#include <string>
#include <vector>

#include "vtk/MapperCatalog.h"

namespace voxlab {

struct PluginSearchPath {
  std::string path;      // a folder (its *.so files, in name order) or one library
  bool mustExist = true; // false: a missing folder is not worth a message (the install's)
};

// <folder of the running binary>/../lib/voxlab/plugins (silent when missing), then every
// entry of VOXLAB_PLUGIN_PATH (colon-separated; empty entries ignored).
std::vector<PluginSearchPath> defaultPluginPaths();
std::string installPluginFolder();

// Loads what the paths hold into the registry, in order; returns what was skipped and why.
std::vector<PluginProblem> loadMapperPlugins(MapperRegistry& registry, const std::vector<PluginSearchPath>& paths);
// One library; returns why it was skipped, or an empty string.
std::string loadMapperPlugin(MapperRegistry& registry, const std::string& file);

} // namespace voxlab
