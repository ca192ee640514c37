# The tests of the code that runs on several threads, in a ThreadSanitizer build of their own
# (RAYCAST_TSAN, scripts/test's build-tsan/): the worker pool, the window's render and timing
# jobs, its controller and its file watch, and the accelerators, whose BVH is built and packed
# on every core. None of them links GL (Mesa's own races are not ours to find), and nothing else is
# built here.
find_package(Catch2 2 REQUIRED)
include(../support/test_target.cmake)

# A target_clones function (the SIMD paths of src/accel) is picked by a resolver that runs while
# the program is being loaded, before the TSan runtime has started, and GCC puts TSan's
# function-entry hook in it too: the program dies before main. The files with clones go without
# those hooks; their memory accesses are still checked, only their frames are missing from the
# stacks of a report. Found by their text, so that a new file with clones is not missed.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # clang builds no clones (src/core/simd_clones.h)
  file(GLOB_RECURSE sources ${PROJECT_SOURCE_DIR}/src/*.cpp)
  foreach(source IN LISTS sources)
    file(STRINGS ${source} clones REGEX "target_clones|RAYCAST_SIMD_CLONES")
    if(clones)
      set_source_files_properties(${source} DIRECTORY ${PROJECT_SOURCE_DIR}/src
                                  PROPERTIES COMPILE_OPTIONS --param=tsan-instrument-func-entry-exit=0)
    endif()
  endforeach()
endif()

add_executable(raycast_tsan_tests
  ../accel/accelerator_test.cpp
  ../accel/build_pool_test.cpp
  ../accel/bvh_test.cpp
  ../accel/bvh_wide_test.cpp
  ../accel/packed_primitives_test.cpp
  ../render/worker_pool_test.cpp
  ../viewer/file_watch_test.cpp
  ../viewer/pass_label_test.cpp
  ../viewer/render_job_test.cpp
  ../viewer/schedule_test.cpp
  ../viewer/timing_job_test.cpp
  ../viewer/viewer_monkey_test.cpp
  ../viewer/viewer_test.cpp
  ../viewer/viewer_watch_test.cpp)
target_link_libraries(raycast_tsan_tests PRIVATE raycast_viewer Catch2::Catch2)
target_include_directories(raycast_tsan_tests PRIVATE ../support)
target_compile_definitions(raycast_tsan_tests PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAYCAST_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
raycast_test_target(raycast_tsan_tests)
