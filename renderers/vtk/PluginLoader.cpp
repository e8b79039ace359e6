#include "vtk/PluginLoader.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace voxlab {
namespace fs = std::filesystem;

namespace {
constexpr const char kPluginPathVariable[] = "VOXLAB_PLUGIN_PATH";
constexpr const char kPluginSuffix[] = ".so";
} // namespace

std::string installPluginFolder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path() / ".." / "lib" / "voxlab" / "plugins").lexically_normal().string();
}

std::vector<PluginSearchPath> defaultPluginPaths() {
  std::vector<PluginSearchPath> paths;
  const std::string installed = installPluginFolder();
  if (!installed.empty()) paths.push_back({installed, false});
  if (const char* env = std::getenv(kPluginPathVariable)) {
    const std::string list = env;
    std::size_t begin = 0;
    while (begin <= list.size()) {
      const std::size_t end = std::min(list.find(':', begin), list.size());
      if (end > begin) paths.push_back({list.substr(begin, end - begin), true});
      begin = end + 1;
    }
  }
  return paths;
}

std::string loadMapperPlugin(MapperRegistry& registry, const std::string& file) {
  dlerror();
  // RTLD_NOW: a missing dependency or symbol fails here, with dlerror's message, rather than
  // in the middle of a frame; RTLD_LOCAL: one plugin's symbols never resolve another's.
  // A name without a slash would send dlopen searching the library path instead of this file.
  const std::string path = file.find('/') == std::string::npos ? "./" + file : file;
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    return std::string("cannot load it as a shared library (") + (why ? why : "unknown error") + ")";
  }
  dlerror();
  void* symbol = dlsym(handle, VOXLAB_MAPPER_PLUGIN_ENTRY);
  if (!symbol) {
    dlclose(handle);
    return "it has no function " + std::string(VOXLAB_MAPPER_PLUGIN_ENTRY) + " (not a VoxLab mapper plugin)";
  }
  auto entry = reinterpret_cast<voxlab_mapper_plugin_entry_v1>(symbol);
  const std::string why = registry.add(entry(), file);
  if (!why.empty()) {
    dlclose(handle);
  }
  // else: never closed; its mappers and their vtables live in it
  return why;
}

std::vector<PluginProblem> loadMapperPlugins(MapperRegistry& registry, const std::vector<PluginSearchPath>& paths) {
  std::vector<PluginProblem> problems;
  for (const PluginSearchPath& p : paths) {
    std::error_code ec;
    const fs::file_status st = fs::status(p.path, ec);
    if (ec || !fs::exists(st)) {
      if (p.mustExist) problems.push_back({p.path, std::string("it does not exist (from ") + kPluginPathVariable + ")"});
      continue;
    }
    std::vector<std::string> files;
    if (fs::is_directory(st)) {
      for (fs::directory_iterator it(p.path, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path& f = it->path();
        if (f.extension() == kPluginSuffix && !fs::is_directory(f)) files.push_back(f.string());
      }
      if (ec) problems.push_back({p.path, "cannot list the folder (" + ec.message() + ")"});
      std::sort(files.begin(), files.end());
    } else {
      files.push_back(p.path);
    }
    for (const std::string& f : files) {
      const std::string why = loadMapperPlugin(registry, f);
      if (!why.empty()) problems.push_back({f, why});
    }
  }
  return problems;
}

} // namespace voxlab
