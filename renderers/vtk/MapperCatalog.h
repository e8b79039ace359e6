#pragma once
// The volume mappers VoxLab can put on either side of the view. The viewport, the command line
// and the tests only ever go through this list, so adding a mapper means adding one entry in
// MapperCatalog.cpp.
#include <functional>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>
#include <vtkVolumeMapper.h>

#include "core/RenderParams.h"

namespace voxlab {

struct MapperEntry {
  std::string id;          // command-line name, e.g. "fixedpoint"
  std::string label;       // menu text
  std::string description; // one line for --help and tooltips
  std::function<vtkSmartPointer<vtkVolumeMapper>()> create;
  // What it can do: the modes it renders (others render composite, see applyTechnique) and
  // whether it honours the cutting plane with a mode per side of it.
  std::vector<core::RenderMode> modes;
  bool cutPlane = false;

  bool supports(core::RenderMode mode) const;
};

const std::vector<MapperEntry>& mapperCatalog();
const MapperEntry* findMapper(const std::string& id);
std::string mapperIdList(); // "gpu, fixedpoint, smart" for messages

// The pair the window opens with before anything is remembered, and that `voxlab render`
// renders without --mapper: side 0 (left) our ray caster, side 1 (right) VTK's CPU reference.
const MapperEntry& defaultMapper(int side);

} // namespace voxlab
