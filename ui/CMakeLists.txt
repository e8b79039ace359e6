# Qt widgets only: the main window, the Qt 6 <-> VTK viewport bridge and the docks.
add_library(voxlab_ui STATIC
  AccuracyStudyPanel.cpp
  ComparisonDock.cpp
  ComparisonDockRun.cpp
  ComparisonDockStudy.cpp
  ComparisonImageWidget.cpp
  ComparisonView.cpp
  ConvergeActions.cpp
  Crosshair3D.cpp
  CutPlaneDock.cpp
  CropBoxWidget.cpp
  CutPlaneWidget.cpp
  DifferencePanel.cpp
  FrameTimePanel.cpp
  HistogramWidget.cpp
  InfoDock.cpp
  LevoyDock.cpp
  LevoyTriangleEditor.cpp
  MainWindow.cpp
  MainWindowMenus.cpp
  MainWindowScreenshots.cpp
  MainWindowSession.cpp
  MainWindowAutosave.cpp
  PluginStatus.cpp
  RayProbePanel.cpp
  ReferencePanel.cpp
  RenderSettingsDock.cpp
  RenderSettingsModes.cpp
  ScreenshotDialog.cpp
  SessionEdit.cpp
  SlabControls.cpp
  SliceCursor.cpp
  SlicePanel.cpp
  SliceView.cpp
  TransferFunctionDock.cpp
  TransferFunctionEditor.cpp
  ViewLayoutArea.cpp
  ViewOverlays.cpp
  VtkViewport.cpp)
target_include_directories(voxlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voxlab_ui
  PUBLIC voxlab_app Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  PRIVATE voxlab_warnings)
vtk_module_autoinit(TARGETS voxlab_ui MODULES ${VTK_LIBRARIES})
