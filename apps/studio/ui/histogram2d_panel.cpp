#include "ui/histogram2d_panel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QPainter>

#include <algorithm>
#include <cmath>

#include "common/input_error.hpp"
#include "ui/image_convert.hpp"

namespace lwv::studio {

namespace {

QString tickText(double value) { return QString::number(value, 'g', 4); }  // (the plot's: 4 significant digits)

QString propertyTitle(const Histogram2DRequest& r, const kernel::Histogram2D& h) {
  return r.space == kernel::FeatureSpace::IntensitySusan
             ? QObject::tr("SUSAN response (USAN area deficit, voxels; gt = %1)").arg(h.yMax, 0, 'g', 4)
             : QObject::tr("gradient magnitude (intensity on 0-255 per world unit)");
}

}  // namespace

Histogram2DPanel::Histogram2DPanel(StudioDocument& document, QWidget* parent) : QWidget(parent), document_(document) {
  setMinimumSize(200, 140);  // (no taller than the 1-D panel it shares a tab with: small windows stay small)
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 4, 6, 4);
  spaceBox_ = new QComboBox(this);
  spaceBox_->addItem(tr("IS: intensity × SUSAN response"));
  spaceBox_->addItem(tr("IGM: intensity × gradient magnitude"));
  spaceBox_->setToolTip(tr("The 2-D transfer-function space shown (the IS paper's, or the classic gradient one)"));
  layout->addWidget(spaceBox_);
  layout->addStretch();
  layout->setAlignment(Qt::AlignTop);
  connect(spaceBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
    setSpace(i == 0 ? kernel::FeatureSpace::IntensitySusan : kernel::FeatureSpace::IntensityGradient);
  });
  worker_ = std::make_unique<LatestJobWorker>();
  connect(&document_, &StudioDocument::opened, this, &Histogram2DPanel::reopen);
  connect(&document_, &StudioDocument::changed, this, &Histogram2DPanel::refresh);
  if (document_.isOpen()) reopen();
}

Histogram2DPanel::~Histogram2DPanel() { worker_.reset(); }  // its job may still post to us

void Histogram2DPanel::setSpace(kernel::FeatureSpace space) {
  spaceBox_->setCurrentIndex(space == kernel::FeatureSpace::IntensitySusan ? 0 : 1);  // (re-enters once, then returns below)
  if (space == wanted_.space) return;
  wanted_.space = space;
  requested_ = false;
  refresh();
}

// A new bundle: its fields start empty, and whatever the worker makes of the old one is dropped.
void Histogram2DPanel::reopen() {
  fields_ = document_.featureFields();
  histogram_.reset();
  shown_ = {};
  requested_ = false;
  refresh();
}

// The selection's voxels (all while nothing is selected): a new histogram only when they changed.
void Histogram2DPanel::refresh() {
  if (!document_.isOpen() || !fields_ || !isVisible()) return;  // (counted once shown: showEvent)
  const auto& selection = document_.edits().sets().selection;
  Histogram2DRequest next = wanted_;
  next.branches.assign(selection.begin(), selection.end());
  if (requested_ && next == wanted_) return;
  request(next);
}

void Histogram2DPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  refresh();
}

void Histogram2DPanel::request(const Histogram2DRequest& r) {
  wanted_ = r;
  requested_ = true;
  error_.clear();
  update();
  if (!fields_) return;
  const std::uint64_t generation = ++generation_;
  worker_->post([this, fields = fields_, r, generation] {
    std::shared_ptr<const kernel::Histogram2D> h;
    QString error;
    try {
      h = std::make_shared<const kernel::Histogram2D>(histogramOf(*fields, r));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QImage body = h ? toQImage(kernel::histogramImage(*h)) : QImage();
    QMetaObject::invokeMethod(this, [this, h, r, generation, error, body] {
      if (generation != generation_) return;  // a newer request is on its way
      error_ = error;
      if (h) histogram_ = h, shown_ = r, body_ = body;
      update();
      if (h) emit histogramShown();
    }, Qt::QueuedConnection);
  });
}

QRectF Histogram2DPanel::plotRect() const {
  // Room for the switch above, the y ticks to the left, the x ticks, the bracket and the title below.
  const QRectF free = QRectF(rect()).adjusted(58, 56, -12, -52);
  const double side = std::max(16.0, std::min(free.width(), free.height()));
  return {free.left(), free.top(), side, side};
}

void Histogram2DPanel::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(30, 32, 36));
  drawTitle(p);
  if (!histogram_) return;
  const QRectF plot = plotRect();
  p.drawImage(plot, body_);  // (bins stay square: the plot is square)
  drawAxes(p, plot);
}

void Histogram2DPanel::drawTitle(QPainter& p) const {
  QString line;
  if (!error_.isEmpty()) line = error_;
  else if (!document_.isOpen()) line = tr("Open a volume to see its 2-D histogram");
  else if (!hasHistogram()) line = tr("Counting… (the SUSAN field takes a few seconds the first time)");
  else {
    const auto& h = *histogram_;
    line = shown_.branches.empty() ? tr("Every voxel") : tr("The %n selected branch(es)' voxels", nullptr, static_cast<int>(shown_.branches.size()));
    if (h.excludedBorder) line += tr("; %1 border voxels left out (their SUSAN mask leaves the grid)").arg(h.excludedBorder);
    line += tr("; log-scaled counts");
  }
  p.setPen(error_.isEmpty() ? QColor(200, 200, 200) : QColor(255, 140, 120));
  p.drawText(QRectF(rect()).adjusted(8, 32, -8, 0), Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap, line);
}

// Ticks as lwv histogram2d places them (kernel::niceTicks): intensity in the volume's own units,
// the property in its own; the background's columns bracketed under the axis.
void Histogram2DPanel::drawAxes(QPainter& p, const QRectF& plot) const {
  const auto& h = *histogram_;
  p.setPen(QColor(150, 150, 150));
  p.drawRect(plot);
  p.setPen(QColor(190, 190, 190));
  for (double t : kernel::niceTicks(h.xMin, h.xMax)) {
    const double x = plot.left() + (h.xMax > h.xMin ? (t - h.xMin) / (h.xMax - h.xMin) * plot.width() : 0);
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 4));
    p.drawText(QRectF(x - 40, plot.bottom() + 5, 80, 14), Qt::AlignHCenter | Qt::AlignTop, tickText(t));
  }
  for (double t : kernel::niceTicks(0, h.yMax)) {
    const double y = plot.bottom() - (h.yMax > 0 ? t / h.yMax * plot.height() : 0);
    p.drawLine(QPointF(plot.left() - 4, y), QPointF(plot.left(), y));
    p.drawText(QRectF(0, y - 7, plot.left() - 6, 14), Qt::AlignRight | Qt::AlignVCenter, tickText(t));
  }
  if (h.backgroundLo >= 0) {
    const double a = plot.left() + plot.width() * h.backgroundLo / 256.0, b = plot.left() + plot.width() * (h.backgroundHi + 1) / 256.0;
    p.setPen(QPen(QColor(90, 150, 255), 2));
    p.drawLine(QPointF(a, plot.bottom() + 21), QPointF(b, plot.bottom() + 21));
    p.drawText(QRectF(std::clamp((a + b) / 2 - 40, 0.0, plot.right() - 80), plot.bottom() + 22, 80, 14), Qt::AlignHCenter | Qt::AlignTop,
               tr("background"));
  }
  p.setPen(QColor(190, 190, 190));
  p.drawText(QRectF(plot.left(), plot.bottom() + 36, plot.width(), 14), Qt::AlignHCenter | Qt::AlignTop, tr("intensity (the volume's units)"));
  p.drawText(QRectF(8, plot.top() - 18, width() - 16, 14), Qt::AlignLeft | Qt::AlignTop, propertyTitle(shown_, h));
}

}  // namespace lwv::studio
