// The transfer-function panel: the selected branch's local transfer function (opacity over value,
// each bin's colour beneath) over the branch's histogram, with axes in the volume's units, and its
// control points to edit. Drag a point, double-click to add one, right-click or Delete to remove
// one: each change is one "set-tf" operation on the selection's unlocked branches (undoable,
// recorded in the session, replayed by lwv apply). While a point is dragged only the panel
// repaints; the tables change once, on release.
#pragma once

#include <QWidget>

#include <memory>
#include <set>

#include "model/branch_histograms.hpp"
#include "model/studio_document.hpp"
#include "render/transfer_function_spec.hpp"

namespace lwv::studio {

class TransferFunctionEditor : public QWidget {
  Q_OBJECT

 public:
  explicit TransferFunctionEditor(StudioDocument& document, QWidget* parent = nullptr);
  ~TransferFunctionEditor() override;
  QSize sizeHint() const override { return {300, 180}; }

  /// The control points shown (of the first selected branch) and where point `i` is drawn.
  const kernel::TransferFunctionSpec& points() const { return points_; }
  QPointF pointPosition(std::size_t i) const;
  /// The branches an edit sets: the selection, locked ones excepted.
  const std::set<lwv::BranchId>& editedBranches() const { return branches_; }
  /// The histograms have arrived from their worker (tests wait on it).
  bool hasHistogram() const { return histograms_ != nullptr; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void startHistograms();
  void reload();
  void commit(const kernel::TransferFunctionSpec& points);
  void removePoint(int index);
  QRectF plotRect() const;
  std::array<float, 2> valueAndOpacityAt(QPointF position) const;
  int pointNear(QPointF position) const;
  void drawHistogram(QPainter& p, const QRectF& plot) const;
  void drawCurve(QPainter& p, const QRectF& plot, const lwv::TransferFunctionTable& table) const;
  void drawAxes(QPainter& p, const QRectF& plot) const;

  StudioDocument& document_;
  std::unique_ptr<HistogramTask> histogramTask_;
  std::shared_ptr<const BranchHistograms> histograms_;
  std::optional<lwv::BranchId> shown_;  // the first selected branch
  std::set<lwv::BranchId> selection_, branches_;
  kernel::TransferFunctionSpec points_;
  int dragged_ = -1, current_ = -1;
  bool moved_ = false;
  QString error_;
};

}  // namespace lwv::studio
