// A well-formed plugin whose id is VoxLab's own ray caster's: it must not replace it.
#include "MapperPlugin.h"

static vtkVolumeMapper* create(const voxlab_technique_v1*) { return nullptr; }

extern "C" VOXLAB_PLUGIN_EXPORT const voxlab_mapper_v1* voxlab_mapper_plugin_v1(void) {
  static voxlab_mapper_v1 d{};
  d.api_version = VOXLAB_MAPPER_PLUGIN_API_VERSION;
  d.id = "voxlab";
  d.label = "An impostor";
  d.create = create;
  return &d;
}
