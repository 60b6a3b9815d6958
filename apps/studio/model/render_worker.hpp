// A view's frames, rendered on a worker thread so that the GUI thread never waits for one. The
// worker takes the newest request: requests made while it is busy replace one another (the stale
// ones are dropped unrendered), and a full-quality frame in flight is cancelled (the renderer
// SDK's cooperative cancel, checked per tile or slab) as soon as a newer request comes. A coarse
// frame in flight is let finish: while the camera moves, each finished coarse frame is the motion
// the user sees. A progressive request gives a coarse frame first (the first image within tens of
// milliseconds), then the full one. Finished frames come back to the GUI thread through frameReady.
#pragma once

#include <QImage>
#include <QObject>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include <lwv/image.hpp>
#include <lwv/renderer.hpp>

#include "session/session.hpp"

namespace lwv::studio {

/// What a frame shows: the view and settings when it was asked for (the GUI may move on meanwhile).
struct FrameRequest {
  quint64 id = 0;  ///< given by RenderWorker::request, increasing
  kernel::SessionView view;
  lwv::RenderSettings settings;
  bool interactive = false;  ///< a coarse frame while the camera moves: not cancelled by the next request
  /// > 0: progressive — first a coarse frame at this image scale and twice the step (let finish,
  /// like an interactive one), then, unless a newer request came meanwhile, the full frame.
  double coarseScale = 0;
};

/// A finished frame: the image (straight RGBA for display) and how it was made.
struct Frame {
  quint64 id = 0;
  QImage image;
  lwv::RenderStats stats;
  double imageScale = 1.0;
};

class RenderWorker : public QObject {
  Q_OBJECT

 public:
  /// Renders `request` on the worker thread, watching `cancel`; an empty image means cancelled.
  /// Throws InputError (reported through failed).
  using RenderFunction = std::function<lwv::Image(const FrameRequest& request, const std::atomic<bool>& cancel,
                                                  lwv::RenderStats& stats)>;

  explicit RenderWorker(RenderFunction render, QObject* parent = nullptr);
  /// Cancels the frame in flight and joins the thread (stop()).
  ~RenderWorker() override;

  /// Asks for a frame; returns its id. Replaces a request still waiting; cancels a full-quality
  /// frame in flight.
  quint64 request(FrameRequest request);
  /// Someone else needs the engine (a stroke's batch): a full frame in flight is cancelled and,
  /// if the renderer did stop it, rendered again afterwards unless a newer request comes meanwhile.
  /// Any thread.
  void preempt();
  /// Cancels the frame in flight, drops what waits and joins the thread; no frame comes after.
  void stop();
  /// Blocks until nothing waits or renders (screenshots, tests); returns the last frame finished.
  std::optional<Frame> waitUntilIdle();
  /// Frames cancelled in flight so far (tests).
  std::size_t cancelledFrames() const { return cancelled_; }
  /// Frames rendered (or cancelled) so far (tests).
  std::size_t renderedFrames() const { return rendered_; }

 signals:
  /// A finished frame, on the GUI thread (queued).
  void frameReady(quint64 id, const QImage& image, double milliseconds, quint64 samples, double imageScale);
  void failed(quint64 id, const QString& message);

 private:
  void run();
  /// Whether the frame (the last stage of a progressive one) was shown, i.e. not cancelled.
  bool renderOne(const FrameRequest& request);
  bool renderProgressively(const FrameRequest& request);

  RenderFunction render_;
  std::mutex mutex_;
  std::condition_variable wake_, drained_;
  std::optional<FrameRequest> pending_;
  std::optional<FrameRequest> inFlight_;
  std::optional<Frame> last_;
  std::atomic<bool> cancel_{false};
  std::atomic<std::size_t> cancelled_{0};
  std::atomic<std::size_t> rendered_{0};
  quint64 nextId_ = 1;
  bool stop_ = false;
  bool preempted_ = false;
  std::thread worker_;  // last: started once the rest exists
};

}  // namespace lwv::studio
