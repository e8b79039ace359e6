# Pure C++ kernels: no Qt, no VTK, no globals.
add_library(voxlab_core STATIC
  AnalyticField.cpp
  BrickGrid.cpp
  GradientVolume.cpp
  Histogram.cpp
  ImageMetrics.cpp
  Ray.cpp
  RayCaster.cpp
  ReferenceRender.cpp
  RenderPlan.cpp
  SamplerCeiling.cpp
  TransferTable.cpp)
target_include_directories(voxlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(voxlab_core PUBLIC Threads::Threads PRIVATE voxlab_warnings)
set_target_properties(voxlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
