find_package(Catch2 2.13 REQUIRED)
find_package(Threads REQUIRED)
include(Catch)

add_library(voxlab_catch_main OBJECT catch_main.cpp)
target_link_libraries(voxlab_catch_main PUBLIC Catch2::Catch2)

# Where the real data sets live when present (CI and developer machines); tests that use them
# skip when the folder is absent, as in a user's fresh clone.
get_filename_component(VOXLAB_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

function(voxlab_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE voxlab_catch_main ${T_LIBS} voxlab_warnings)
  target_compile_definitions(${name} PRIVATE
    VOXLAB_SHARED_DATA="${VOXLAB_SHARED_DATA}"
    VOXLAB_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  # The window tests share one X display: run at once (ctest -j2), one window takes the focus
  # from the other and its keyboard shortcuts go astray, so they take turns; other tests still
  # run beside them.
  set(lock "")
  if(T_LABELS STREQUAL "gl-ui")
    set(lock RESOURCE_LOCK x-display)
  endif()
  # A test that prints VOXLAB-SKIPPED: (tests/test_skip.h) shows as skipped, not passed.
  catch_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" SKIP_REGULAR_EXPRESSION "VOXLAB-SKIPPED:" ${lock})
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

voxlab_test(voxlab_core_tests
  SOURCES core/test_histogram.cpp core/test_analytic_field.cpp core/test_image_metrics.cpp
          core/test_sampling.cpp core/test_raycast_iso.cpp core/test_raycast_modes.cpp
          core/test_raycast_shading.cpp core/test_raycast_plan.cpp core/test_raycast_hardcases.cpp
          core/test_accuracy_knobs.cpp core/test_packet_kernels.cpp core/test_ray_setup.cpp core/test_clip_region.cpp core/test_converge.cpp core/test_normal_error.cpp core/test_filter_derivative.cpp core/test_preintegration.cpp core/test_levoy_integral.cpp core/test_adaptive_step.cpp core/test_raycast_shapes.cpp core/test_cut_plane_fold.cpp core/test_raycast_extremes.cpp core/test_micro_level.cpp
  LIBS voxlab_core Threads::Threads LABELS core)
voxlab_test(voxlab_io_tests
  SOURCES io/test_fld.cpp io/test_tar_inv3.cpp
  LIBS voxlab_io VTK::IOImage ZLIB::ZLIB LABELS io)
voxlab_test(voxlab_app_tests
  SOURCES app/test_loader.cpp app/test_presets.cpp app/test_transfer_function.cpp app/test_session.cpp
          app/test_gradient_histogram.cpp app/test_document.cpp app/test_accuracy_study.cpp
          app/test_bad_inputs.cpp app/test_limits.cpp app/test_async_loader.cpp
          app/test_vtk_message_capture.cpp app/test_valid_inputs.cpp
          app/test_slice_geometry.cpp app/test_window_level.cpp app/test_view_choice.cpp app/test_defaults.cpp
          app/test_nice_ticks.cpp app/test_first_sight_looks.cpp app/test_converge_plot.cpp app/test_accuracy_scenes.cpp
          app/test_plot_labels.cpp
  LIBS voxlab_app ZLIB::ZLIB Qt6::Gui LABELS app)
voxlab_test(voxlab_render_tests
  SOURCES render/test_vtk_mappers.cpp render/test_voxlab_mapper.cpp render/test_session_render.cpp
          render/test_slab.cpp
          render/test_equal_step.cpp render/test_speed_bench.cpp render/test_async_frames.cpp render/test_crop.cpp render/test_crop_clip.cpp
          render/test_gpu_config.cpp
  LIBS voxlab_app LABELS "gl")
voxlab_test(voxlab_ui_tests
  SOURCES ui/test_main_window.cpp ui/test_docks.cpp ui/test_doc_shots.cpp ui/test_comparison_dock.cpp
          ui/test_slice_views.cpp ui/test_crop_box.cpp
          ui/test_cli.cpp ui/test_layout.cpp ui/test_controls.cpp ui/test_standard_views.cpp ui/test_shortcut_table.cpp
          ui/test_first_sight.cpp ui/test_first_sight_window.cpp ui/test_async_view.cpp ui/test_converge_view.cpp
          ui/test_view_overlays.cpp
  # One label, "gl-ui": catch_discover_tests splits a list and shifts the properties after it (the
  # skip expression was lost that way); ctest -L takes a regular expression, so -L gl and -L ui
  # both still select these tests.
  LIBS voxlab_ui Qt6::Test LABELS "gl-ui")
# The shortcut table test reads (and on request rewrites) the README's table.
set_property(SOURCE ui/test_shortcut_table.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             VOXLAB_README="${PROJECT_SOURCE_DIR}/README.md")

# Mapper plugins (issue 11, item 8): broken plugins the loader must skip with a message, and the
# example plugin (examples/mapper-plugin) end to end through `voxlab render`.
if(TARGET voxlab_plugin_aip)
  foreach(bad no_symbol wrong_version duplicate_id null_factory)
    add_library(voxlab_bad_plugin_${bad} MODULE plugin/bad_${bad}.cpp)
    target_include_directories(voxlab_bad_plugin_${bad} PRIVATE ${PROJECT_SOURCE_DIR}/renderers/plugin)
    set_target_properties(voxlab_bad_plugin_${bad} PROPERTIES PREFIX "" OUTPUT_NAME bad_${bad} AUTOMOC OFF
                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bad-plugins)
  endforeach()
  voxlab_test(voxlab_plugin_tests SOURCES plugin/test_mapper_plugins.cpp LIBS voxlab_vtk LABELS gl)
  target_compile_definitions(voxlab_plugin_tests PRIVATE
    VOXLAB_BINARY="$<TARGET_FILE:voxlab>" AIP_PLUGIN="$<TARGET_FILE:voxlab_plugin_aip>"
    BAD_NO_SYMBOL="$<TARGET_FILE:voxlab_bad_plugin_no_symbol>"
    BAD_WRONG_VERSION="$<TARGET_FILE:voxlab_bad_plugin_wrong_version>"
    BAD_DUPLICATE_ID="$<TARGET_FILE:voxlab_bad_plugin_duplicate_id>"
    BAD_NULL_FACTORY="$<TARGET_FILE:voxlab_bad_plugin_null_factory>")
  add_dependencies(voxlab_plugin_tests voxlab voxlab_plugin_aip voxlab_bad_plugin_no_symbol
                   voxlab_bad_plugin_wrong_version voxlab_bad_plugin_duplicate_id voxlab_bad_plugin_null_factory)
  # The example on its own, against the header `cmake --install --component plugin-sdk` puts in a
  # prefix (configure + one file: about 30 s here).
  add_test(NAME examples.mapper_plugin.standalone
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/plugin/standalone_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/output/standalone-plugin $<TARGET_FILE:voxlab> ${CMAKE_GENERATOR})
  set_tests_properties(examples.mapper_plugin.standalone PROPERTIES
    PASS_REGULAR_EXPRESSION "standalone example plugin: built, exports only its entry" TIMEOUT 300)
endif()

# The command line, end to end.
# --version prints project(VoxLab VERSION ...) as CMake has it (app/Version.h.in, configure_file).
string(REPLACE "." "\\." VOXLAB_VERSION_REGEX "${PROJECT_VERSION}")
add_test(NAME cli.version COMMAND voxlab --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^voxlab ${VOXLAB_VERSION_REGEX}\n$")
add_test(NAME cli.info.generated COMMAND voxlab info generated:sphere:16)
set_tests_properties(cli.info.generated PROPERTIES PASS_REGULAR_EXPRESSION "dimensions:  16 x 16 x 16")
add_test(NAME cli.info.missing_file COMMAND voxlab info /nonexistent/volume.mhd)
set_tests_properties(cli.info.missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.info.unsupported COMMAND voxlab info ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(cli.info.unsupported PROPERTIES WILL_FAIL TRUE)
# Hostile files on the command line: exit code 2 and the file and reason in the message.
add_test(NAME cli.info.bad_inputs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_inputs.sh $<TARGET_FILE:voxlab>)
set_tests_properties(cli.info.bad_inputs PROPERTIES TIMEOUT 60)
add_test(NAME cli.render.fixedpoint
  COMMAND voxlab render --input generated:marschner-lobb:48 --mapper fixedpoint --size 160x120
          --frames 1 --out ${CMAKE_CURRENT_BINARY_DIR}/output/cli_render.png)
set_tests_properties(cli.render.fixedpoint PROPERTIES
  PASS_REGULAR_EXPRESSION "mapper fixedpoint \\(composite\\): frame [0-9.]+ ms" LABELS gl)
# Without a display the viewer must render one screenshot and exit, never hang.
add_test(NAME cli.viewer.no_display
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY $<TARGET_FILE:voxlab> generated:sphere:32)
set_tests_properties(cli.viewer.no_display PROPERTIES
  PASS_REGULAR_EXPRESSION "screenshot saved: voxlab-screenshot.png" TIMEOUT 120 LABELS gl)
# The accuracy study end to end on a tiny scene: tables, plots, a front.
add_test(NAME cli.bench.accuracy
  COMMAND voxlab bench accuracy --quick --size 48x48 --frames 1 --modes composite
          --input generated:marschner-lobb:24 --out ${CMAKE_CURRENT_BINARY_DIR}/output/accuracy)
set_tests_properties(cli.bench.accuracy PROPERTIES
  PASS_REGULAR_EXPRESSION "Pareto front, Marschner-Lobb 24\\^3, composite.*wrote .*accuracy.csv, accuracy.json, accuracy.md and 1 plots"
  TIMEOUT 300 LABELS gl)
# Without --mapper, render draws the window's default pair; every subcommand answers --help.
add_test(NAME cli.render.default_pair
  COMMAND voxlab render --input generated:marschner-lobb:24 --size 96x48 --frames 0
          --out ${CMAKE_CURRENT_BINARY_DIR}/output/cli_default_pair.png)
set_tests_properties(cli.render.default_pair PROPERTIES
  PASS_REGULAR_EXPRESSION "mapper voxlab \\(composite\\).*mapper fixedpoint \\(composite\\)" LABELS gl)
add_test(NAME cli.bench.accuracy.help COMMAND voxlab bench accuracy --help)
set_tests_properties(cli.bench.accuracy.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: voxlab bench accuracy")
add_test(NAME cli.render.bad_mapper COMMAND voxlab render --input generated:ramp:8 --mapper nope --out x.png)
set_tests_properties(cli.render.bad_mapper PROPERTIES WILL_FAIL TRUE)
# A broken session file: a clear error and a failing exit code, never a crash.
add_test(NAME cli.render.session_broken
  COMMAND voxlab render --session ${PROJECT_SOURCE_DIR}/README.md --out ${CMAKE_CURRENT_BINARY_DIR}/output/never.png)
set_tests_properties(cli.render.session_broken PROPERTIES WILL_FAIL TRUE)
# A preset that carries a technique (CT MIP) renders in its mode unless --mode says otherwise.
add_test(NAME cli.render.preset_technique
  COMMAND voxlab render --input generated:sphere:24 --mapper voxlab --preset ct-mip --size 64x64 --frames 0
          --out ${CMAKE_CURRENT_BINARY_DIR}/output/cli_ct_mip.png)
set_tests_properties(cli.render.preset_technique PROPERTIES PASS_REGULAR_EXPRESSION "mapper voxlab \\(mip\\)" LABELS gl)

# --stats reports what our mapper's frame did: a small volume with empty space around a sphere
# must show samples skipped and interpolated, and the derived data's size.
add_test(NAME cli.render.stats
  COMMAND voxlab render --input generated:sphere:48 --mapper voxlab --mode composite --size 96x96
          --frames 1 --stats --out ${CMAKE_CURRENT_BINARY_DIR}/output/cli_stats.png)
set_tests_properties(cli.render.stats PROPERTIES
  PASS_REGULAR_EXPRESSION "stats \\(voxlab\\): [0-9.]+ ms, [1-9][0-9]* rays, samples: [0-9.]+ M stepped, [0-9.]+ M skipped by empty space, [0-9.]+ M interpolated, [0-9.]+ M contributing; [0-9]+ rays ended early; derived data [0-9.]+ MB"
  LABELS gl)

# Crash recovery (issue 10, item 8): the debounced autosave, and the viewer killed with SIGKILL
# whose session the next window restores. The kill test starts the voxlab binary, so it has its
# own executable and a timeout.
add_executable(voxlab_autosave_tests app/test_autosave.cpp ui/test_autosave_kill.cpp)
target_link_libraries(voxlab_autosave_tests PRIVATE voxlab_catch_main voxlab_ui Qt6::Test voxlab_warnings)
target_include_directories(voxlab_autosave_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(voxlab_autosave_tests PRIVATE VOXLAB_BINARY="$<TARGET_FILE:voxlab>")
add_dependencies(voxlab_autosave_tests voxlab)
vtk_module_autoinit(TARGETS voxlab_autosave_tests MODULES ${VTK_LIBRARIES})
# One label: a list ("gl;ui") reaches set_tests_properties unquoted and shifts the properties
# after it (TIMEOUT would be lost).
catch_discover_tests(voxlab_autosave_tests PROPERTIES LABELS ui TIMEOUT 240
                     SKIP_REGULAR_EXPRESSION "VOXLAB-SKIPPED:")
