# File readers and writers as VTK algorithms. No Qt, so tests and tools can use them alone.
add_library(voxlab_io STATIC
  FldReader.cpp
  FldWriter.cpp
  TarGzArchive.cpp
  PropertyList.cpp
  Inv3Reader.cpp
  DicomProbe.cpp
  HeaderCheck.cpp
  HeaderFile.cpp
  MetaImageHeaderCheck.cpp
  NrrdHeaderCheck.cpp
  NiftiHeaderCheck.cpp
  VtkHeaderCheck.cpp)
target_include_directories(voxlab_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(voxlab_io
  PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE VTK::IOXMLParser ZLIB::ZLIB voxlab_warnings)
set_target_properties(voxlab_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
