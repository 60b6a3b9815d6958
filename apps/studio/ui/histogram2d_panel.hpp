// The 2-D histogram panel: the IS (intensity × SUSAN response) or IGM (intensity × gradient
// magnitude) space of the bundle as `lwv histogram2d` draws it — counts log-scaled to the fullest
// bin outside the background's columns (tinted, bracketed "background"), the IS space without the
// border voxels whose SUSAN mask leaves the grid, axes with round ticks in the volume's units and
// the property's — counting only the selected branches' voxels while there is a selection. The
// histogram is made on a worker once per bundle, space and selection; the GUI thread only draws.
//
// The document's 2-D widgets are drawn over it and edited in it: drag on an empty spot to create
// one (a rectangle, or a trapezoid as the shape switch says; confined to the selected branches
// while there is a selection), drag one to move it, drag a corner to resize it, Delete or a
// right-click removes it, a double-click picks its colour, the opacity box sets its opacity. Each
// edit is one "set-tf2d" operation (undoable, recorded, replayed by lwv apply); while dragging only
// the panel repaints. The widgets live in one space (their property): in the other the panel
// shows where they are and refuses new ones.
#pragma once

#include <QImage>
#include <QWidget>

#include <memory>

#include "features/histogram2d.hpp"
#include "model/histogram2d_request.hpp"
#include "model/latest_job_worker.hpp"
#include "model/studio_document.hpp"

class QComboBox;
class QDoubleSpinBox;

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
  /// The SUSAN parameters of the IS space shown (as its δ and T boxes set them).
  void setSusan(const kernel::SusanParams& susan);
  /// The histogram shown, once it has come from the worker for the current request (tests wait on it).
  bool hasHistogram() const { return histogram_ != nullptr && shown_ == wanted_; }
  const kernel::Histogram2D& histogram() const { return *histogram_; }
  const Histogram2DRequest& request() const { return shown_; }
  /// Its body: one pixel per bin, intensity left to right, the property bottom to top.
  const QImage& body() const { return body_; }
  /// Where the plot's body lies in the panel.
  QRectF plotRect() const;

  /// The widgets shown (the document's, or the one being dragged) and the one picked last (-1: none).
  const kernel::TransferFunction2DSpec& widgets() const { return draft_; }
  int currentWidget() const { return current_; }
  /// Where a point of the 2-D space (intensity, property; both normalized) is drawn, and back.
  QPointF toPanel(float x, float y) const;
  std::array<float, 2> fromPanel(QPointF position) const;
  /// The edits the controls make (each one set-tf2d operation); false with nothing changed.
  bool setWidgetColor(int index, const QColor& color);
  bool setWidgetOpacity(int index, double opacity);
  bool removeWidget(int index);
  /// New widgets: rectangles, or trapezoids with their top half as wide.
  void setNewShape(lwv::TransferWidget2D::Shape shape);
  /// Why the last edit did nothing, or empty.
  const QString& editError() const { return editError_; }

 signals:
  /// A histogram arrived and is drawn.
  void histogramShown();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void reopen();
  void refresh();
  void request(const Histogram2DRequest& request);
  void drawAxes(QPainter& p, const QRectF& plot) const;
  void drawTitle(QPainter& p) const;
  QString statusText() const;
  QRectF statusRect() const;
  void drawWidgets(QPainter& p) const;
  int controlsBottom() const;
  void reloadWidgets();
  bool commit(const kernel::TransferFunction2DSpec& next);
  bool widgetsEditableHere(QString* why) const;
  QPolygonF outline(const lwv::TransferWidget2D& w) const;
  int widgetAt(QPointF position) const;
  int cornerAt(QPointF position) const;
  void pick(int index);
  void dragTo(QPointF position);
  kernel::TransferFunction2DSpec spaceSpec() const;

  StudioDocument& document_;
  QComboBox* spaceBox_;
  QComboBox* shapeBox_;
  QDoubleSpinBox* opacityBox_;
  QDoubleSpinBox *radiusBox_, *thresholdBox_;
  std::shared_ptr<FeatureFields> fields_;
  Histogram2DRequest wanted_, shown_;
  std::shared_ptr<const kernel::Histogram2D> histogram_;
  QImage body_;
  QString error_, editError_;
  kernel::TransferFunction2DSpec draft_;
  int current_ = -1;
  enum class Drag { None, Create, Move, Resize } drag_ = Drag::None;
  int corner_ = -1;              // Resize: 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left
  QPointF pressedAt_;
  lwv::TransferWidget2D pressed_;  // the widget as it was when the drag began
  bool moved_ = false;
  std::uint64_t generation_ = 0;
  bool requested_ = false;  // wanted_ was asked of the worker
  std::unique_ptr<LatestJobWorker> worker_;  // last: its job posts back to the rest
};

}  // namespace lwv::studio
