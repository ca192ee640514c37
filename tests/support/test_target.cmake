# How a Catch2 test program is compiled and run, for tests/ and tests/tsan/ alike: the settings
# that make the test command fast without changing what a test checks.
#
#   raycast_test_target(TARGET [MORE PRECOMPILED HEADERS...])
#
# - Each folder's test files compile as one file (a unity build): Catch's and Eigen's templates
#   are instantiated once a folder, not once a file, which takes a third of the time. A name in a
#   test file's anonymous namespace must therefore be unique in its folder; what several files
#   need lives in support/. RAYCAST_UNITY_TESTS=OFF compiles every file on its own.
# - The tests' own code at -O0 whatever the build type; the code under test keeps the build's.
#   Optimising the tests took two to three times as long to compile and sped up only their glue.
#   The libraries under test are linked first, whole: the linker keeps the first copy it meets of
#   each inline function (Eigen's, the standard library's), and the code under test is then
#   always given its own, compiled as it ships, never a test's unoptimised or unchecked one.
# - CATCH_CONFIG_FAST_COMPILE: an assertion's expression is not wrapped in a try block of its
#   own; an exception it throws still fails its test case, which Catch runs in one.
# - Catch itself, and its main, is Debian's library, compiled once by Debian (Catch2WithMain).
# - One CTest entry per test file, which runs that file's test cases in one process (their tag
#   [#FILE], from -#): starting the program costs more than most test cases (0.3 s under ASan,
#   its GL, Assimp and Embree libraries), and a file's cases are what one changes together.
#   --warn NoTests fails an entry that matches no test case instead of passing having run nothing.

# The static libraries of raycast that TARGET links, directly or through another, in link order.
function(raycast_static_libraries out target)
  set(found)
  get_target_property(direct ${target} LINK_LIBRARIES)
  foreach(library IN LISTS direct)
    if(TARGET ${library} AND library MATCHES "^raycast_")
      get_target_property(type ${library} TYPE)
      if(type STREQUAL "STATIC_LIBRARY")
        list(APPEND found ${library})
      endif()
      raycast_static_libraries(deeper ${library})
      list(APPEND found ${deeper})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES found)
  set(${out} ${found} PARENT_SCOPE)
endfunction()

function(raycast_test_target target)
  get_target_property(sources ${target} SOURCES)
  foreach(source IN LISTS sources)
    get_filename_component(folder ${source} DIRECTORY)
    get_filename_component(folder ${folder} NAME)
    get_filename_component(stem ${source} NAME_WE)
    if(RAYCAST_UNITY_TESTS)
      set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES UNITY_GROUP ${folder})
    endif()
    add_test(NAME ${folder}/${stem} COMMAND ${target} "-#" "[#${stem}]" --warn NoTests)
  endforeach()
  if(RAYCAST_UNITY_TESTS)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  endif()
  target_compile_options(${target} PRIVATE -O0)
  raycast_static_libraries(libraries ${target})
  list(TRANSFORM libraries REPLACE ".+" "$<TARGET_FILE:\\0>")
  list(JOIN libraries " " libraries)
  target_link_options(${target} PRIVATE "SHELL:-Wl,--whole-archive ${libraries} -Wl,--no-whole-archive")
  target_link_libraries(${target} PRIVATE Catch2::Catch2WithMain)
  target_compile_definitions(${target} PRIVATE CATCH_CONFIG_FAST_COMPILE)
  raycast_precompile_headers(${target} <catch2/catch.hpp> ${ARGN})
endfunction()
