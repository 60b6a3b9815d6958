// One worker thread that runs the newest job handed to it: a job posted while another waits
// replaces it (the selection changed again before the histogram of the last one began), the one
// running finishes. For work a panel recomputes per bundle or per selection — long enough to stall
// the GUI thread (issue 27: never > 30 ms), short enough not to need cancelling mid-way.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace lwv::studio {

class LatestJobWorker {
 public:
  LatestJobWorker();
  /// Waits for the job running (not for one waiting: it is dropped) and joins the thread.
  ~LatestJobWorker();
  LatestJobWorker(const LatestJobWorker&) = delete;
  LatestJobWorker& operator=(const LatestJobWorker&) = delete;

  /// Runs `job` on the worker once the one running is done, replacing any job still waiting.
  void post(std::function<void()> job);
  /// Blocks until nothing runs or waits (tests).
  void waitUntilIdle();

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<std::function<void()>> waiting_;
  bool busy_ = false, stopping_ = false;
  std::thread thread_;  // last: started once the rest exists
};

}  // namespace lwv::studio
