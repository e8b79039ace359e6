#include "vtk/MapperCatalog.h"

#include <algorithm>

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartVolumeMapper.h>

#include "vtk/RayCastMapper.h"

namespace voxlab {

const std::vector<MapperEntry>& mapperCatalog() {
  using core::RenderMode;
  const std::vector<RenderMode> projections = {RenderMode::Composite, RenderMode::Mip, RenderMode::MinIp};
  static const std::vector<MapperEntry> catalog = {
      {"voxlab", "VoxLab CPU ray caster",
       "voxlab::RayCastMapper (our CPU ray caster: every course mode, planned per scene)",
       [] { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<RayCastMapper>::New()); },
       {RenderMode::Composite, RenderMode::Mip, RenderMode::MinIp, RenderMode::Isosurface, RenderMode::Levoy,
        RenderMode::Slicer},
       true},
      {"gpu", "VTK GPU ray cast", "vtkGPUVolumeRayCastMapper (OpenGL; llvmpipe without a GPU)",
       [] { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New()); },
       {RenderMode::Composite, RenderMode::Mip, RenderMode::MinIp, RenderMode::Isosurface}, false},
      {"fixedpoint", "VTK fixed-point CPU",
       "vtkFixedPointVolumeRayCastMapper (VTK's multi-threaded CPU reference)",
       [] {
         return vtkSmartPointer<vtkVolumeMapper>(
             vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New());
       },
       projections, false},
      {"smart", "VTK smart", "vtkSmartVolumeMapper (picks GPU or CPU by itself)",
       [] { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<vtkSmartVolumeMapper>::New()); },
       projections, false},
  };
  return catalog;
}

const MapperEntry* findMapper(const std::string& id) {
  for (const auto& e : mapperCatalog()) {
    if (e.id == id) {
      return &e;
    }
  }
  return nullptr;
}

bool MapperEntry::supports(core::RenderMode mode) const {
  return std::find(modes.begin(), modes.end(), mode) != modes.end();
}

const MapperEntry& defaultMapper(int side) {
  return *findMapper(side == 0 ? "voxlab" : "fixedpoint");
}

std::string mapperIdList() {
  std::string s;
  for (const auto& e : mapperCatalog()) {
    s += (s.empty() ? "" : ", ") + e.id;
  }
  return s;
}

} // namespace voxlab
