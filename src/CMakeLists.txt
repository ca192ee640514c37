# One library per folder, lowest layer first, each linking only the layers below it:
#   core <- shapes <- accel, scene <- render <- viewer <- app
#   core <- gl <- window (with viewer) <- app;  render <- bench
# and the two programs over them, raycast and raycast_bench.

# Math, rays and hits, images and their files, the output folder, number parsing.
add_library(raycast_core STATIC
  core/atomic_file.cpp
  core/file_name_text.cpp
  core/folder_journal.cpp
  core/folder_lock.cpp
  core/image_io.cpp
  core/image_memory.cpp
  core/image_size.cpp
  core/memory_available.cpp
  core/numbered_folder.cpp
  core/option_suggestion.cpp
  core/output_folder.cpp
  core/overlay_font.cpp
  core/parse_number.cpp
  core/statistics.cpp
  core/writer_lease.cpp)
target_include_directories(raycast_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# nlohmann-json is public: core/json_text.h, which app and bench write their JSON with, includes it.
target_link_libraries(raycast_core PUBLIC raycast_options Eigen3::Eigen nlohmann_json::nlohmann_json
                                   PRIVATE PkgConfig::STB)

# The shapes: their intersection and bounds, nothing else.
add_library(raycast_shapes STATIC
  shapes/box.cpp
  shapes/cylinder.cpp
  shapes/shape.cpp
  shapes/sphere.cpp
  shapes/triangle.cpp
  shapes/triangle_mesh.cpp)
target_link_libraries(raycast_shapes PUBLIC raycast_core)

# What a scene file becomes: the .scn reader, the camera and the mesh loader (Assimp, in a child
# process). The fuzz targets (tests/fuzz) need only this much, so their clang build compiles no
# accelerator or renderer.
add_library(raycast_scene STATIC
  scene/camera.cpp
  scene/camera_line.cpp
  scene/distinct_vertices.cpp
  scene/isolated_call.cpp
  scene/line_reader.cpp
  scene/mesh_file_check.cpp
  scene/mesh_loader.cpp
  scene/mesh_name_hint.cpp
  scene/mesh_transfer.cpp
  scene/not_a_scene.cpp
  scene/number_fields.cpp
  scene/orientation.cpp
  scene/scene.cpp
  scene/scene_commands.cpp
  scene/scene_error.cpp
  scene/scene_file.cpp
  scene/warning_tally.cpp)
target_link_libraries(raycast_scene PUBLIC raycast_shapes PRIVATE assimp::assimp)
# A row's square roots vectorise only when sqrt need not set errno (ImageRays::row_rays): the
# values are IEEE's either way. Without the shared precompiled header, made without the flag.
set_source_files_properties(scene/camera.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno SKIP_PRECOMPILE_HEADERS ON)

# The acceleration structures behind one interface, and the table that makes them.
add_library(raycast_accel STATIC
  accel/accel_kinds.cpp
  accel/bvh.cpp
  accel/build_pool.cpp
  accel/bvh_build.cpp
  accel/bvh_wide.cpp
  accel/kdbvh.cpp
  accel/linear_list.cpp
  accel/packed_primitives.cpp
  accel/ray_minimizer.cpp
  accel/ray_walk.cpp)
target_link_libraries(raycast_accel PUBLIC raycast_shapes Threads::Threads)
# Embree is optional: without Debian's libembree-dev, --accel embree says it is not built in.
find_package(embree 3 CONFIG QUIET)
if(embree_FOUND)
  target_sources(raycast_accel PRIVATE accel/embree_accelerator.cpp accel/embree_scene.cpp)
  target_compile_definitions(raycast_accel PUBLIC RAYCAST_HAVE_EMBREE)
  target_link_libraries(raycast_accel PRIVATE embree)
  message(STATUS "raycast: Embree ${embree_VERSION} found: --accel embree is built in")
else()
  message(STATUS "raycast: Embree not found: --accel embree is not built in")
endif()

# The renderer: image buffers from rays, on worker threads; the cost image, the timing. No GL.
add_library(raycast_render STATIC
  render/colour_map.cpp
  render/cost_image.cpp
  render/depth_span.cpp
  render/frame_check.cpp
  render/frame.cpp
  render/frame_files.cpp
  render/orbit.cpp
  render/ray_inspection.cpp
  render/renderer.cpp
  render/shape_colour.cpp
  render/timing.cpp
  render/timing_cells.cpp
  render/timing_estimate.cpp
  render/timing_table.cpp
  render/worker_pool.cpp)
target_link_libraries(raycast_render PUBLIC raycast_accel raycast_scene Threads::Threads)

# Drawing with OpenGL: the display (texture + shaders + overlay), the headless contexts, GLEW.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(GLEW REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
add_library(raycast_gl STATIC
  gl/display.cpp
  gl/glew_init.cpp
  gl/headless_context.cpp)
target_link_libraries(raycast_gl PUBLIC raycast_core GLEW::GLEW PRIVATE PkgConfig::STB)
target_compile_definitions(raycast_gl PRIVATE RAYCAST_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")
if(OSMESA_FOUND)
  target_sources(raycast_gl PRIVATE gl/osmesa_context.cpp gl/glew_osmesa.cpp)
  target_compile_definitions(raycast_gl PUBLIC RAYCAST_HAVE_OSMESA)
  # OSMesa before libGL, so that its gl* entry points are the ones a headless frame calls.
  target_link_libraries(raycast_gl PUBLIC PkgConfig::OSMESA)
endif()
if(EGL_FOUND)
  target_sources(raycast_gl PRIVATE gl/egl_context.cpp)
  target_compile_definitions(raycast_gl PUBLIC RAYCAST_HAVE_EGL)
  target_link_libraries(raycast_gl PUBLIC PkgConfig::EGL)
endif()
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
  message(FATAL_ERROR "raycast needs OSMesa (libosmesa6-dev) or EGL (libegl-dev) for --headless")
endif()
target_link_libraries(raycast_gl PUBLIC OpenGL::GL)

# The window's behaviour, free of GL and GLUT: the controller, its schedule, the key table, the
# background jobs, the overlay text and the file watch. A library of its own, so that the
# ThreadSanitizer build tests the jobs without linking Mesa.
add_library(raycast_viewer STATIC
  viewer/box_lines.cpp
  viewer/camera_turn.cpp
  viewer/file_watch.cpp
  viewer/inspection_drawing.cpp
  viewer/inspector.cpp
  viewer/key_table.cpp
  viewer/move_step.cpp
  viewer/overlay_layout.cpp
  viewer/overlay_text.cpp
  viewer/render_job.cpp
  viewer/render_size.cpp
  viewer/scene_job.cpp
  viewer/schedule.cpp
  viewer/timing_job.cpp
  viewer/viewer.cpp
  viewer/viewer_actions.cpp
  viewer/viewer_inspect.cpp
  viewer/viewer_jobs.cpp
  viewer/viewer_view.cpp
  viewer/window_scale.cpp
  viewer/write_job.cpp)
target_link_libraries(raycast_viewer PUBLIC raycast_render)

# The window itself: the GLUT front-end (the only file that includes GLUT), the painter of a
# view (shared with --headless), and the X-side watch of the window.
find_package(GLUT REQUIRED)
find_package(X11 REQUIRED)
add_library(raycast_window STATIC
  window/glut_window.cpp
  window/view_painter.cpp
  window/x_window_watch.cpp)
target_link_libraries(raycast_window PUBLIC raycast_viewer raycast_gl PRIVATE GLUT::GLUT X11::X11)

# The command-line parser both programs read their option tables with: a library of its own, so
# that CLI11, slow to compile, is compiled once and not in the builds that have no program.
add_library(raycast_command_line STATIC core/command_line.cpp)
target_link_libraries(raycast_command_line PUBLIC raycast_core PRIVATE CLI11::CLI11)

# The command line and its front-ends: --write, --time, --fly, --headless.
add_library(raycast_app STATIC
  app/batch.cpp
  app/check_report.cpp
  app/check_run.cpp
  app/fly.cpp
  app/headless_run.cpp
  app/inspect_file.cpp
  app/interrupt.cpp
  app/options.cpp
  app/progress_bar.cpp
  app/render_once.cpp
  app/thread_note.cpp)
target_link_libraries(raycast_app PUBLIC raycast_window PRIVATE raycast_command_line)

add_executable(raycast app/main.cpp)
target_link_libraries(raycast PRIVATE raycast_app)
target_compile_definitions(raycast PRIVATE RAYCAST_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/testscene.scn")

# The benchmark the report is made from: crossover sweeps, the accelerators compared, memory and
# thread scaling. No GL. A library under a thin main, so that the tests can call its parts.
add_library(raycast_bench_lib STATIC
  bench/accel_compare.cpp
  bench/agreement.cpp
  bench/bench_options.cpp
  bench/bvh_stats.cpp
  bench/crossover.cpp
  bench/frame_trace.cpp
  bench/measured_build.cpp
  bench/memory_meter.cpp
  bench/memory_report.cpp
  bench/scene_folder.cpp
  bench/sweep.cpp
  bench/sweep_report.cpp
  bench/sweep_scene.cpp
  bench/thread_scaling.cpp)
target_link_libraries(raycast_bench_lib PUBLIC raycast_render PRIVATE raycast_command_line)
# The yardstick measures Embree through its own API, so it exists only where Embree does.
if(embree_FOUND)
  target_sources(raycast_bench_lib PRIVATE bench/embree_frames.cpp bench/yardstick.cpp)
  target_link_libraries(raycast_bench_lib PRIVATE embree)
endif()

add_executable(raycast_bench bench/bench_main.cpp)
target_link_libraries(raycast_bench PRIVATE raycast_bench_lib)

foreach(library IN ITEMS raycast_core raycast_shapes raycast_scene raycast_accel raycast_render raycast_viewer raycast_app
                         raycast_bench_lib)
  raycast_precompile_headers(${library})
endforeach()
