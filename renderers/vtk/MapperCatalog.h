#pragma once
// The volume mappers VoxLab can put on either side of the view. The viewport, the command line
// and the tests only ever go through this list, so adding a mapper means adding one entry in
// MapperCatalog.cpp.
#include <functional>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>
#include <vtkVolumeMapper.h>

namespace voxlab {

struct MapperEntry {
  std::string id;          // command-line name, e.g. "fixedpoint"
  std::string label;       // menu text
  std::string description; // one line for --help and tooltips
  std::function<vtkSmartPointer<vtkVolumeMapper>()> create;
};

const std::vector<MapperEntry>& mapperCatalog();
const MapperEntry* findMapper(const std::string& id);
std::string mapperIdList(); // "gpu, fixedpoint, smart" for messages

} // namespace voxlab
