// The renderer's thread pool: a run's job really runs on that many threads at once, the caller
// ticks while it waits, and later runs reuse the same threads instead of starting new ones.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include "render/worker_pool.h"

using namespace raycast;

namespace {

// Runs count shares that each wait until all count have started (so they must run at once),
// and returns the threads they ran on.
std::set<std::thread::id> run_together(WorkerPool& pool, int count, int& ticks) {
  std::atomic<int> started{0};
  std::mutex mutex;
  std::set<std::thread::id> ids;
  const std::function<void()> job = [&] {
    ++started;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (started.load() < count && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // long enough for the caller to tick
    std::lock_guard<std::mutex> lock(mutex);
    ids.insert(std::this_thread::get_id());
  };
  pool.run(
      count, job, [&] { ++ticks; }, std::chrono::milliseconds(2));
  REQUIRE(started.load() == count);
  return ids;
}

}  // namespace

TEST_CASE("Worker pool: a job runs on that many threads at once, and the caller ticks meanwhile", "[render][pool]") {
  WorkerPool pool;
  int ticks = 0;
  const std::set<std::thread::id> ids = run_together(pool, 3, ticks);
  CHECK(ids.size() == 3);
  CHECK(ids.count(std::this_thread::get_id()) == 0);  // pool threads, not the caller
  CHECK(ticks > 0);
}

TEST_CASE("Worker pool: later runs reuse the threads of earlier ones", "[render][pool]") {
  WorkerPool pool;
  int ticks = 0;
  const std::set<std::thread::id> first = run_together(pool, 2, ticks);
  for (int run = 0; run < 5; ++run) {
    const std::set<std::thread::id> again = run_together(pool, 2, ticks);
    for (const std::thread::id& id : again) CHECK(first.count(id) == 1);
  }
  // Asking for more starts only the missing ones; the earlier two are among the three.
  const std::set<std::thread::id> more = run_together(pool, 3, ticks);
  CHECK(more.size() == 3);
  for (const std::thread::id& id : first) CHECK(more.count(id) == 1);
}
