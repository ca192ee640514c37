#include "render/worker_pool.h"

namespace raycast {

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

WorkerPool& WorkerPool::shared() {
  static WorkerPool pool;
  return pool;
}

void WorkerPool::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || (job_ && taken_ < wanted_); });
    if (stopping_) return;
    ++taken_;
    const std::function<void()>& job = *job_;
    lock.unlock();
    job();
    lock.lock();
    ++finished_;
    done_.notify_all();
  }
}

void WorkerPool::run(int count, const std::function<void()>& job, const std::function<void()>& tick,
                     std::chrono::milliseconds tick_every) {
  std::lock_guard<std::mutex> one_run(run_mutex_);
  std::unique_lock<std::mutex> lock(mutex_);
  while (int(threads_.size()) < count) threads_.emplace_back([this] { work(); });
  job_ = &job;
  wanted_ = count;
  taken_ = finished_ = 0;
  wake_.notify_all();
  while (!done_.wait_for(lock, tick_every, [&] { return finished_ == wanted_; })) {
    if (!tick) continue;
    lock.unlock();
    tick();
    lock.lock();
  }
  job_ = nullptr;
  wanted_ = 0;
}

}  // namespace raycast
