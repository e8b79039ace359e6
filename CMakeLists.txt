cmake_minimum_required(VERSION 3.20)
# C is enabled because Debian's VTK CMake package links VTK::mpi, which needs MPI::MPI_C.
project(VoxLab VERSION 0.1.0 DESCRIPTION "Volume viewer comparing ray casters" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VOXLAB_WERROR "Treat warnings as errors" OFF)
option(VOXLAB_BUILD_TESTS "Build the Catch2 test suite" ON)
option(VOXLAB_FUZZ "Build only the libFuzzer harnesses in fuzz/ (preset fuzz, clang)" OFF)
include(cmake/Warnings.cmake)

# --- dependencies (all Debian 12 packages) ---------------------------------
find_package(MPI COMPONENTS C) # must precede VTK, see ../shared/notes/platform-facts.md
set(VOXLAB_VTK_MODULES
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem CommonMisc
  IOImage IOXML IOLegacy IOXMLParser IOCore
  ImagingCore ImagingSources
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 RenderingUI
  RenderingFreeType RenderingAnnotation InteractionStyle InteractionWidgets FiltersCore FiltersSources)
find_package(VTK 9.1 REQUIRED COMPONENTS ${VOXLAB_VTK_MODULES})
find_package(DICOM REQUIRED) # vtk-dicom (libvtk-dicom-dev), GDCM-backed
find_package(ZLIB REQUIRED)
find_package(hwy REQUIRED) # Google Highway (libhwy-dev): SIMD kernels with run-time dispatch
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent Test)
set(CMAKE_AUTOMOC ON)

if(VOXLAB_FUZZ)
  # The harnesses and what they link, nothing else: the readers and the JSON parsers.
  add_subdirectory(app/io)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(renderers/core)
add_subdirectory(renderers/vtk)
add_subdirectory(app)
add_subdirectory(ui)
add_subdirectory(app/main)
add_subdirectory(bench)

# Mapper plugins (docs/plugins.md): the interface header is installed for third-party plugins,
# and the example plugin builds with the project (and on its own: examples/mapper-plugin/).
install(FILES renderers/plugin/MapperPlugin.h DESTINATION include/voxlab COMPONENT plugin-sdk)
option(VOXLAB_BUILD_EXAMPLES "Build examples/ (the example mapper plugin)" ON)
if(VOXLAB_BUILD_EXAMPLES)
  set(VOXLAB_PLUGIN_INCLUDE_DIR ${PROJECT_SOURCE_DIR}/renderers/plugin)
  add_subdirectory(examples/mapper-plugin)
endif()

if(VOXLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
