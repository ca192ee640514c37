# The libraries, lowest layer first: scene <- core <- gl <- viewer <- app, and the two programs;
# raycast_bench's own code is a library over core (raycast_bench_lib), which the tests link too.

# What a scene file becomes: math, image files, shapes, the .scn reader and the mesh loader. A
# library of its own because the fuzz targets (tests/fuzz) need only this much, and their clang
# build then compiles no accelerator or renderer.
add_library(raycast_scene STATIC
  core/atomic_file.cpp core/file_name_text.cpp core/folder_journal.cpp core/folder_lock.cpp core/numbered_folder.cpp
  core/output_folder.cpp core/writer_lease.cpp core/image_io.cpp core/image_memory.cpp core/memory_available.cpp
  core/image_size.cpp core/option_suggestion.cpp core/parse_number.cpp core/statistics.cpp
  shapes/shape.cpp shapes/sphere.cpp shapes/box.cpp shapes/cylinder.cpp shapes/triangle.cpp shapes/triangle_mesh.cpp
  scene/camera.cpp scene/camera_line.cpp scene/orientation.cpp scene/line_reader.cpp scene/not_a_scene.cpp scene/scene_file.cpp scene/mesh_loader.cpp scene/distinct_vertices.cpp scene/isolated_call.cpp scene/mesh_file_check.cpp scene/mesh_transfer.cpp scene/warning_tally.cpp)
target_include_directories(raycast_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# nlohmann-json is public: core/json_text.h, which app and bench write their JSON with, includes it.
target_link_libraries(raycast_scene PUBLIC raycast_options Eigen3::Eigen nlohmann_json::nlohmann_json
                                    PRIVATE assimp::assimp PkgConfig::STB)

# The renderer: accelerators and rendering over the scene. It includes no OpenGL header.
add_library(raycast_core STATIC
  accel/accel_kinds.cpp accel/packed_primitives.cpp accel/linear_list.cpp accel/bvh_build.cpp accel/bvh_wide.cpp accel/bvh.cpp accel/kdbvh.cpp accel/ray_minimizer.cpp
  render/colour_map.cpp render/cost_image.cpp render/frame.cpp render/frame_files.cpp render/renderer.cpp render/worker_pool.cpp render/timing.cpp render/timing_estimate.cpp render/timing_table.cpp render/orbit.cpp)
# Embree is optional: without Debian's libembree-dev, --accel embree says it is not built in.
find_package(embree 3 CONFIG QUIET)
if(embree_FOUND)
  target_sources(raycast_core PRIVATE accel/embree_accelerator.cpp)
  target_compile_definitions(raycast_core PUBLIC RAYCAST_HAVE_EMBREE)
  target_link_libraries(raycast_core PRIVATE embree)
  message(STATUS "raycast: Embree ${embree_VERSION} found: --accel embree is built in")
else()
  message(STATUS "raycast: Embree not found: --accel embree is not built in")
endif()
target_link_libraries(raycast_core PUBLIC raycast_scene Threads::Threads)

# Drawing with OpenGL: the display (texture + shaders + overlay), the headless contexts, GLEW.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(GLEW REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
add_library(raycast_gl STATIC gl/display.cpp gl/glew_init.cpp gl/headless_context.cpp)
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

# The window: its GL-free controller, keys, background jobs, overlay text and file watch (a library
# of their own, so that the ThreadSanitizer build tests the jobs without linking Mesa), and the
# GLUT window itself (the only file that includes GLUT).
add_library(raycast_session STATIC
  viewer/key_table.cpp viewer/render_job.cpp viewer/timing_job.cpp viewer/scene_job.cpp viewer/camera_turn.cpp viewer/box_lines.cpp
  viewer/overlay_text.cpp viewer/render_size.cpp viewer/window_scale.cpp viewer/schedule.cpp viewer/write_job.cpp viewer/viewer.cpp
  viewer/viewer_jobs.cpp viewer/viewer_actions.cpp viewer/viewer_view.cpp viewer/file_watch.cpp)
target_link_libraries(raycast_session PUBLIC raycast_core)
find_package(GLUT REQUIRED)
find_package(X11 REQUIRED)
add_library(raycast_viewer STATIC viewer/glut_window.cpp viewer/view_painter.cpp viewer/x_window_watch.cpp)
target_link_libraries(raycast_viewer PUBLIC raycast_session raycast_gl PRIVATE GLUT::GLUT X11::X11)

# The command line (read with CLI11) and its front-ends: options, --write, --time, --headless, progress bar.
add_library(raycast_app STATIC app/options.cpp app/interrupt.cpp app/progress_bar.cpp app/render_once.cpp app/thread_note.cpp app/batch.cpp app/fly.cpp app/headless_run.cpp)
target_link_libraries(raycast_app PUBLIC raycast_viewer PRIVATE CLI11::CLI11)

add_executable(raycast app/main.cpp)
target_link_libraries(raycast PRIVATE raycast_app)
target_compile_definitions(raycast PRIVATE RAYCAST_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/testscene.scn")

# The benchmark the report is made from: crossover sweeps and KdBVH statistics. No GL. A library
# under a thin main, so that the tests can call its option parser.
add_library(raycast_bench_lib STATIC
  bench/accel_compare.cpp bench/agreement.cpp bench/bench_options.cpp bench/bvh_stats.cpp bench/crossover.cpp
  bench/frame_trace.cpp bench/measured_build.cpp bench/memory_meter.cpp bench/memory_report.cpp bench/sweep.cpp
  bench/sweep_report.cpp bench/sweep_scene.cpp bench/thread_scaling.cpp)
target_link_libraries(raycast_bench_lib PUBLIC raycast_core PRIVATE CLI11::CLI11)

add_executable(raycast_bench bench/bench_main.cpp)
target_link_libraries(raycast_bench PRIVATE raycast_bench_lib)
