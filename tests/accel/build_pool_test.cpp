// The build pool and in_pieces: every part run once, the parts side by side, a second caller or a
// job's own call run by the caller, pieces that cover the range, and a piece's exception thrown
// back to the caller. Also in the ThreadSanitizer build (tests/tsan).
#include <catch2/catch.hpp>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "accel/build_pool.h"
#include "accel/build_threads.h"

using namespace raycast;

namespace {

// Each part of a job of count parts, how many times it ran.
std::vector<int> run_counting(BuildPool& pool, int count) {
  std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));  // value-initialised: zero
  pool.run(count, [&](int part) { ++runs[std::size_t(part)]; });
  std::vector<int> out;
  for (const std::atomic<int>& r : runs) out.push_back(r.load());
  return out;
}

}  // namespace

TEST_CASE("Build pool: every part of a job runs once, the first on the caller, the others beside it",
          "[accel][build_pool]") {
  BuildPool pool;
  constexpr int kParts = 4;
  std::mutex mutex;
  std::set<std::thread::id> threads;
  std::thread::id first_part;
  std::atomic<int> inside{0}, most_inside{0};
  pool.run(kParts, [&](int part) {
    const int now = ++inside;
    for (int seen = most_inside.load(); now > seen && !most_inside.compare_exchange_weak(seen, now);) {
    }
    // Each part waits (at most a second) for all to be inside at once: they run side by side.
    for (int spin = 0; spin < 1000 && most_inside.load() < kParts; ++spin)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const std::lock_guard<std::mutex> lock(mutex);
    threads.insert(std::this_thread::get_id());
    if (part == 0) first_part = std::this_thread::get_id();
    --inside;
  });
  CHECK(most_inside.load() == kParts);
  CHECK(threads.size() == std::size_t(kParts));
  CHECK(first_part == std::this_thread::get_id());
}

TEST_CASE("Build pool: a thousand jobs of any size, one after another, run each part exactly once",
          "[accel][build_pool]") {
  BuildPool pool;
  for (int job = 0; job < 1000; ++job) {
    const int count = 1 + job % 5;
    const std::vector<int> runs = run_counting(pool, count);
    INFO("job " << job);
    REQUIRE(runs == std::vector<int>(std::size_t(count), 1));
  }
}

TEST_CASE("Build pool: two callers at once, and a job that asks for a job itself, all finish", "[accel][build_pool]") {
  BuildPool pool;
  std::vector<int> first, second;
  std::thread other([&] {
    for (int i = 0; i < 200; ++i) second = run_counting(pool, 3);
  });
  for (int i = 0; i < 200; ++i) first = run_counting(pool, 3);
  other.join();
  CHECK(first == std::vector<int>{1, 1, 1});
  CHECK(second == std::vector<int>{1, 1, 1});

  std::atomic<int> inner{0};
  pool.run(2, [&](int) { pool.run(3, [&](int) { ++inner; }); });
  CHECK(inner.load() == 6);
}

TEST_CASE("in_pieces: the pieces cover the range once, in order, and a piece's exception reaches the caller",
          "[accel][build_pool]") {
  for (std::size_t pieces : {std::size_t(1), std::size_t(2), std::size_t(3), std::size_t(7)}) {
    std::vector<std::pair<std::size_t, std::size_t>> bounds(pieces);
    in_pieces(1000, pieces, [&](std::size_t piece, std::size_t begin, std::size_t end) {
      bounds[piece] = {begin, end};
    });
    INFO(pieces << " pieces");
    CHECK(bounds.front().first == 0);
    CHECK(bounds.back().second == 1000);
    for (std::size_t piece = 1; piece < pieces; ++piece) CHECK(bounds[piece].first == bounds[piece - 1].second);
  }
  CHECK_THROWS_AS(in_pieces(100, 2,
                            [](std::size_t piece, std::size_t, std::size_t) {
                              if (piece == 1) throw std::runtime_error("piece 1");
                            }),
                  std::runtime_error);
}
