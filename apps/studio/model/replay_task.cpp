#include "model/replay_task.hpp"

#include "core/common/input_error.hpp"

namespace lwv::studio {

ReplayTask::~ReplayTask() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

bool ReplayTask::start(Job job) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();  // the last one ended: its thread only has to be joined
  running_ = true;
  cancel_ = false;
  result_.reset(), error_.reset(), wasCancelled_ = false;
  worker_ = std::thread([this, job = std::move(job)] {
    const auto beforeOperation = [this](std::size_t done, std::size_t count) {
      if (cancel_) throw Cancelled{};
      emit progress(static_cast<int>(done), static_cast<int>(count));
    };
    std::optional<StudioDocument::Replay> replay;
    std::optional<QString> error;
    bool wasCancelled = false;
    try {
      replay = job(beforeOperation);
    } catch (const Cancelled&) {
      wasCancelled = true;
    } catch (const std::exception& e) {  // InputError, or a plugin's failure as the kernel reports it
      error = QString::fromStdString(e.what());
    }
    {
      std::lock_guard lock(mutex_);
      result_ = std::move(replay), error_ = error, wasCancelled_ = wasCancelled;
    }
    QMetaObject::invokeMethod(this, &ReplayTask::finished, Qt::QueuedConnection);
  });
  return true;
}

void ReplayTask::finished() {
  running_ = false;
  std::unique_lock lock(mutex_);
  const bool wasCancelled = wasCancelled_;
  const std::optional<QString> error = error_;
  lock.unlock();
  if (wasCancelled) emit cancelled();
  else if (error) emit failed(*error);
  else emit succeeded();
}

StudioDocument::Replay ReplayTask::takeResult() {
  std::lock_guard lock(mutex_);
  StudioDocument::Replay replay = std::move(*result_);
  result_.reset();
  return replay;
}

}  // namespace lwv::studio
