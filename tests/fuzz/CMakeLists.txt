# The fuzz targets of the scene reader, the mesh loader and the mesh decoding, in two ways:
# - a replay driver per target runs every seed once (the corpus and every fixture), as a CTest
#   test, in any build;
# - with RAYCAST_FUZZ (the ASan+UBSan build, clang): the libFuzzer binaries instead, and a CTest
#   test per target that fuzzes it, from the same seeds, and fails on any finding (fuzz.sh run,
#   by hand, fuzzes longer; see tests/README.md).
# fuzz.sh holds each target's seeds (scenes/, tests/data/, corpus/), and runs both.
add_library(raycast_fuzz_support STATIC scratch_file.cpp)
target_link_libraries(raycast_fuzz_support PUBLIC raycast_scene)
target_include_directories(raycast_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(raycast_fuzz_support PUBLIC RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Seconds of fuzzing per target in the test command, which runs two at a time (one per core).
# The decoding's coverage stops growing within seconds (it is a few dozen branches).
set(fuzz_targets scene_file mesh_file mesh_transfer)
set(fuzz_seconds 30 30 10)

if(RAYCAST_FUZZ)
  foreach(target seconds IN ZIP_LISTS fuzz_targets fuzz_seconds)
    add_executable(fuzz_${target} ${target}_target.cpp)
    target_link_libraries(fuzz_${target} PRIVATE raycast_fuzz_support)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    if(NOT target STREQUAL "mesh_transfer")  # the targets whose mesh loader forks
      target_sources(fuzz_${target} PRIVATE child_forgets_fuzzer.cpp)
    endif()
    add_test(NAME fuzz_${target}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.sh run $<TARGET_FILE:fuzz_${target}> ${seconds})
    math(EXPR timeout "${seconds} + 120")
    set_tests_properties(fuzz_${target} PROPERTIES TIMEOUT ${timeout} LABELS fuzz)
  endforeach()
  # The libFuzzer binaries alone, to fuzz by hand.
  add_custom_target(raycast_fuzzers)
  foreach(target IN LISTS fuzz_targets)
    add_dependencies(raycast_fuzzers fuzz_${target})
  endforeach()
else()
  add_library(raycast_fuzz_replay OBJECT replay_main.cpp)
  foreach(target IN LISTS fuzz_targets)
    add_executable(replay_${target} ${target}_target.cpp $<TARGET_OBJECTS:raycast_fuzz_replay>)
    target_link_libraries(replay_${target} PRIVATE raycast_fuzz_support)
    add_test(NAME fuzz_replay_${target}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.sh replay $<TARGET_FILE:replay_${target}>)
    set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endforeach()
endif()
