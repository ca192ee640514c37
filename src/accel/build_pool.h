// The threads the accelerators' builds share: started once, kept for the process, and spinning a
// while after each job before they sleep. A build hands its cores work several times in a few
// milliseconds (the shapes' bounds, the subtrees, the wide tree, the packing); a thread started
// or woken for each would wait for its core each time, and on a virtual machine a core that
// went idle even for a moment may take milliseconds to come back.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace raycast {

// One spin-wait step: the CPU's pause (SSE2's), which lets the core's other thread run.
inline void pause_core() {
#if defined(__SSE2__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Pauses the core while keep_waiting() holds, for at most limit: a thread whose wait is this
// short keeps its core awake rather than sleep and wait for it to come back. Between rounds of
// pauses it yields, so that on a core it shares with the thread it waits for (a busy machine)
// that thread runs meanwhile; on a core of its own, the yield returns at once.
template <typename KeepWaiting>
void spin_while(const KeepWaiting& keep_waiting, std::chrono::microseconds limit) {
  constexpr int kPausesPerYield = 64;
  const auto until = std::chrono::steady_clock::now() + limit;
  for (;;) {
    for (int pause = 0; pause < kPausesPerYield; ++pause) {
      if (!keep_waiting()) return;
      pause_core();
    }
    std::this_thread::yield();
    if (std::chrono::steady_clock::now() >= until) return;
  }
}

// How long a build's thread watches for more work before it sleeps: longer than the gaps between a
// build's jobs (and than the root's split, before the first subtree), short enough that an idle
// program soon leaves its cores alone.
constexpr std::chrono::milliseconds kBuildSpin{3};

class BuildPool {
 public:
  BuildPool() = default;
  ~BuildPool();
  BuildPool(const BuildPool&) = delete;
  BuildPool& operator=(const BuildPool&) = delete;

  static BuildPool& shared();

  // job(0), job(1), ... job(count - 1), each once: job(0) on the calling thread, the others on
  // the pool's threads at the same time; returns when every one has returned. job must not throw.
  // While the pool runs another caller's job (a build on another thread, or a job that itself
  // asks for one), the caller runs all of them itself, one after another.
  void run(int count, const std::function<void(int)>& job);

 private:
  void work(int index);  // a pool thread's life: wait for a job (spinning first), take its part

  std::mutex mutex_;                          // guards the members below but generation_
  std::condition_variable wake_;              // a job started, or the pool is stopping
  std::condition_variable done_;              // a pool thread finished its part
  std::atomic<std::uint64_t> generation_{0};  // jobs started so far: what the spinning threads watch
  const std::function<void(int)>* job_ = nullptr;
  int count_ = 0;     // parts of the running job, the caller's included
  int finished_ = 0;  // pool threads that have finished theirs
  bool busy_ = false;
  bool stopping_ = false;
  std::vector<std::thread> threads_;  // threads_[i] runs part i + 1
};

}  // namespace raycast
