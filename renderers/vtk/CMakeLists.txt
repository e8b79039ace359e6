# Thin VTK layer: the mapper catalogue (built-ins and plugins, ../plugin/MapperPlugin.h) and the
# side-by-side comparison scene. No Qt.
add_library(voxlab_vtk STATIC
  BuiltinMappers.cpp
  MapperCatalog.cpp
  PluginLoader.cpp
  ComparisonScene.cpp
  ImageCapture.cpp
  FrameJob.cpp
  GpuMapper.cpp
  RayCastMapper.cpp
  RayCastMapperFrame.cpp
  Technique.cpp)
target_include_directories(voxlab_vtk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(voxlab_vtk PUBLIC voxlab_core ${VTK_LIBRARIES} PRIVATE voxlab_warnings ${CMAKE_DL_LIBS})
set_target_properties(voxlab_vtk PROPERTIES POSITION_INDEPENDENT_CODE ON)
vtk_module_autoinit(TARGETS voxlab_vtk MODULES ${VTK_LIBRARIES})
