#pragma once
// The volume mappers VoxLab can put on either side of the view. The viewport, the command line
// and the tests only ever go through this list. Every entry comes from the plugin interface
// (plugin/MapperPlugin.h): VoxLab's ray caster and VTK's mappers first (BuiltinMappers.cpp),
// then the plugins found in the install's plugin folder and in VOXLAB_PLUGIN_PATH
// (PluginLoader.h). A plugin that cannot be loaded is left out and named in pluginProblems().
#include <deque>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>
#include <vtkVolumeMapper.h>

#include "core/RenderParams.h"
#include "plugin/MapperPlugin.h"

class vtkImageData;

namespace voxlab {

struct Technique;

struct MapperSetting {
  std::string key, label, description;
  double defaultValue = 0, minValue = 0, maxValue = 0;
};

struct MapperEntry {
  std::string id;          // command-line name, e.g. "fixedpoint"
  std::string label;       // menu text
  std::string description; // one line for --help and tooltips
  // What it can do: the modes it renders (others render `fallback`) and whether it honours the
  // cutting plane with a mode per side of it.
  std::vector<core::RenderMode> modes;
  std::string fallback = "composite";
  bool cutPlane = false;
  std::vector<MapperSetting> settings;
  std::string origin; // "built-in", or the plugin's file
  const voxlab_mapper_v1* plugin = nullptr;

  bool supports(core::RenderMode mode) const;
  // A new mapper (null when the plugin's factory fails), configured for the default technique.
  vtkSmartPointer<vtkVolumeMapper> create() const;
  // Gives the mapper what it understands of the technique; false when it renders `fallback`
  // instead of the technique's mode.
  bool configure(vtkVolumeMapper* mapper, const Technique& technique, vtkImageData* input) const;
  // False for an unknown key or a value out of the setting's range.
  bool setSetting(vtkVolumeMapper* mapper, const std::string& key, double value) const;
};

// A list of mappers; the catalogue is one, tests build their own.
class MapperRegistry {
public:
  // Checks the description (API version, id, factory, unique id) and adds it; returns why not,
  // or an empty string.
  std::string add(const voxlab_mapper_v1* description, const std::string& origin);
  const std::deque<MapperEntry>& entries() const { return entries_; }
  const MapperEntry* find(const std::string& id) const;

private:
  std::deque<MapperEntry> entries_; // stable addresses: findMapper hands out pointers
};

// A plugin that was found and skipped: its file and why ("no symbol voxlab_mapper_plugin_v1").
struct PluginProblem {
  std::string file;
  std::string reason;
  std::string message() const; // "mapper plugin FILE skipped: REASON"
};

const std::deque<MapperEntry>& mapperCatalog();
const MapperEntry* findMapper(const std::string& id);
std::string mapperIdList(); // "gpu, fixedpoint, smart" for messages
// The plugins the catalogue skipped, in the order it met them (loaded on first use).
const std::vector<PluginProblem>& pluginProblems();

// The pair the window opens with before anything is remembered, and that `voxlab render`
// renders without --mapper: side 0 (left) our ray caster, side 1 (right) VTK's CPU reference.
const MapperEntry& defaultMapper(int side);

} // namespace voxlab
