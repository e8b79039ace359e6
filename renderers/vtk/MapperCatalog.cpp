#include "vtk/MapperCatalog.h"

#include <algorithm>
#include <cmath>

#include <vtkImageData.h>

#include "vtk/BuiltinMappers.h"
#include "vtk/PluginLoader.h"
#include "vtk/Technique.h"

namespace voxlab {
namespace {

// The interface's mode numbers are core::RenderMode's, so that converting is a cast.
static_assert(static_cast<int>(core::RenderMode::Slicer) == VOXLAB_MODE_SLICER);
static_assert(static_cast<int>(core::RenderMode::Mip) == VOXLAB_MODE_MIP);
static_assert(static_cast<int>(core::RenderMode::MinIp) == VOXLAB_MODE_MINIP);
static_assert(static_cast<int>(core::RenderMode::Composite) == VOXLAB_MODE_COMPOSITE);
static_assert(static_cast<int>(core::RenderMode::Isosurface) == VOXLAB_MODE_ISOSURFACE);
static_assert(static_cast<int>(core::RenderMode::Levoy) == VOXLAB_MODE_LEVOY);

voxlab_technique_v1 toPlugin(const Technique& t, vtkImageData* input) {
  voxlab_technique_v1 c{};
  c.mode = static_cast<int>(t.mode);
  c.sample_distance = effectiveSampleDistance(t, input);
  c.interactive_adjust = t.interactiveAdjust ? 1 : 0;
  c.interactive_step_factor = std::max(1.0, t.interactiveStepFactor);
  c.threads = t.threads;
  c.cut_plane = t.cutPlane ? 1 : 0;
  for (int a = 0; a < 3; ++a) {
    c.plane_point[a] = t.planePoint[a];
    c.plane_normal[a] = t.planeNormal[a];
  }
  c.back_mode = static_cast<int>(t.backMode);
  c.iso_value = t.front.isoValue;
  c.input = input;
  c.host_technique = &t;
  return c;
}

bool validId(const char* id) {
  if (!id || !*id) return false;
  for (const char* p = id; *p; ++p) {
    const char ch = *p;
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-' || ch == '_')) return false;
  }
  return true;
}

std::string text(const char* s) { return s ? s : ""; }

struct Catalog {
  MapperRegistry registry;
  std::vector<PluginProblem> problems;
};

const Catalog& catalog() {
  static const Catalog c = [] {
    Catalog made;
    for (const voxlab_mapper_v1* d : builtinMappers()) {
      made.registry.add(d, "built-in"); // cannot fail: distinct, valid ids
    }
    made.problems = loadMapperPlugins(made.registry, defaultPluginPaths());
    return made;
  }();
  return c;
}

} // namespace

std::string MapperRegistry::add(const voxlab_mapper_v1* d, const std::string& origin) {
  if (!d) return "it returned no mapper description";
  if (d->api_version != VOXLAB_MAPPER_PLUGIN_API_VERSION) {
    return "it was built for mapper plugin API version " + std::to_string(d->api_version) +
           "; this VoxLab reads version " + std::to_string(VOXLAB_MAPPER_PLUGIN_API_VERSION);
  }
  if (!validId(d->id)) return "its id '" + text(d->id) + "' is not made of a-z, 0-9, '-' and '_'";
  if (!d->create) return "mapper '" + text(d->id) + "' has no create function";
  if (d->setting_count < 0 || (d->setting_count > 0 && (!d->settings || !d->set_setting))) {
    return "mapper '" + text(d->id) + "' declares settings without a settings table and set_setting";
  }
  if (const MapperEntry* taken = find(d->id)) {
    return "mapper id '" + text(d->id) + "' is already taken (" + taken->origin + ")";
  }
  MapperEntry e;
  e.id = d->id;
  e.label = d->label && *d->label ? d->label : d->id;
  e.description = text(d->description);
  for (int m = 0; m < VOXLAB_MODE_COUNT; ++m) {
    if (d->modes & VOXLAB_MODE_BIT(m)) e.modes.push_back(static_cast<core::RenderMode>(m));
  }
  if (d->fallback && *d->fallback) e.fallback = d->fallback;
  e.cutPlane = d->cut_plane != 0;
  for (int i = 0; i < d->setting_count; ++i) {
    const voxlab_setting_v1& s = d->settings[i];
    if (!validId(s.key)) return "mapper '" + e.id + "' has a setting whose key '" + text(s.key) + "' is not valid";
    e.settings.push_back({s.key, s.label && *s.label ? s.label : s.key, text(s.description), s.default_value,
                          s.min_value, s.max_value});
  }
  e.origin = origin;
  e.plugin = d;
  entries_.push_back(std::move(e));
  return {};
}

const MapperEntry* MapperRegistry::find(const std::string& id) const {
  for (const MapperEntry& e : entries_) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

bool MapperEntry::supports(core::RenderMode mode) const {
  return std::find(modes.begin(), modes.end(), mode) != modes.end();
}

vtkSmartPointer<vtkVolumeMapper> MapperEntry::create() const {
  vtkSmartPointer<vtkVolumeMapper> mapper;
  if (!plugin) return mapper;
  const Technique defaults;
  const voxlab_technique_v1 c = toPlugin(defaults, nullptr);
  mapper.TakeReference(plugin->create(&c)); // New() semantics: the reference is ours
  return mapper;
}

bool MapperEntry::configure(vtkVolumeMapper* mapper, const Technique& technique, vtkImageData* input) const {
  if (!mapper || !plugin) return false;
  if (!plugin->configure) return supports(technique.mode);
  const voxlab_technique_v1 c = toPlugin(technique, input);
  return plugin->configure(mapper, &c) != 0;
}

bool MapperEntry::setSetting(vtkVolumeMapper* mapper, const std::string& key, double value) const {
  const auto s = std::find_if(settings.begin(), settings.end(), [&](const MapperSetting& m) { return m.key == key; });
  if (!mapper || !plugin || !plugin->set_setting || s == settings.end() || !(value >= s->minValue && value <= s->maxValue)) {
    return false;
  }
  return plugin->set_setting(mapper, key.c_str(), value) != 0;
}

std::string PluginProblem::message() const { return "mapper plugin " + file + " skipped: " + reason; }

const std::deque<MapperEntry>& mapperCatalog() { return catalog().registry.entries(); }

const MapperEntry* findMapper(const std::string& id) { return catalog().registry.find(id); }

const std::vector<PluginProblem>& pluginProblems() { return catalog().problems; }

const MapperEntry& defaultMapper(int side) {
  return *findMapper(side == 0 ? mapper_id::kVoxlab : mapper_id::kFixedPoint);
}

std::string mapperIdList() {
  std::string s;
  for (const auto& e : mapperCatalog()) {
    s += (s.empty() ? "" : ", ") + e.id;
  }
  return s;
}

} // namespace voxlab
