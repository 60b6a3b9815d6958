#include "model/stroke_queue.hpp"

namespace lwv::studio {

StrokeQueue::StrokeQueue(Handlers handlers) : handlers_(std::move(handlers)), worker_([this] { run(); }) {}

StrokeQueue::~StrokeQueue() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void StrokeQueue::push(Job job) {
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
}

void StrokeQueue::begin(const kernel::ToolOperation& tool) { push({Kind::Begin, tool, {}}); }

void StrokeQueue::add(const lwv::PixelPoint& point) {
  {
    std::lock_guard lock(mutex_);
    if (!jobs_.empty() && jobs_.back().kind == Kind::Add) {  // not started yet: the point joins its batch
      jobs_.back().points.push_back(point);
      return;
    }
    jobs_.push_back({Kind::Add, {}, {point}});
  }
  wake_.notify_one();
}

void StrokeQueue::finish() { push({Kind::Finish, {}, {}}); }
void StrokeQueue::cancel() { push({Kind::Cancel, {}, {}}); }

void StrokeQueue::waitUntilIdle() {
  std::unique_lock lock(mutex_);
  drained_.wait(lock, [this] { return jobs_.empty() && !running_; });
}

bool StrokeQueue::idle() {
  std::lock_guard lock(mutex_);
  return jobs_.empty() && !running_;
}

std::size_t StrokeQueue::batches() {
  std::lock_guard lock(mutex_);
  return batches_;
}

void StrokeQueue::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
    if (jobs_.empty()) return;  // stopping, and everything handed over has run
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    running_ = true;
    if (job.kind == Kind::Add) ++batches_;
    lock.unlock();
    switch (job.kind) {  // the handlers report their own errors: nothing escapes to the thread
      case Kind::Begin: handlers_.begin(job.tool); break;
      case Kind::Add: handlers_.add(job.points); break;
      case Kind::Finish: handlers_.finish(); break;
      case Kind::Cancel: handlers_.cancel(); break;
    }
    lock.lock();
    running_ = false;
    if (jobs_.empty()) drained_.notify_all();
  }
}

}  // namespace lwv::studio
