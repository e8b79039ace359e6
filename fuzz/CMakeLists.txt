# libFuzzer harnesses (configure preset "fuzz": clang-14, -fsanitize=fuzzer-no-link,address,
# undefined for the libraries; the harnesses link with -fsanitize=fuzzer,address,undefined, the
# fuzzer part added here per target: in CMAKE_EXE_LINKER_FLAGS it would break CMake's compiler
# test, whose program has no LLVMFuzzerTestOneInput). Only what the harnesses need is built:
# voxlab_io and the few app/ files that parse JSON.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VOXLAB_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
endif()

# Session and preset JSON: the parsers and what they call, without the rest of voxlab_app.
add_library(voxlab_fuzz_json STATIC
  ${PROJECT_SOURCE_DIR}/app/Session.cpp
  ${PROJECT_SOURCE_DIR}/app/SideSettings.cpp
  ${PROJECT_SOURCE_DIR}/app/TransferFunction.cpp
  ${PROJECT_SOURCE_DIR}/app/TransferPreset.cpp
  ${PROJECT_SOURCE_DIR}/renderers/core/RenderPlan.cpp
  ${PROJECT_SOURCE_DIR}/data/presets.qrc) # TransferPreset.cpp initialises the built-in presets
set_target_properties(voxlab_fuzz_json PROPERTIES AUTORCC ON)
target_include_directories(voxlab_fuzz_json PUBLIC
  ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/renderers)
target_link_libraries(voxlab_fuzz_json PUBLIC voxlab_io Qt6::Core VTK::RenderingCore)

# The DICOM folder scan (app/DicomSeries.cpp) with vtk-dicom, which parses each file's header.
add_library(voxlab_fuzz_dicom STATIC ${PROJECT_SOURCE_DIR}/app/DicomSeries.cpp)
target_include_directories(voxlab_fuzz_dicom PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(voxlab_fuzz_dicom PUBLIC voxlab_io VTK::CommonCore VTK::DICOM)

set(VOXLAB_FUZZERS
  fld_header tar_gz plist metaimage_header nrrd_header nifti_header nifti_gz_header vti_header
  legacy_vtk_header inv3_reader dicom_scan session preset)
foreach(name ${VOXLAB_FUZZERS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE voxlab_io)
  if(name STREQUAL "session" OR name STREQUAL "preset")
    target_link_libraries(fuzz_${name} PRIVATE voxlab_fuzz_json)
  endif()
  if(name STREQUAL "nifti_gz_header" OR name STREQUAL "inv3_reader")
    target_link_libraries(fuzz_${name} PRIVATE ZLIB::ZLIB) # FuzzGzip.h compresses the input
  endif()
  if(name STREQUAL "dicom_scan")
    target_link_libraries(fuzz_${name} PRIVATE voxlab_fuzz_dicom)
  endif()
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
# The seeds our own writers make (scripts/make-fuzz-corpus.sh runs it).
add_executable(voxlab_fuzz_seeds make_seeds.cpp)
target_link_libraries(voxlab_fuzz_seeds PRIVATE voxlab_fuzz_json VTK::DICOM)
set_target_properties(voxlab_fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The list for scripts (scripts/run-fuzzers.sh reads it).
file(WRITE ${CMAKE_BINARY_DIR}/fuzzers.txt "")
foreach(name ${VOXLAB_FUZZERS})
  file(APPEND ${CMAKE_BINARY_DIR}/fuzzers.txt "fuzz_${name}\n")
endforeach()
