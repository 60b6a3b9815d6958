// The 2-D histogram panel: the IS (intensity × SUSAN response) or IGM (intensity × gradient
// magnitude) space of the bundle as `lwv histogram2d` draws it — counts log-scaled to the fullest
// bin outside the background's columns (tinted, bracketed "background"), the IS space without the
// border voxels whose SUSAN mask leaves the grid, axes with round ticks in the volume's units and
// the property's — counting only the selected branches' voxels while there is a selection. The
// histogram is made on a worker once per bundle, space and selection; the GUI thread only draws.
#pragma once

#include <QImage>
#include <QWidget>

#include <memory>

#include "features/histogram2d.hpp"
#include "model/histogram2d_request.hpp"
#include "model/latest_job_worker.hpp"
#include "model/studio_document.hpp"

class QComboBox;

namespace lwv::studio {

class Histogram2DPanel : public QWidget {
  Q_OBJECT

 public:
  explicit Histogram2DPanel(StudioDocument& document, QWidget* parent = nullptr);
  ~Histogram2DPanel() override;
  QSize sizeHint() const override { return {320, 340}; }

  /// Shows the IS or IGM space (as the panel's switch does).
  void setSpace(kernel::FeatureSpace space);
  kernel::FeatureSpace space() const { return wanted_.space; }
  QComboBox* spaceBox() const { return spaceBox_; }
  /// The histogram shown, once it has come from the worker for the current request (tests wait on it).
  bool hasHistogram() const { return histogram_ != nullptr && shown_ == wanted_; }
  const kernel::Histogram2D& histogram() const { return *histogram_; }
  const Histogram2DRequest& request() const { return shown_; }
  /// Its body: one pixel per bin, intensity left to right, the property bottom to top.
  const QImage& body() const { return body_; }
  /// Where the plot's body lies in the panel.
  QRectF plotRect() const;

 signals:
  /// A histogram arrived and is drawn.
  void histogramShown();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void reopen();
  void refresh();
  void request(const Histogram2DRequest& request);
  void drawAxes(QPainter& p, const QRectF& plot) const;
  void drawTitle(QPainter& p) const;

  StudioDocument& document_;
  QComboBox* spaceBox_;
  std::shared_ptr<FeatureFields> fields_;
  Histogram2DRequest wanted_, shown_;
  std::shared_ptr<const kernel::Histogram2D> histogram_;
  QImage body_;
  QString error_;
  std::uint64_t generation_ = 0;
  bool requested_ = false;  // wanted_ was asked of the worker
  std::unique_ptr<LatestJobWorker> worker_;  // last: its job posts back to the rest
};

}  // namespace lwv::studio
