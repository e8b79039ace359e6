# Measuring programs: they print tables, they never assert.
add_executable(voxlab_bench_foundation foundation_bench.cpp)
target_link_libraries(voxlab_bench_foundation PRIVATE voxlab_app voxlab_warnings)
vtk_module_autoinit(TARGETS voxlab_bench_foundation MODULES ${VTK_LIBRARIES})
set_target_properties(voxlab_bench_foundation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(voxlab_bench_modes mode_bench.cpp)
target_link_libraries(voxlab_bench_modes PRIVATE voxlab_app voxlab_warnings)
vtk_module_autoinit(TARGETS voxlab_bench_modes MODULES ${VTK_LIBRARIES})
set_target_properties(voxlab_bench_modes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The window under Xvfb: how long each mapper blocks the UI thread per frame (issue 11).
add_executable(voxlab_bench_ui_block ui_block_bench.cpp)
target_link_libraries(voxlab_bench_ui_block PRIVATE voxlab_ui voxlab_app voxlab_warnings)
vtk_module_autoinit(TARGETS voxlab_bench_ui_block MODULES ${VTK_LIBRARIES})
set_target_properties(voxlab_bench_ui_block PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# A resting view converging toward the reference (issue 12 item 4).
add_executable(voxlab_bench_converge converge_bench.cpp)
target_link_libraries(voxlab_bench_converge PRIVATE voxlab_app Qt6::Gui voxlab_warnings)
vtk_module_autoinit(TARGETS voxlab_bench_converge MODULES ${VTK_LIBRARIES})
set_target_properties(voxlab_bench_converge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The normal estimators' angular error on analytic fields (issue 12 item 3).
add_executable(voxlab_bench_normals normal_bench.cpp)
target_link_libraries(voxlab_bench_normals PRIVATE voxlab_core voxlab_warnings)
set_target_properties(voxlab_bench_normals PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# What a gather costs against reading lanes one by one, per SIMD target (issue 9): the numbers
# behind gatherWords' and gatherPair's choice per target. x86 only (its intrinsics).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_executable(voxlab_bench_gathers gather_bench.cpp)
  target_link_libraries(voxlab_bench_gathers PRIVATE voxlab_warnings)
  target_compile_options(voxlab_bench_gathers PRIVATE -O3) # as the kernels are built
  set_target_properties(voxlab_bench_gathers PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
