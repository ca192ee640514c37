# The renderer library: everything but the window. It includes no OpenGL header.
add_library(raycast_core STATIC
  core/atomic_file.cpp core/image_io.cpp core/json_writer.cpp
  shapes/shape.cpp shapes/sphere.cpp shapes/box.cpp shapes/cylinder.cpp shapes/triangle.cpp
  accel/linear_list.cpp accel/kdbvh.cpp accel/ray_minimizer.cpp accel/make_accelerator.cpp
  scene/camera.cpp scene/orientation.cpp scene/scene_tokens.cpp scene/scene_file.cpp scene/mesh_loader.cpp
  render/frame.cpp render/frame_files.cpp render/renderer.cpp render/timing.cpp)
target_include_directories(raycast_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raycast_core PUBLIC raycast_options Eigen3::Eigen Threads::Threads
                                   PRIVATE assimp::assimp PkgConfig::STB)

# The application's logic without GL: options, batch runs, the key handler, the render job.
add_library(raycast_cli STATIC
  app/options.cpp app/progress_bar.cpp app/batch.cpp app/viewer_state.cpp app/render_job.cpp
  app/camera_turn.cpp app/overlay_text.cpp)
target_link_libraries(raycast_cli PUBLIC raycast_core)

# Drawing: the display module (texture + shaders + overlay) and the headless contexts.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(GLEW REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
add_library(raycast_gl STATIC app/display.cpp app/headless_context.cpp app/headless_run.cpp)
target_link_libraries(raycast_gl PUBLIC raycast_cli GLEW::GLEW PRIVATE PkgConfig::STB)
if(OSMESA_FOUND)
  target_sources(raycast_gl PRIVATE app/osmesa_context.cpp app/glew_osmesa.cpp)
  target_compile_definitions(raycast_gl PUBLIC RAYCAST_HAVE_OSMESA)
  # OSMesa before libGL, so that its gl* entry points are the ones a headless frame calls.
  target_link_libraries(raycast_gl PUBLIC PkgConfig::OSMESA)
endif()
if(EGL_FOUND)
  target_sources(raycast_gl PRIVATE app/egl_context.cpp)
  target_compile_definitions(raycast_gl PUBLIC RAYCAST_HAVE_EGL)
  target_link_libraries(raycast_gl PUBLIC PkgConfig::EGL)
endif()
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
  message(FATAL_ERROR "raycast needs OSMesa (libosmesa6-dev) or EGL (libegl-dev) for --headless")
endif()
target_link_libraries(raycast_gl PUBLIC OpenGL::GL)

# The executable: main and the GLUT window (the only file that includes GLUT).
find_package(GLUT REQUIRED)
find_package(X11 REQUIRED)
add_executable(raycast app/main.cpp app/viewer.cpp app/viewer_session.cpp)
target_link_libraries(raycast PRIVATE raycast_gl GLUT::GLUT X11::X11)
target_compile_definitions(raycast PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYCAST_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/testscene.scn")
target_compile_definitions(raycast_gl PRIVATE RAYCAST_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")

# The benchmark the report is made from: crossover sweeps and KdBVH statistics. No GL.
add_executable(raycast_bench
  bench/bench_main.cpp bench/bench_options.cpp bench/bvh_stats.cpp bench/crossover.cpp bench/frame_trace.cpp bench/json_fields.cpp bench/statistics.cpp bench/sweep.cpp bench/sweep_report.cpp bench/sweep_scene.cpp)
target_link_libraries(raycast_bench PRIVATE raycast_core)
