// A plugin whose factory returns no mapper: it loads, and choosing it must fail with a message,
// never a crash.
#include "MapperPlugin.h"

static vtkVolumeMapper* create(const voxlab_technique_v1*) { return nullptr; }

extern "C" VOXLAB_PLUGIN_EXPORT const voxlab_mapper_v1* voxlab_mapper_plugin_v1(void) {
  static voxlab_mapper_v1 d{};
  d.api_version = VOXLAB_MAPPER_PLUGIN_API_VERSION;
  d.id = "null-factory";
  d.label = "Returns no mapper";
  d.modes = VOXLAB_MODE_BIT(VOXLAB_MODE_COMPOSITE);
  d.create = create;
  return &d;
}
