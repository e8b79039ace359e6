add_subdirectory(io)

# The document, loading, presets, offscreen rendering and the headless command line. Uses Qt
# Core (signals, JSON, resources, a worker thread) but no widgets.
add_library(voxlab_app STATIC
  AccuracyBench.cpp
  AccuracyCutPlane.cpp
  AccuracyPlot.cpp
  ConvergePlot.cpp
  AccuracyReport.cpp
  AccuracyScenes.cpp
  AccuracyStudy.cpp
  AccuracyVariants.cpp
  AsyncLoader.cpp
  Autosave.cpp
  Cli.cpp
  CliAccuracy.cpp
  CliMappers.cpp
  CliRender.cpp
  DicomSeries.cpp
  Document.cpp
  MemoryBudget.cpp
  NiceTicks.cpp
  GradientHistogram.cpp
  GreyWindow.cpp
  FirstSightLooks.cpp
  LevoyFit.cpp
  MinIpCoverage.cpp
  OffscreenRender.cpp
  PlotLabels.cpp
  ViewChoice.cpp
  SampleVolumes.cpp
  SceneSetup.cpp
  RayProbe.cpp
  ReaderRun.cpp
  Session.cpp
  SceneSnapshot.cpp
  SideComparison.cpp
  SideSettings.cpp
  Slab.cpp
  SliceGeometry.cpp
  SpeedBench.cpp
  SpeedReport.cpp
  TransferFunction.cpp
  TransferPreset.cpp
  VolumeFormat.cpp
  VolumeInfo.cpp
  VolumeLoader.cpp
  VoxelReadout.cpp
  VtkMessageCapture.cpp
  WindowLevel.cpp
  ${PROJECT_SOURCE_DIR}/data/presets.qrc)
set_target_properties(voxlab_app PROPERTIES AUTORCC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(voxlab_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The version of project() for --version and Help > About: Version.h, generated.
configure_file(Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/Version.h @ONLY)
target_include_directories(voxlab_app PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(voxlab_app
  PUBLIC voxlab_io voxlab_vtk voxlab_core Qt6::Core Qt6::Concurrent VTK::DICOM
  PRIVATE Qt6::Gui voxlab_warnings)
vtk_module_autoinit(TARGETS voxlab_app MODULES ${VTK_LIBRARIES})
