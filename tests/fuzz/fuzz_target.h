// What each fuzz target defines, and how it says that a property failed. The same target runs
// under libFuzzer (clang) and under the replay driver (replay_main.cpp, any compiler).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

// libFuzzer's entry point: one input; returns 0.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace raycast {

// A property of the code under test that does not hold: an abort, which libFuzzer saves as a
// crash and the replay reports as a failure, with the property's words first.
inline void require_property(bool holds, const char* property) {
  if (holds) return;
  std::fprintf(stderr, "fuzz target: property failed: %s\n", property);
  std::abort();
}

}  // namespace raycast
