// A plugin built for an API VoxLab does not read: the loader must refuse it by its version
// before looking at any other field.
#include "MapperPlugin.h"

extern "C" VOXLAB_PLUGIN_EXPORT const voxlab_mapper_v1* voxlab_mapper_plugin_v1(void) {
  static voxlab_mapper_v1 d{};
  d.api_version = 99;
  d.id = "from-the-future";
  return &d;
}
