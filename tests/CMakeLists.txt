find_package(Catch2 2 REQUIRED)
include(support/test_target.cmake)

# One folder per folder of src/ (tests/accel/bvh_test.cpp tests src/accel/bvh.cpp), e2e/ for the
# real binaries, support/ for what the tests share.
add_executable(raycast_tests
  # core
  core/atomic_file_test.cpp
  core/file_name_text_test.cpp
  core/folder_journal_test.cpp
  core/folder_lock_test.cpp
  core/image_io_test.cpp
  core/image_memory_test.cpp
  core/image_size_test.cpp
  core/memory_available_test.cpp
  core/next_float_test.cpp
  core/numbered_folder_test.cpp
  core/option_suggestion_test.cpp
  core/output_folder_test.cpp
  core/overlay_font_test.cpp
  core/parse_number_test.cpp
  core/statistics_test.cpp
  core/writer_lease_test.cpp
  # shapes
  shapes/box_test.cpp
  shapes/cylinder_test.cpp
  shapes/shape_bounds_test.cpp
  shapes/shape_test.cpp
  shapes/sphere_test.cpp
  shapes/triangle_mesh_test.cpp
  shapes/triangle_test.cpp
  # accel
  accel/analytic_lanes_test.cpp
  accel/accel_kinds_test.cpp
  accel/accelerator_test.cpp
  accel/embree_scene_test.cpp
  accel/build_pool_test.cpp
  accel/bvh_build_test.cpp
  accel/bvh_test.cpp
  accel/bvh_wide_test.cpp
  accel/kdbvh_test.cpp
  accel/linear_list_test.cpp
  accel/packed_primitives_test.cpp
  accel/simd_builds_test.cpp
  accel/ray_minimizer_test.cpp
  accel/traversal_counts_test.cpp
  accel/traversal_reference_test.cpp
  # scene
  scene/camera_line_test.cpp
  scene/camera_test.cpp
  scene/distinct_vertices_test.cpp
  scene/isolated_call_test.cpp
  scene/line_reader_test.cpp
  scene/mesh_file_check_test.cpp
  scene/mesh_isolation_test.cpp
  scene/mesh_loader_test.cpp
  scene/mesh_name_hint_test.cpp
  scene/mesh_transfer_test.cpp
  scene/not_a_scene_test.cpp
  scene/number_fields_test.cpp
  scene/orientation_test.cpp
  scene/scene_error_test.cpp
  scene/scene_file_errors_test.cpp
  scene/scene_file_test.cpp
  scene/source_of_test.cpp
  scene/warning_tally_test.cpp
  # render
  render/colour_map_test.cpp
  render/cost_image_test.cpp
  render/depth_span_test.cpp
  render/frame_check_test.cpp
  render/frame_files_test.cpp
  render/frame_test.cpp
  render/id_image_test.cpp
  render/json_output_test.cpp
  render/orbit_test.cpp
  render/ray_inspection_test.cpp
  render/renderer_test.cpp
  render/run_timing_test.cpp
  render/timing_estimate_test.cpp
  render/timing_table_test.cpp
  render/timing_test.cpp
  render/worker_pool_test.cpp
  # gl
  gl/display_test.cpp
  gl/glew_osmesa_test.cpp
  # viewer
  viewer/box_lines_test.cpp
  viewer/camera_turn_test.cpp
  viewer/file_watch_test.cpp
  viewer/inspection_drawing_test.cpp
  viewer/key_table_test.cpp
  viewer/move_step_test.cpp
  viewer/overlay_layout_test.cpp
  viewer/overlay_text_test.cpp
  viewer/p_writes_as_write_test.cpp
  viewer/pass_label_test.cpp
  viewer/render_job_test.cpp
  viewer/render_size_test.cpp
  viewer/scene_job_test.cpp
  viewer/schedule_test.cpp
  viewer/timing_job_test.cpp
  viewer/viewer_inspect_test.cpp
  viewer/viewer_monkey_test.cpp
  viewer/viewer_test.cpp
  viewer/viewer_view_test.cpp
  viewer/viewer_watch_test.cpp
  viewer/window_scale_test.cpp
  viewer/write_job_test.cpp
  # app
  app/batch_test.cpp
  app/check_report_test.cpp
  app/inspect_file_test.cpp
  app/options_test.cpp
  app/progress_bar_test.cpp
  app/render_once_test.cpp
  app/thread_note_test.cpp
  # bench
  bench/accel_compare_test.cpp
  bench/agreement_test.cpp
  bench/bench_options_test.cpp
  bench/bvh_stats_test.cpp
  bench/crossover_test.cpp
  bench/measured_build_test.cpp
  bench/memory_meter_test.cpp
  bench/scene_folder_test.cpp
  bench/sweep_report_test.cpp
  bench/sweep_test.cpp
  bench/thread_scaling_test.cpp
  bench/yardstick_test.cpp
  # e2e: the real binaries
  e2e/check_e2e_test.cpp
  e2e/documented_json_keys_test.cpp
  e2e/inspect_e2e_test.cpp
  e2e/interrupt_e2e_test.cpp
  e2e/output_folder_e2e_test.cpp
  e2e/raycast_binary_test.cpp
  e2e/scene_errors_e2e_test.cpp)
target_link_libraries(raycast_tests PRIVATE raycast_app raycast_bench_lib nlohmann_json::nlohmann_json Catch2::Catch2)
if(TARGET embree)  # the Embree scene's and the yardstick's tests call Embree's API themselves
  target_link_libraries(raycast_tests PRIVATE embree)
endif()
target_include_directories(raycast_tests PRIVATE support)
target_compile_definitions(raycast_tests PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYCAST_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RAYCAST_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  RAYCAST_BINARY="$<TARGET_FILE:raycast>"
  RAYCAST_BENCH_BINARY="$<TARGET_FILE:raycast_bench>")
add_dependencies(raycast_tests raycast raycast_bench)
raycast_test_target(raycast_tests <nlohmann/json.hpp>)

# No test case's name holds ';': a name is a CTest argument, and CMake would split it there into
# two filters that each match nothing and pass. The listing must name a known case, so that an
# empty one cannot pass.
add_test(NAME test_names_have_no_semicolon COMMAND raycast_tests --list-test-names-only)
set_tests_properties(test_names_have_no_semicolon PROPERTIES
                     PASS_REGULAR_EXPRESSION "Accelerator kinds: the table lists linear first" FAIL_REGULAR_EXPRESSION "[\;]")

# CMake refuses two sanitizers in one build folder, before it looks for any package.
add_test(NAME cmake_refuses_two_sanitizers
         COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/two_sanitizers
                 -DRAYCAST_SANITIZE=ON -DRAYCAST_TSAN=ON)
set_tests_properties(cmake_refuses_two_sanitizers PROPERTIES
                     PASS_REGULAR_EXPRESSION "RAYCAST_SANITIZE and RAYCAST_TSAN are on together" TIMEOUT 60)

# The report's tests check the generator's Python and shell, which no sanitizer sees into; the
# benchmark they run is tested on its own (bench/), so a sanitizer build does not run them again.
if(NOT RAYCAST_SANITIZE)
  # The report generator end to end on a tiny sweep, with this build's binaries (nothing is
  # rebuilt); it writes into a temporary folder and checks the committed report/ is untouched.
  add_test(NAME report_generate_tiny
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/report_test.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:raycast> $<TARGET_FILE:raycast_bench>)
  set_tests_properties(report_generate_tiny PROPERTIES TIMEOUT 180 LABELS report)

  # The committed report names the commit it was measured on, which must be an ancestor of HEAD
  # (report/check also says whether src/ changed since); skipped outside a git checkout.
  add_test(NAME report_commit COMMAND ${PROJECT_SOURCE_DIR}/report/check)
  set_tests_properties(report_commit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 30 LABELS report)
  # ...and report/check does fail, in a temporary repository, on a page measured elsewhere.
  add_test(NAME report_check_rejects_foreign_commits
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/report_check_test.sh ${PROJECT_SOURCE_DIR}/report/check)
  set_tests_properties(report_check_rejects_foreign_commits PROPERTIES TIMEOUT 60 LABELS report)

  # report/generate --tiny uses build/ only when it is an up-to-date Release build, on a toy project.
  add_test(NAME report_reuses_only_current_builds
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/report_build_reuse_test.sh
                   ${PROJECT_SOURCE_DIR}/report/current_release_build)
  set_tests_properties(report_reuses_only_current_builds PROPERTIES TIMEOUT 120 LABELS report)
endif()

# scripts/run with a scene file and without a display, in a temporary copy of the repository's
# layout whose set-up and build steps are stand-ins: nothing is rebuilt, build/ and out/ stay.
add_test(NAME run_script_with_a_scene
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run_script_test.sh ${PROJECT_SOURCE_DIR}/scripts/run $<TARGET_FILE:raycast>)
set_tests_properties(run_script_with_a_scene PROPERTIES TIMEOUT 60)

# The size guard in a real cgroup of 1 GB (systemd-run --user, a delegated cgroup v2 folder, or
# a child of the cgroup v1 memory folder);
# skipped, saying why, where none can be made.
add_test(NAME memory_limit_in_cgroup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/memory_limit_test.sh $<TARGET_FILE:raycast>)
set_tests_properties(memory_limit_in_cgroup PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

# The real window in an Xvfb server of its own (xdotool, xwd, ImageMagick); skipped, with a
# message, where no X server can be started. The helper sends what a window manager's close
# button does, which xdotool cannot.
find_package(X11 REQUIRED)
add_executable(raycast_wm_delete_window e2e/wm_delete_window.cpp)
target_link_libraries(raycast_wm_delete_window PRIVATE raycast_options X11::X11)
add_test(NAME window_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/window_test.sh $<TARGET_FILE:raycast>
                                        $<TARGET_FILE:raycast_wm_delete_window>)
set_tests_properties(window_under_xvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90 LABELS window)
# The window against independent pictures: the default scene at twice its size and p's images
# against --write's, --headless's pixels against the window's, and the scene file followed as
# it is saved.
add_test(NAME window_views_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/window_views_test.sh $<TARGET_FILE:raycast>
                                              ${PROJECT_SOURCE_DIR}/scenes/testscene.scn)
set_tests_properties(window_views_under_xvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS window)
# The ray inspector in the window: a click walks a pixel's ray, and ] draws it step by step.
add_test(NAME window_inspector_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/window_inspect_test.sh $<TARGET_FILE:raycast>)
set_tests_properties(window_inspector_under_xvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS window)

# The fuzz targets' replay of their seeds (tests/fuzz; the libFuzzer runs are a build of their own).
add_subdirectory(fuzz)
