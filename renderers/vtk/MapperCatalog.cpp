#include "vtk/MapperCatalog.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartVolumeMapper.h>

#include "vtk/RayCastMapper.h"

namespace voxlab {

const std::vector<MapperEntry>& mapperCatalog() {
  static const std::vector<MapperEntry> catalog = {
      {"voxlab", "VoxLab CPU ray caster",
       "voxlab::RayCastMapper (our CPU ray caster: every course mode, planned per scene)",
       [] { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<RayCastMapper>::New()); }},
      {"gpu", "VTK GPU ray cast", "vtkGPUVolumeRayCastMapper (OpenGL; llvmpipe without a GPU)",
       [] { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New()); }},
      {"fixedpoint", "VTK fixed-point CPU",
       "vtkFixedPointVolumeRayCastMapper (VTK's multi-threaded CPU reference)",
       [] {
         return vtkSmartPointer<vtkVolumeMapper>(
             vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New());
       }},
      {"smart", "VTK smart", "vtkSmartVolumeMapper (picks GPU or CPU by itself)",
       [] { return vtkSmartPointer<vtkVolumeMapper>(vtkSmartPointer<vtkSmartVolumeMapper>::New()); }},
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

std::string mapperIdList() {
  std::string s;
  for (const auto& e : mapperCatalog()) {
    s += (s.empty() ? "" : ", ") + e.id;
  }
  return s;
}

} // namespace voxlab
