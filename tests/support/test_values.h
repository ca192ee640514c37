// Values several test files share. Each is defined here once: a folder's tests are compiled as
// one file (a unity build), where two files' definitions of one name would clash.
#pragma once

#include <chrono>
#include <string>

namespace raycast {

constexpr double kPi = 3.14159265358979323846;

// Real time a job may take before a test gives up on it: a loaded sanitizer build is slow, and a
// working job ends far sooner.
constexpr auto kJobDeadline = std::chrono::seconds(300);
constexpr double kJobDeadlineSeconds = std::chrono::duration<double>(kJobDeadline).count();

// tests/data: meshes and scenes the tests read.
inline const std::string kTestData = RAYCAST_TEST_DATA_DIR;

}  // namespace raycast
