find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(raycast_tests test_main.cpp
  # core, shapes, accelerators
  image_io_test.cpp parse_number_test.cpp option_suggestion_test.cpp next_float_test.cpp
  sphere_test.cpp box_test.cpp cylinder_test.cpp triangle_test.cpp shape_bounds_test.cpp accelerator_test.cpp bvh_test.cpp traversal_counts_test.cpp traversal_reference_test.cpp
  # scene files and meshes
  camera_test.cpp camera_line_test.cpp cost_image_test.cpp orientation_test.cpp orbit_test.cpp worker_pool_test.cpp scene_file_test.cpp mesh_loader_test.cpp image_memory_test.cpp memory_available_test.cpp isolated_call_test.cpp mesh_isolation_test.cpp
  distinct_vertices_test.cpp
  # what the renderer writes: render.json and the timing JSON; the timing's estimate and cancel
  json_output_test.cpp file_name_text_test.cpp timing_table_test.cpp timing_estimate_test.cpp run_timing_test.cpp
  # output folders: written in place, whole or not at all (OutputFolder, and the binary on a full disk, under kills, beside other writers)
  output_folder_test.cpp output_folder_e2e_test.cpp
  # the application: keys, render jobs, the viewer (the window's controller) and its schedule, the monkey, the file watch, the display
  key_table_test.cpp overlay_text_test.cpp box_lines_test.cpp camera_turn_test.cpp render_job_test.cpp timing_job_test.cpp
  schedule_test.cpp viewer_test.cpp pass_label_test.cpp viewer_monkey_test.cpp file_watch_test.cpp viewer_watch_test.cpp window_scale_test.cpp
  display_test.cpp
  glew_osmesa_test.cpp
  # the command lines of both programs, and the real binaries
  options_test.cpp thread_note_test.cpp bench_options_test.cpp accel_compare_test.cpp raycast_binary_test.cpp
  interrupt_e2e_test.cpp
  # the benchmark's measurements: the sweep, memory, thread scaling
  sweep_test.cpp memory_meter_test.cpp thread_scaling_test.cpp
  # each module's own tests, in folders that mirror src/
  render/colour_map_test.cpp render/frame_test.cpp render/frame_files_test.cpp render/renderer_test.cpp
  render/timing_test.cpp
  viewer/render_size_test.cpp viewer/scene_job_test.cpp viewer/write_job_test.cpp viewer/viewer_view_test.cpp
  app/progress_bar_test.cpp app/batch_test.cpp app/render_once_test.cpp
  bench/crossover_test.cpp bench/sweep_report_test.cpp bench/bvh_stats_test.cpp bench/agreement_test.cpp
  bench/measured_build_test.cpp)
# The shared helpers (temp_dir.h, session_support.h, ...) by bare name from every folder.
target_include_directories(raycast_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raycast_tests PRIVATE raycast_app raycast_bench_lib nlohmann_json::nlohmann_json Catch2::Catch2)
target_compile_definitions(raycast_tests PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYCAST_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RAYCAST_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  RAYCAST_BINARY="$<TARGET_FILE:raycast>"
  RAYCAST_BENCH_BINARY="$<TARGET_FILE:raycast_bench>")
if(RAYCAST_SANITIZE)
  target_compile_definitions(raycast_tests PRIVATE RAYCAST_SANITIZE)
endif()
add_dependencies(raycast_tests raycast raycast_bench)
# --warn NoTests: a CTest entry that matches no Catch test (a name split at a ";", say) fails
# instead of passing having run nothing.
catch_discover_tests(raycast_tests EXTRA_ARGS --warn NoTests)

# GCC 12 warns inside libstdc++'s <regex>, which catch.hpp's runner (and the terminal reader of
# interrupt_e2e_test.cpp) instantiates, when the sanitizers are on: a false positive in system
# headers, not in our code.
set_source_files_properties(test_main.cpp interrupt_e2e_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# The report generator end to end on a tiny sweep, with this build's binaries (nothing is
# rebuilt); it writes into a temporary folder and checks the committed report/ is untouched.
add_test(NAME report_generate_tiny
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:raycast> $<TARGET_FILE:raycast_bench>)
set_tests_properties(report_generate_tiny PROPERTIES TIMEOUT 180 LABELS report)

# The committed report names the commit it was measured on, which must be an ancestor of HEAD
# (report/check also says whether src/ changed since); skipped outside a git checkout.
add_test(NAME report_commit COMMAND ${PROJECT_SOURCE_DIR}/report/check)
set_tests_properties(report_commit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 30 LABELS report)
# ...and report/check does fail, in a temporary repository, on a page measured elsewhere.
add_test(NAME report_check_rejects_foreign_commits
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_check_test.sh ${PROJECT_SOURCE_DIR}/report/check)
set_tests_properties(report_check_rejects_foreign_commits PROPERTIES TIMEOUT 60 LABELS report)

# report/generate --tiny uses build/ only when it is an up-to-date Release build, on a toy project.
add_test(NAME report_reuses_only_current_builds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_build_reuse_test.sh
                 ${PROJECT_SOURCE_DIR}/report/current_release_build)
set_tests_properties(report_reuses_only_current_builds PROPERTIES TIMEOUT 120 LABELS report)

# The size guard in a real cgroup of 1 GB (systemd-run --user, a delegated cgroup v2 folder, or
# a child of the cgroup v1 memory folder);
# skipped, saying why, where none can be made.
add_test(NAME memory_limit_in_cgroup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/memory_limit_test.sh $<TARGET_FILE:raycast>)
set_tests_properties(memory_limit_in_cgroup PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

# The real window in an Xvfb server of its own (xdotool, xwd, ImageMagick); skipped, with a
# message, where no X server can be started. The helper sends what a window manager's close
# button does, which xdotool cannot.
find_package(X11 REQUIRED)
add_executable(raycast_wm_delete_window wm_delete_window.cpp)
target_link_libraries(raycast_wm_delete_window PRIVATE raycast_options X11::X11)
add_test(NAME window_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh $<TARGET_FILE:raycast>
                                        $<TARGET_FILE:raycast_wm_delete_window>)
set_tests_properties(window_under_xvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90 LABELS window)
# The window against independent pictures: the default scene at twice its size and p's images
# against --write's, --headless's pixels against the window's, and the scene file followed as
# it is saved.
add_test(NAME window_views_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window_views_test.sh $<TARGET_FILE:raycast>
                                              ${PROJECT_SOURCE_DIR}/scenes/testscene.scn)
set_tests_properties(window_views_under_xvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS window)

# The fuzz targets' replay of their seeds (tests/fuzz; the libFuzzer runs are a build of their own).
add_subdirectory(fuzz)
