cmake_minimum_required(VERSION 3.25)
project(raycast VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RAYCAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAYCAST_TSAN "Build with ThreadSanitizer; the tests are then only the threads' tests (tests/tsan)" OFF)
option(RAYCAST_FUZZ "In the ASan+UBSan build (clang), the fuzz targets with libFuzzer (tests/fuzz)" OFF)
option(RAYCAST_BUILD_TESTS "Build the Catch2 tests" ON)
option(RAYCAST_WERROR "Treat warnings as errors (the test command's builds)" OFF)
option(RAYCAST_PRECOMPILE_HEADERS "Parse Eigen's and Catch's headers once a library, not once a file" ON)
option(RAYCAST_UNITY_TESTS "Compile each folder of tests as one file (tests/support/test_target.cmake)" ON)

# Each sanitizer build is a build folder of its own (scripts/test): their runtimes cannot share a
# process, and a build with two of them would test neither the way its tests expect.
if(RAYCAST_SANITIZE AND RAYCAST_TSAN)
  message(FATAL_ERROR "RAYCAST_SANITIZE and RAYCAST_TSAN are on together: choose one, in a build folder of its own "
                      "(scripts/test makes build-sanitize/ and build-tsan/)")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Warnings for everything we compile; the sanitizers, when asked, for everything we link.
add_library(raycast_options INTERFACE)
# -ffp-contract=off: a multiply-add fused on one code path and not on another would give the
# same triangle two different t's (see src/shapes/triangle_kernel.h).
target_compile_options(raycast_options INTERFACE -Wall -Wextra -Wshadow -ffp-contract=off)
if(RAYCAST_WERROR)
  target_compile_options(raycast_options INTERFACE -Werror)
endif()
if(RAYCAST_SANITIZE)
  target_compile_options(raycast_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                   -fno-omit-frame-pointer)
  target_link_options(raycast_options INTERFACE -fsanitize=address,undefined)
endif()
if(RAYCAST_TSAN)
  target_compile_definitions(raycast_options INTERFACE RAYCAST_TSAN)
  target_compile_options(raycast_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(raycast_options INTERFACE -fsanitize=thread)
endif()
# libFuzzer joins the ASan+UBSan build, whose sanitizers it runs under; it needs clang.
if(RAYCAST_FUZZ AND (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT RAYCAST_SANITIZE))
  message(FATAL_ERROR "RAYCAST_FUZZ is a part of the ASan+UBSan build, with clang (libFuzzer): configure with "
                      "-DRAYCAST_SANITIZE=ON -DCMAKE_CXX_COMPILER=clang++")
endif()

# libFuzzer's coverage goes in the code that the fuzz targets read (tests/fuzz): the scene reader,
# the mesh loader and the parsing they share. Not in the shapes, whose intersections the other
# tests run millions of times, nor in the rest: coverage everywhere made the build a fifth slower.
set(raycast_fuzzed_libraries raycast_core raycast_scene)

# Eigen's headers (and Catch's, in a test) take most of a file's compile time: with this, they
# are parsed once, into a precompiled header that every library of src/ shares (raycast_core's),
# or, given more headers (a test's), into one of the target's own. The headers a file includes
# are still the ones it names; these come first in every file of the target. A header is shared
# only by libraries compiled alike, so with RAYCAST_FUZZ those without coverage share accel's.
function(raycast_precompile_headers target)
  if(NOT RAYCAST_PRECOMPILE_HEADERS)
    return()
  endif()
  set(owner raycast_core)
  if(RAYCAST_FUZZ AND NOT target IN_LIST raycast_fuzzed_libraries)
    set(owner raycast_accel)
  endif()
  if(ARGN OR target STREQUAL owner)
    target_precompile_headers(${target} PRIVATE <Eigen/Core> <Eigen/Geometry> <algorithm> <memory> <optional>
                                                <string> <vector> ${ARGN})
  else()
    target_precompile_headers(${target} REUSE_FROM ${owner})
  endif()
endfunction()

add_subdirectory(src)

if(RAYCAST_FUZZ)
  foreach(library IN LISTS raycast_fuzzed_libraries)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()

# The ThreadSanitizer build is a third build folder beside the Release and the ASan+UBSan ones
# (scripts/test): it builds and tests only its own part.
if(RAYCAST_BUILD_TESTS)
  enable_testing()
  if(RAYCAST_TSAN)
    add_subdirectory(tests/tsan)
  else()
    add_subdirectory(tests)
  endif()
endif()
