// A click in the 3-D view sets the slices' crosshair at the point it hit (issue 27 item 6): the
// pixel's ray is traced on a worker thread (a frame in flight on the CPU renderer may hold the
// engine for seconds; the GUI thread never waits for it), and the voxel of its most visible sample
// (voxelUnder) comes back on the GUI thread.
#pragma once

#include <QObject>

#include <array>
#include <memory>

#include "model/latest_job_worker.hpp"
#include "model/studio_document.hpp"

namespace lwv::studio {

class CrosshairPicker : public QObject {
  Q_OBJECT

 public:
  /// The document must outlive the picker (its worker traces through it).
  explicit CrosshairPicker(StudioDocument& document, QObject* parent = nullptr);
  /// Waits for the trace running.
  ~CrosshairPicker() override;

  /// Traces pixel (x, y) of the document's current view; picked or missed follows. A click made
  /// while another is traced replaces it if that one has not started.
  void pick(double x, double y);
  /// Blocks until nothing is traced (tests); the signal is still queued.
  void waitUntilIdle() { worker_->waitUntilIdle(); }

 signals:
  void picked(const std::array<int, 3>& voxel);
  /// Nothing visible under the click (or the trace failed: `message` says why, else empty).
  void missed(const QString& message);

 private:
  StudioDocument& document_;
  std::unique_ptr<LatestJobWorker> worker_ = std::make_unique<LatestJobWorker>();
};

}  // namespace lwv::studio
