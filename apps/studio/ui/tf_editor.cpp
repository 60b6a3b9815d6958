#include "ui/tf_plot.hpp"

#include <QPainter>
#include <QPainterPath>

namespace lwv::studio {

TransferFunctionPlot::TransferFunctionPlot(StudioDocument& document, QWidget* parent) : QWidget(parent), document_(document) {
  setMinimumHeight(100);
  connect(&document_, &StudioDocument::changed, this, qOverload<>(&QWidget::update));
}

void TransferFunctionPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(30, 32, 36));
  const auto* sets = document_.isOpen() ? &document_.edits().sets() : nullptr;
  if (!sets || sets->selection.empty()) {
    p.setPen(QColor(180, 180, 180));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Select a branch (magic wand or the branch list) to see its transfer function"));
    return;
  }
  const lwv::BranchId branch = *sets->selection.begin();
  const auto& table = document_.edits().table();
  const auto& info = document_.branches()[branch];
  const QRectF plot = QRectF(rect()).adjusted(8, 22, -8, -20);
  const QRectF strip(plot.left(), plot.bottom() + 4, plot.width(), 10);
  const double bins = static_cast<double>(table.bins());
  QPainterPath alpha;
  for (std::size_t i = 0; i < table.bins(); ++i) {
    const auto& e = table.at(branch, i);
    const double x0 = plot.left() + plot.width() * static_cast<double>(i) / bins, w = plot.width() / bins + 0.5;
    p.fillRect(QRectF(x0, strip.top(), w, strip.height()), QColor::fromRgbF(e.r, e.g, e.b));
    const QPointF q(x0 + 0.5 * w, plot.bottom() - plot.height() * e.a);
    if (i == 0) alpha.moveTo(q);
    else alpha.lineTo(q);
  }
  p.setPen(QColor(90, 90, 90));
  p.drawRect(plot);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(Qt::white, 1.5));
  p.drawPath(alpha);
  p.setPen(QColor(220, 220, 220));
  p.drawText(QRectF(rect()).adjusted(8, 2, -8, 0), Qt::AlignTop | Qt::AlignLeft,
             tr("Branch %1 (%2, %3 voxels), values %4–%5%6")
                 .arg(branch)
                 .arg(QString::fromStdString(lwv::toString(info.kind)))
                 .arg(info.voxels)
                 .arg(info.minValue)
                 .arg(info.maxValue)
                 .arg(sets->selection.size() > 1 ? tr("; %1 selected").arg(sets->selection.size()) : QString()));
}

}  // namespace lwv::studio
