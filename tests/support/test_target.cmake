# How a Catch2 test program is compiled, for tests/ and tests/tsan/ alike: the settings that make
# the test command's builds fast without changing what a test checks.
#
#   raycast_test_target(TARGET [MORE PRECOMPILED HEADERS...])
#
# - Each folder's test files compile as one file (a unity build): Catch's and Eigen's templates
#   are instantiated once a folder, not once a file, which takes a third of the time. A name in a
#   test file's anonymous namespace must therefore be unique in its folder; what several files
#   need lives in support/. RAYCAST_UNITY_TESTS=OFF compiles every file on its own.
# - The tests' own code at -O1 whatever the build type (the code under test keeps the build's):
#   -O3 took twice as long to compile and sped up only the tests' glue. Not -O0, nor Catch's
#   main without the sanitizers: the linker keeps one copy of each inline function (Eigen's, the
#   standard library's), often the tests' own, and the code under test would call it unoptimised
#   (some ten times slower) or unchecked.
# - CATCH_CONFIG_FAST_COMPILE: an assertion's expression is not wrapped in a try block of its
#   own; an exception it throws still fails its test case, which Catch runs in one.
# - Catch's main (support/test_main.cpp, the whole of Catch) compiled once, on its own.
function(raycast_test_target target)
  get_target_property(sources ${target} SOURCES)
  foreach(source IN LISTS sources)
    if(source MATCHES "support/test_main.cpp$")
      set(main ${source})
    elseif(RAYCAST_UNITY_TESTS)
      get_filename_component(folder ${source} DIRECTORY)
      get_filename_component(folder ${folder} NAME)
      set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES UNITY_GROUP ${folder})
    endif()
  endforeach()
  if(RAYCAST_UNITY_TESTS)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  endif()
  target_compile_options(${target} PRIVATE -O1)
  target_compile_definitions(${target} PRIVATE CATCH_CONFIG_FAST_COMPILE)
  raycast_precompile_headers(${target} <catch2/catch.hpp> ${ARGN})
  # Catch's main defines CATCH_CONFIG_RUNNER before it includes catch.hpp, so it parses its own.
  # GCC 12 warns inside libstdc++'s <regex>, which Catch's runner instantiates: a false positive.
  set_source_files_properties(${main} TARGET_DIRECTORY ${target} PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                              SKIP_UNITY_BUILD_INCLUSION ON)
  set_property(SOURCE ${main} TARGET_DIRECTORY ${target} APPEND PROPERTY COMPILE_OPTIONS
                                                                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endfunction()
