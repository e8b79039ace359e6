# Pure C++ kernels: no Qt, no VTK, no globals.
add_library(voxlab_core STATIC
  AnalyticField.cpp
  BrickGrid.cpp
  GradientVolume.cpp
  Histogram.cpp
  ImageMetrics.cpp
  Ray.cpp
  RayCaster.cpp
  RenderPlan.cpp
  TransferTable.cpp)
target_include_directories(voxlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(voxlab_core PRIVATE voxlab_warnings)
set_target_properties(voxlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
