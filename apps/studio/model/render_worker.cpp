#include "model/render_worker.hpp"

#include "core/common/input_error.hpp"
#include "ui/image_convert.hpp"

namespace lwv::studio {

RenderWorker::RenderWorker(RenderFunction render, QObject* parent)
    : QObject(parent), render_(std::move(render)), worker_([this] { run(); }) {}

RenderWorker::~RenderWorker() { stop(); }

quint64 RenderWorker::request(FrameRequest request) {
  std::lock_guard lock(mutex_);
  request.id = nextId_++;
  pending_ = request;  // a request still waiting is stale now: dropped unrendered
  if (inFlight_ && !inFlight_->interactive) cancel_ = true;
  wake_.notify_one();
  return request.id;
}

void RenderWorker::preempt() {
  std::lock_guard lock(mutex_);
  if (!inFlight_ || inFlight_->interactive) return;
  preempted_ = true;
  cancel_ = true;
}

void RenderWorker::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stop_) return;
    stop_ = true;
    pending_.reset();
    cancel_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

std::optional<Frame> RenderWorker::waitUntilIdle() {
  std::unique_lock lock(mutex_);
  drained_.wait(lock, [this] { return stop_ || (!pending_ && !inFlight_); });
  return last_;
}

void RenderWorker::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || pending_; });
    if (stop_) break;
    inFlight_ = std::move(pending_);
    pending_.reset();
    cancel_ = false;
    const FrameRequest request = *inFlight_;
    if (request.coarseScale > 0) inFlight_->interactive = true;  // its coarse stage is let finish
    lock.unlock();
    const bool shown = request.coarseScale > 0 ? renderProgressively(request) : renderOne(request);
    lock.lock();
    // Preempted (the engine was wanted) and cancelled, with nothing newer asked for: the same frame
    // again. A frame that was not cancelled (a renderer that does not read the flag, as the CUDA
    // one, or one that was done first) was shown: what the engine was wanted for asks for its own.
    if (preempted_ && !shown && !pending_ && !stop_) pending_ = *inFlight_;
    preempted_ = false;
    inFlight_.reset();
    if (!pending_) drained_.notify_all();
  }
  drained_.notify_all();
}

bool RenderWorker::renderProgressively(const FrameRequest& request) {
  FrameRequest coarse = request;
  coarse.settings.imageScale = request.coarseScale;
  coarse.settings.step *= 2;
  renderOne(coarse);
  FrameRequest full = request;
  full.coarseScale = 0;
  {
    std::lock_guard lock(mutex_);
    if (pending_ || stop_) return true;  // superseded: the newer request starts over
    inFlight_->interactive = request.interactive;  // the full stage may be cancelled
    inFlight_->coarseScale = 0;                    // (and, preempted, is rendered again alone)
  }
  return renderOne(full);
}

bool RenderWorker::renderOne(const FrameRequest& request) {
  lwv::RenderStats stats;
  lwv::Image image;
  ++rendered_;
  try {
    image = render_(request, cancel_, stats);
  } catch (const kernel::InputError& e) {
    emit failed(request.id, QString::fromStdString(e.what()));
    return true;  // (nothing to render again: it would fail again)
  }
  if (image.width == 0) {  // cancelled: a newer frame is on its way
    ++cancelled_;
    return false;
  }
  Frame frame{request.id, toQImage(image), stats, request.settings.imageScale};
  {
    std::lock_guard lock(mutex_);
    last_ = frame;
  }
  emit frameReady(frame.id, frame.image, stats.milliseconds, stats.samples, frame.imageScale);
  return true;
}

}  // namespace lwv::studio
