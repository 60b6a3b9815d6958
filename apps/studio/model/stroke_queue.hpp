// Paint strokes off the GUI thread. The view hands each point over as it arrives (nothing per move
// is computed on the GUI thread, so no move is lost or delayed); one worker thread runs the jobs
// in order, and the points that arrived while it was busy are taken together as one batch
// (coalesced: one frame per batch, never a dropped point). What a job does is the owner's
// (StudioDocument: the kernel's ToolStroke under the document's lock).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <lwv/image.hpp>

#include "session/session.hpp"

namespace lwv::studio {

class StrokeQueue {
 public:
  using Points = std::vector<lwv::PixelPoint>;
  /// Run on the worker thread, one at a time, in the order the calls were made.
  struct Handlers {
    std::function<void(const kernel::ToolOperation& tool)> begin;
    std::function<void(const Points& batch)> add;
    std::function<void()> finish;
    std::function<void()> cancel;
  };

  explicit StrokeQueue(Handlers handlers);
  /// Runs what was handed over, then stops the worker.
  ~StrokeQueue();
  StrokeQueue(const StrokeQueue&) = delete;
  StrokeQueue& operator=(const StrokeQueue&) = delete;

  void begin(const kernel::ToolOperation& tool);
  void add(const lwv::PixelPoint& point);
  void finish();
  void cancel();
  /// Blocks until every job handed over has run (before the caller reads what they changed).
  void waitUntilIdle();
  bool idle();
  /// How many batches the points came in so far (tests: coalescing happened).
  std::size_t batches();

 private:
  enum class Kind { Begin, Add, Finish, Cancel };
  struct Job {
    Kind kind;
    kernel::ToolOperation tool;     // Begin
    Points points;                  // Add: every point handed over since the previous job
  };
  void push(Job job);
  void run();

  Handlers handlers_;
  std::mutex mutex_;
  std::condition_variable wake_, drained_;
  std::deque<Job> jobs_;
  bool running_ = false;  // a job is being run
  bool stop_ = false;
  std::size_t batches_ = 0;
  std::thread worker_;  // last: started once the rest exists
};

}  // namespace lwv::studio
