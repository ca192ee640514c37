find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB RAYCAST_TEST_SOURCES CONFIGURE_DEPENDS *_test.cpp)
add_executable(raycast_tests test_main.cpp ${RAYCAST_TEST_SOURCES})
target_link_libraries(raycast_tests PRIVATE raycast_core Catch2::Catch2)
target_compile_definitions(raycast_tests PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYCAST_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RAYCAST_BINARY="$<TARGET_FILE:raycast>")
if(RAYCAST_SANITIZE)
  target_compile_definitions(raycast_tests PRIVATE RAYCAST_SANITIZE)
endif()
add_dependencies(raycast_tests raycast)
catch_discover_tests(raycast_tests)

# GCC 12 warns inside libstdc++'s <regex>, which catch.hpp's runner instantiates, when the
# sanitizers are on: a false positive in system headers, not in our code.
set_source_files_properties(test_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
