// The child-process runner that mesh loading goes through: what the work produces comes back
// whole, and every way the work can fail (an exception, a crash, an abort, a hang, running out
// of memory) becomes an error with a message, while this process carries on.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

#include "core/sanitizers.h"
#include "scene/isolated_call.h"

using namespace raycast;

namespace {

std::string failure_of(const std::function<void(std::string&)>& work, const IsolationLimits& limits = {}) {
  try {
    call_isolated(work, limits);
  } catch (const IsolatedCallError& error) {
    return error.what();
  }
  return "(no failure)";
}

}  // namespace

TEST_CASE("Isolated call: the child's bytes come back whole, more than a pipe holds at once", "[isolation]") {
  std::string expected;
  for (int i = 0; i < 300000; ++i) expected += char('a' + i % 26) + std::to_string(i % 7);
  REQUIRE(expected.size() > 4 * 65536);
  const std::string answer = call_isolated([&](std::string& out) { out += expected; }, {});
  CHECK(answer == expected);
  CHECK(call_isolated([](std::string&) {}, {}).empty());
}

TEST_CASE("Isolated call: an exception in the child comes back as its message", "[isolation]") {
  CHECK(failure_of([](std::string&) { throw std::runtime_error("the file says 7 vertices, has 3"); }) ==
        "the file says 7 vertices, has 3");
  CHECK(failure_of([](std::string&) { throw std::bad_alloc(); }).find("needs more memory than the") !=
        std::string::npos);
}

TEST_CASE("Isolated call: a crash or an abort in the child is named, and this process goes on", "[isolation]") {
  CHECK(failure_of([](std::string&) { std::raise(SIGSEGV); }) == "it crashed (segmentation fault)");
  CHECK(failure_of([](std::string&) { std::abort(); }) == "it aborted (a failed assertion in the reader)");
  CHECK(failure_of([](std::string& out) {
          out = "half an answer";
          std::_Exit(9);
        }) == "it ended without an answer (exit status 9)");
}

TEST_CASE("Isolated call: a child that never finishes is stopped at the time limit", "[isolation]") {
  IsolationLimits limits;
  limits.seconds = 0.5;
  const auto start = std::chrono::steady_clock::now();
  CHECK(failure_of(
            [](std::string&) {
              for (volatile bool forever = true; forever;) {
              }
            },
            limits) == "it did not finish within 0.5 s");
  // Killed at the limit, not left to run: well within the few seconds a user may wait.
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
}

#if !defined(RAYCAST_UNDER_ASAN)  // AddressSanitizer needs an unlimited address space: no limit there
TEST_CASE("Isolated call: the child cannot allocate beyond its memory limit", "[isolation]") {
  IsolationLimits limits;
  limits.address_space_bytes = std::uint64_t(256) << 20;
  const std::string failure = failure_of(
      [](std::string& out) {
        std::string huge(std::size_t(1) << 30, 'x');  // 1 GB: four times the limit
        out = huge.substr(0, 1);
      },
      limits);
  CHECK(failure == "it needs more memory than the 0.3 GB it may use");
}
#endif
