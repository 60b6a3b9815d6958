#include "ui/tf_editor.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "core/common/input_error.hpp"
#include "model/tf_control_points.hpp"

namespace lwv::studio {

namespace {

constexpr double kGrab = 6.0;  // pixels from a point that pick it

double binCentre(std::size_t i, std::size_t bins) { return (static_cast<double>(i) + 0.5) / static_cast<double>(bins); }

// Whether `points` written into a row give exactly its entries (set-tf's rule): then they are
// kept as the user placed them rather than fitted again.
bool reproduces(const kernel::TransferFunctionSpec& points, const lwv::Rgba* row, std::size_t bins) {
  if (points.points.empty()) return false;
  for (std::size_t i = 0; i < bins; ++i)
    if (!(points.at(binCentre(i, bins)) == row[i])) return false;
  return true;
}

}  // namespace

TransferFunctionEditor::TransferFunctionEditor(StudioDocument& document, QWidget* parent) : QWidget(parent), document_(document) {
  setMinimumHeight(140);
  setFocusPolicy(Qt::ClickFocus);  // Delete removes the point clicked last
  setToolTip(tr("Drag a point; double-click to add one; right-click or Delete to remove one"));
  connect(&document_, &StudioDocument::opened, this, &TransferFunctionEditor::startHistograms);
  connect(&document_, &StudioDocument::changed, this, &TransferFunctionEditor::reload);
  if (document_.isOpen()) startHistograms(), reload();
}

TransferFunctionEditor::~TransferFunctionEditor() = default;

void TransferFunctionEditor::startHistograms() {
  histograms_.reset();
  histogramTask_ = std::make_unique<HistogramTask>(document_.sharedBundle(), document_.edits().table().bins());
  connect(histogramTask_.get(), &HistogramTask::ready, this, [this](std::shared_ptr<const BranchHistograms> h) {
    histograms_ = std::move(h);
    update();
  });
}

// The selection's state after any change (cheap: one row of the table is fitted).
void TransferFunctionEditor::reload() {
  if (dragged_ >= 0) return;  // the drag's release commits and reloads
  shown_.reset();
  selection_.clear(), branches_.clear();
  if (document_.isOpen()) {
    const kernel::EditDocument& edits = document_.edits();
    selection_ = edits.sets().selection;
    for (auto b : selection_)
      if (!edits.sets().locks.count(b) && b < edits.table().rows()) branches_.insert(b);
    if (!selection_.empty() && *selection_.begin() < edits.table().rows()) shown_ = *selection_.begin();
    if (shown_) {
      const lwv::Rgba* row = edits.table().row(*shown_);
      const std::size_t bins = edits.table().bins();
      if (!reproduces(points_, row, bins)) points_ = controlPointsOf(row, bins);
    }
  }
  if (!shown_) points_ = {};
  current_ = std::min(current_, static_cast<int>(points_.points.size()) - 1);
  update();
}

void TransferFunctionEditor::commit(const kernel::TransferFunctionSpec& points) {
  error_.clear();
  if (branches_.empty()) {
    error_ = tr("The selected branches are locked: unlock them to edit their transfer function");
    reload();
    return;
  }
  const kernel::SetTfCommand setTf{points.points, branches_};  // never empty: an empty set would mean every branch
  points_ = points;  // kept by reload, as they reproduce the row set from them
  try {
    document_.apply(setTf);
  } catch (const kernel::InputError& e) {
    error_ = QString::fromStdString(e.what());
    reload();
  }
}

void TransferFunctionEditor::removePoint(int index) {
  if (index < 0 || index >= static_cast<int>(points_.points.size()) || points_.points.size() < 2) return;
  kernel::TransferFunctionSpec next = points_;
  next.points.erase(next.points.begin() + index);
  current_ = -1;
  commit(next);
}

QRectF TransferFunctionEditor::plotRect() const { return QRectF(rect()).adjusted(34, 22, -10, -34); }

QPointF TransferFunctionEditor::pointPosition(std::size_t i) const {
  const QRectF plot = plotRect();
  const auto& q = points_.points.at(i);
  return {plot.left() + plot.width() * q[0], plot.bottom() - plot.height() * q[4]};
}

std::array<float, 2> TransferFunctionEditor::valueAndOpacityAt(QPointF position) const {
  const QRectF plot = plotRect();
  const double v = (position.x() - plot.left()) / std::max(1.0, plot.width());
  const double a = (plot.bottom() - position.y()) / std::max(1.0, plot.height());
  return {static_cast<float>(std::clamp(v, 0.0, 1.0)), static_cast<float>(std::clamp(a, 0.0, 1.0))};
}

int TransferFunctionEditor::pointNear(QPointF position) const {
  int best = -1;
  double nearest = kGrab;
  for (std::size_t i = 0; i < points_.points.size(); ++i) {
    const QPointF d = pointPosition(i) - position;
    const double distance = std::hypot(d.x(), d.y());
    if (distance <= nearest) best = static_cast<int>(i), nearest = distance;
  }
  return best;
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* event) {
  const int hit = pointNear(event->position());
  if (event->button() == Qt::RightButton) {
    removePoint(hit);
    return;
  }
  if (event->button() != Qt::LeftButton || hit < 0) return;
  dragged_ = current_ = hit;
  moved_ = false;
  update();
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* event) {
  if (dragged_ < 0) return;
  auto [v, a] = valueAndOpacityAt(event->position());
  auto& pts = points_.points;
  const auto i = static_cast<std::size_t>(dragged_);
  const float lo = i > 0 ? pts[i - 1][0] : 0.f, hi = i + 1 < pts.size() ? pts[i + 1][0] : 1.f;  // keeps the order
  pts[i][0] = std::clamp(v, lo, hi);
  pts[i][4] = a;
  moved_ = true;
  update();  // only the panel: the tables change on release
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || dragged_ < 0) return;
  dragged_ = -1;
  if (moved_) commit(points_);
  else reload();
}

void TransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !shown_ || !plotRect().contains(event->position()) || pointNear(event->position()) >= 0)
    return;
  const auto [v, a] = valueAndOpacityAt(event->position());
  const lwv::Rgba colour = points_.at(v);  // the curve's colour there
  kernel::TransferFunctionSpec next = points_;
  const auto at = std::upper_bound(next.points.begin(), next.points.end(), v, [](float x, const auto& q) { return x < q[0]; });
  current_ = static_cast<int>(at - next.points.begin());
  next.points.insert(at, {v, colour.r, colour.g, colour.b, a});
  commit(next);
}

void TransferFunctionEditor::keyPressEvent(QKeyEvent* event) {
  if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && current_ >= 0) {
    removePoint(current_);
    return;
  }
  QWidget::keyPressEvent(event);
}

void TransferFunctionEditor::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(30, 32, 36));
  if (!shown_) {
    p.setPen(QColor(180, 180, 180));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Select a branch (magic wand or the branch list) to see and edit its transfer function"));
    return;
  }
  const QRectF plot = plotRect();
  drawHistogram(p, plot);
  drawCurve(p, plot, document_.edits().table());
  drawAxes(p, plot);
  const auto& info = document_.branches()[*shown_];
  QString title = tr("Branch %1 (%2, %3 voxels)").arg(*shown_).arg(QString::fromStdString(lwv::toString(info.kind))).arg(info.voxels);
  if (selection_.size() > 1) title += tr("; edits set %1 of %2 selected").arg(branches_.size()).arg(selection_.size());
  else if (branches_.empty()) title += tr("; locked");
  p.setPen(error_.isEmpty() ? QColor(220, 220, 220) : QColor(255, 140, 120));
  p.drawText(QRectF(rect()).adjusted(8, 2, -8, 0), Qt::AlignTop | Qt::AlignLeft, error_.isEmpty() ? title : error_);
}

// The voxel counts of the shown branches per bin, on a log scale (a CT's air outnumbers the rest).
void TransferFunctionEditor::drawHistogram(QPainter& p, const QRectF& plot) const {
  if (!histograms_ || histograms_->bins == 0) return;
  std::vector<double> counts(histograms_->bins, 0.0);
  for (auto b : selection_)
    if (b < histograms_->counts.size())
      for (std::size_t i = 0; i < counts.size(); ++i) counts[i] += histograms_->counts[b][i];
  const double top = std::log1p(*std::max_element(counts.begin(), counts.end()));
  if (top <= 0) return;
  const double w = plot.width() / static_cast<double>(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double h = plot.height() * std::log1p(counts[i]) / top;
    p.fillRect(QRectF(plot.left() + w * static_cast<double>(i), plot.bottom() - h, w + 0.5, h), QColor(70, 74, 82));
  }
}

void TransferFunctionEditor::drawCurve(QPainter& p, const QRectF& plot, const lwv::TransferFunctionTable& table) const {
  const std::size_t bins = table.bins();
  const QRectF strip(plot.left(), plot.bottom() + 2, plot.width(), 8);
  for (std::size_t i = 0; i < bins; ++i) {  // the table's colours as set
    const auto& e = table.at(*shown_, i);
    const double x0 = plot.left() + plot.width() * static_cast<double>(i) / static_cast<double>(bins);
    p.fillRect(QRectF(x0, strip.top(), plot.width() / static_cast<double>(bins) + 0.5, strip.height()), QColor::fromRgbF(e.r, e.g, e.b));
  }
  p.setRenderHint(QPainter::Antialiasing);
  QPainterPath curve;  // the points' function: while dragging, ahead of the table
  for (std::size_t i = 0; i < bins; ++i) {
    const QPointF q(plot.left() + plot.width() * binCentre(i, bins), plot.bottom() - plot.height() * points_.at(binCentre(i, bins)).a);
    if (i == 0) curve.moveTo(q);
    else curve.lineTo(q);
  }
  p.setPen(QPen(Qt::white, 1.5));
  p.drawPath(curve);
  for (std::size_t i = 0; i < points_.points.size(); ++i) {
    const auto& q = points_.points[i];
    p.setPen(QPen(static_cast<int>(i) == current_ ? QColor(255, 200, 60) : QColor(240, 240, 240), 1.5));
    p.setBrush(QColor::fromRgbF(q[1], q[2], q[3]));
    p.drawEllipse(pointPosition(i), 4.0, 4.0);
  }
  p.setRenderHint(QPainter::Antialiasing, false);
}

// Opacity 0–1 up the side; the volume's values (its units) along the bottom.
void TransferFunctionEditor::drawAxes(QPainter& p, const QRectF& plot) const {
  p.setPen(QColor(90, 90, 90));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
  p.setPen(QColor(180, 180, 180));
  for (double a : {0.0, 0.5, 1.0}) {
    const double y = plot.bottom() - plot.height() * a;
    p.drawText(QRectF(0, y - 8, plot.left() - 4, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(a, 'g', 2));
  }
  const auto& volume = document_.bundle().volume;
  constexpr int kTicks = 4;
  for (int t = 0; t <= kTicks; ++t) {
    const double f = static_cast<double>(t) / kTicks, x = plot.left() + plot.width() * f;
    const double value = volume.minValue + f * (volume.maxValue - volume.minValue);
    p.drawLine(QPointF(x, plot.bottom() + 10), QPointF(x, plot.bottom() + 13));
    const Qt::Alignment align = t == 0 ? Qt::AlignLeft : t == kTicks ? Qt::AlignRight : Qt::AlignHCenter;
    const QRectF label(t == 0 ? x : t == kTicks ? x - 80 : x - 40, plot.bottom() + 13, 80, 16);
    p.drawText(label, align | Qt::AlignTop, QString::number(value, 'g', 5));
  }
}

}  // namespace lwv::studio
