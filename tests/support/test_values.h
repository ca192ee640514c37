// Values several test files share. Each is defined here once: a folder's tests are compiled as
// one file (a unity build), where two files' definitions of one name would clash.
#pragma once

#include <chrono>
#include <string>

#include "core/sanitizers.h"

namespace raycast {

constexpr double kPi = 3.14159265358979323846;

// Real time a job may take before a test gives up on it: a loaded sanitizer build is slow, and a
// working job ends far sooner.
constexpr auto kJobDeadline = std::chrono::seconds(300);
constexpr double kJobDeadlineSeconds = std::chrono::duration<double>(kJobDeadline).count();

// A sanitizer build runs the code under test many times slower (ASan+UBSan some 10 to 20 times,
// TSan more): a test whose work is heavy only so that it is slow takes a smaller size there.
#ifdef RAYCAST_UNDER_SANITIZER
constexpr bool kSanitizerBuild = true;
#else
constexpr bool kSanitizerBuild = false;
#endif

// The rows of a slow frame, 64 wide, of many_spheres_scene with the linear list: some 3e8 sphere
// tests, or a quarter of them under a sanitizer, at about a nanosecond each (the list rules spheres
// out four at a time): some 0.4 s, long enough to be running still when a test's next key comes.
constexpr int kSlowFrameHeight = kSanitizerBuild ? 512 : 2048;

// tests/data: meshes and scenes the tests read.
inline const std::string kTestData = RAYCAST_TEST_DATA_DIR;

}  // namespace raycast
