// A session replayed on a worker thread (File ▸ Load session, autosave recovery): the window stays
// live, shows which operation is replaying, and Cancel stops it before the next operation. The
// replay is made on a fresh document (StudioDocument::replayJob) and handed back whole, so a
// cancelled or failed replay changes nothing.
#pragma once

#include <QObject>
#include <QString>

#include <atomic>
#include <mutex>
#include <optional>
#include <thread>

#include "model/studio_document.hpp"

namespace lwv::studio {

class ReplayTask : public QObject {
  Q_OBJECT

 public:
  using Job = std::function<StudioDocument::Replay(const std::function<void(std::size_t, std::size_t)>&)>;

  explicit ReplayTask(QObject* parent = nullptr) : QObject(parent) {}
  /// Cancels a replay still running and waits for it to stop.
  ~ReplayTask() override;

  /// Starts `job` on a worker thread (one at a time: false if one is running).
  bool start(Job job);
  /// Asks the replay to stop before its next operation; cancelled() follows.
  void cancel() { cancel_ = true; }
  bool running() const { return running_; }
  /// The finished replay, once succeeded() was emitted (taken once).
  StudioDocument::Replay takeResult();

 signals:
  /// Before operation `done` of `count` (GUI thread).
  void progress(int done, int count);
  void succeeded();
  void failed(const QString& message);
  void cancelled();

 private:
  struct Cancelled {};
  void finished();

  std::thread worker_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  std::mutex mutex_;
  std::optional<StudioDocument::Replay> result_;
  std::optional<QString> error_;
  bool wasCancelled_ = false;
};

}  // namespace lwv::studio
