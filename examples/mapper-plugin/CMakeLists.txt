# A third-party VoxLab mapper plugin: average-intensity projection. Built with VoxLab (the
# top-level CMakeLists adds this folder) or on its own against an installed MapperPlugin.h:
#   cmake -S examples/mapper-plugin -B build-aip -DCMAKE_PREFIX_PATH=<VoxLab's install prefix>
#   cmake --build build-aip
# then copy build-aip/voxlab-aip.so to <prefix>/lib/voxlab/plugins or point VOXLAB_PLUGIN_PATH at
# its folder (docs/plugins.md).
cmake_minimum_required(VERSION 3.20)
project(VoxLabMapperPluginExample LANGUAGES C CXX)

if(NOT TARGET VTK::RenderingVolume)
  # Standalone. C and MPI first: Debian's VTK package links VTK::mpi, which needs MPI::MPI_C.
  set(CMAKE_CXX_STANDARD 17)
  find_package(MPI COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMath RenderingCore
               RenderingVolume RenderingVolumeOpenGL2)
endif()
if(NOT VOXLAB_PLUGIN_INCLUDE_DIR)
  find_path(VOXLAB_PLUGIN_INCLUDE_DIR MapperPlugin.h PATH_SUFFIXES voxlab REQUIRED
            DOC "folder holding VoxLab's MapperPlugin.h (<prefix>/include/voxlab)")
endif()

add_library(voxlab_plugin_aip MODULE AverageIntensityMapper.cpp)
target_include_directories(voxlab_plugin_aip PRIVATE ${VOXLAB_PLUGIN_INCLUDE_DIR})
target_link_libraries(voxlab_plugin_aip PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonMath
                      VTK::RenderingCore VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
# voxlab-aip.so; only voxlab_mapper_plugin_v1 is exported.
set_target_properties(voxlab_plugin_aip PROPERTIES PREFIX "" OUTPUT_NAME voxlab-aip AUTOMOC OFF
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
vtk_module_autoinit(TARGETS voxlab_plugin_aip MODULES VTK::RenderingVolumeOpenGL2)
install(TARGETS voxlab_plugin_aip LIBRARY DESTINATION lib/voxlab/plugins)
