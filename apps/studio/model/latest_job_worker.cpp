#include "model/latest_job_worker.hpp"

namespace lwv::studio {

LatestJobWorker::LatestJobWorker() : thread_([this] { run(); }) {}

LatestJobWorker::~LatestJobWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    waiting_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void LatestJobWorker::post(std::function<void()> job) {
  {
    std::lock_guard lock(mutex_);
    waiting_ = std::move(job);
  }
  wake_.notify_all();
}

void LatestJobWorker::waitUntilIdle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !busy_ && !waiting_; });
}

void LatestJobWorker::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || waiting_.has_value(); });
    if (stopping_) break;
    std::function<void()> job = std::move(*waiting_);
    waiting_.reset();
    busy_ = true;
    lock.unlock();
    try {
      job();  // (jobs report their own errors to the GUI thread)
    } catch (...) {
      // One that escapes is dropped: a panel left without its histogram, not a program ended.
    }
    lock.lock();
    busy_ = false;
    idle_.notify_all();
  }
  busy_ = false;
  idle_.notify_all();
}

}  // namespace lwv::studio
