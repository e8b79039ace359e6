# Pure C++ kernels: no Qt, no VTK, no globals.
add_library(voxlab_core STATIC
  AnalyticField.cpp
  BrickGrid.cpp
  ChebyshevDistance.cpp
  ColorSpace.cpp
  CutPlaneFold.cpp
  GradientVolume.cpp
  Histogram.cpp
  ImageMetrics.cpp
  LevoyIntegral.cpp
  Converge.cpp
  NormalError.cpp
  PreIntegration.cpp
  Ray.cpp
  RayCaster.cpp
  RayCasterPackets.cpp
  ReferenceRender.cpp
  RenderPlan.cpp
  SamplerCeiling.cpp
  Ssim.cpp
  TransferTable.cpp)
# The SIMD kernels: one file per mode, each compiled by Highway for every x86 target (SSE4,
# AVX2, AVX-512 and a portable fallback) and dispatched at run time to the best the CPU has.
set(VOXLAB_KERNELS
  kernels/CompositeKernel.cpp
  kernels/IsoKernel.cpp
  kernels/LevoyKernel.cpp
  kernels/ProjectionKernel.cpp
  kernels/RaySetup.cpp
  kernels/Targets.cpp)
target_sources(voxlab_core PRIVATE ${VOXLAB_KERNELS})
# -O3 for the kernels; SSSE3 adds nothing over SSE4 for them and costs a compile.
set_source_files_properties(${VOXLAB_KERNELS} PROPERTIES COMPILE_OPTIONS "-O3"
  COMPILE_DEFINITIONS "HWY_DISABLED_TARGETS=HWY_SSSE3")
# The vector ray set-up must give PixelRays::at's bits: no fused multiply-adds there.
set_property(SOURCE kernels/RaySetup.cpp APPEND PROPERTY COMPILE_OPTIONS "-ffp-contract=off")
target_include_directories(voxlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(voxlab_core PUBLIC Threads::Threads PRIVATE hwy::hwy voxlab_warnings)
set_target_properties(voxlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
