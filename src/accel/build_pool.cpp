#include "accel/build_pool.h"

namespace raycast {

BuildPool::~BuildPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

BuildPool& BuildPool::shared() {
  static BuildPool pool;
  return pool;
}

void BuildPool::run(int count, const std::function<void(int)>& job) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (count <= 1 || busy_) {
    lock.unlock();
    for (int part = 0; part < count; ++part) job(part);
    return;
  }
  while (int(threads_.size()) < count - 1) {
    const int index = int(threads_.size()) + 1;
    threads_.emplace_back([this, index] { work(index); });
  }
  busy_ = true;
  job_ = &job;
  count_ = count;
  finished_ = 0;
  generation_.fetch_add(1, std::memory_order_release);
  lock.unlock();
  wake_.notify_all();
  job(0);
  lock.lock();
  done_.wait(lock, [&] { return finished_ == count - 1; });
  job_ = nullptr;
  busy_ = false;
}

void BuildPool::work(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    spin_while([&] { return generation_.load(std::memory_order_acquire) == seen; }, kBuildSpin);
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return stopping_ || generation_.load(std::memory_order_relaxed) != seen; });
    if (stopping_) return;
    seen = generation_.load(std::memory_order_relaxed);
    if (!job_ || index >= count_) continue;  // a job that wants fewer threads, or one already over
    const std::function<void(int)>& job = *job_;
    lock.unlock();
    job(index);
    lock.lock();
    if (++finished_ == count_ - 1) done_.notify_all();
  }
}

}  // namespace raycast
