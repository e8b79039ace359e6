#pragma once
// VoxLab's own ray caster and VTK's three volume mappers, described through the plugin interface
// (plugin/MapperPlugin.h) like any third-party mapper: the catalogue registers these first, then
// the plugins it finds. The ids are spelled here once; code that means one mapper in particular
// (the benchmarks compare ours against VTK's fixed-point mapper) names it through these.
#include <vector>

#include "plugin/MapperPlugin.h"

namespace voxlab {

namespace mapper_id {
inline constexpr const char kVoxlab[] = "voxlab";         // voxlab::RayCastMapper
inline constexpr const char kGpu[] = "gpu";               // vtkGPUVolumeRayCastMapper
inline constexpr const char kFixedPoint[] = "fixedpoint"; // vtkFixedPointVolumeRayCastMapper
inline constexpr const char kSmart[] = "smart";           // vtkSmartVolumeMapper
} // namespace mapper_id

// In the order the pickers list them.
const std::vector<const voxlab_mapper_v1*>& builtinMappers();

} // namespace voxlab
