// The render threads, started once and kept: a pass hands the same job to several of them and
// waits, so no thread is started per frame (the window renders many frames a second).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace raycast {

class WorkerPool {
 public:
  WorkerPool() = default;
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Runs job on count threads of the pool at once (starting more threads the first time more
  // are asked for) and returns when every one has returned. While waiting, the calling thread
  // runs tick about every tick_every. One run at a time: a second caller waits for the first.
  void run(int count, const std::function<void()>& job, const std::function<void()>& tick,
           std::chrono::milliseconds tick_every);

  static WorkerPool& shared();  // the one pool the renderer uses

 private:
  void work();  // a pool thread's life: wait for a run, take a share of it, repeat

  std::mutex run_mutex_;                        // one run at a time
  std::mutex mutex_;                            // guards the members below
  std::condition_variable wake_;                // a run started, or the pool is stopping
  std::condition_variable done_;                // a share of the run finished
  const std::function<void()>* job_ = nullptr;  // the running job
  int wanted_ = 0;                              // threads the running job asked for
  int taken_ = 0;                               // shares handed out
  int finished_ = 0;                            // shares returned
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace raycast
