#include "ui/histogram2d_panel.hpp"

#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "core/common/input_error.hpp"
#include "core/common/number_ranges.hpp"
#include "ui/image_convert.hpp"

namespace lwv::studio {

namespace {

constexpr double kGrab = 6.0;    // pixels from a corner that pick it
constexpr double kMinDrag = 3.0; // pixels a press must move to draw a widget (less: a click)
constexpr float kNewOpacity = 0.3f;

// Colours for new widgets, in turn: distinct on the grey histogram.
std::array<float, 3> newColour(std::size_t i) {
  static constexpr std::array<std::array<float, 3>, 5> kColours{
      {{1.f, 0.55f, 0.2f}, {0.3f, 0.7f, 1.f}, {0.5f, 1.f, 0.4f}, {1.f, 0.35f, 0.6f}, {0.9f, 0.9f, 0.3f}}};
  return kColours[i % kColours.size()];
}

QString spaceName(const kernel::TransferFunction2DSpec& spec) {
  return spec.property == "susan" ? QObject::tr("SUSAN response with δ = %1, T = %2 (the IS space)").arg(spec.susan.radius).arg(spec.susan.threshold)
                                  : QObject::tr("gradient magnitude (the IGM space)");
}

QString tickText(double value) { return QString::number(value, 'g', 4); }  // (the plot's: 4 significant digits)

QString propertyTitle(const Histogram2DRequest& r, const kernel::Histogram2D& h) {
  return r.space == kernel::FeatureSpace::IntensitySusan
             ? QObject::tr("SUSAN response (USAN area deficit, voxels; gt = %1)").arg(h.yMax, 0, 'g', 4)
             : QObject::tr("gradient magnitude (intensity on 0-255 per world unit)");
}

}  // namespace

Histogram2DPanel::Histogram2DPanel(StudioDocument& document, QWidget* parent) : QWidget(parent), document_(document) {
  setMinimumSize(200, 140);  // (no taller than the 1-D panel it shares a tab with: small windows stay small)
  auto* rows = new QVBoxLayout(this);
  rows->setContentsMargins(6, 4, 6, 4);
  rows->setSpacing(2);
  auto* layout = new QHBoxLayout;
  spaceBox_ = new QComboBox(this);
  spaceBox_->addItem(tr("IS: intensity × SUSAN response"));
  spaceBox_->addItem(tr("IGM: intensity × gradient magnitude"));
  spaceBox_->setToolTip(tr("The 2-D transfer-function space shown (the IS paper's, or the classic gradient one)"));
  for (QComboBox* box : {spaceBox_})
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon), box->setMinimumContentsLength(6);  // (a narrow dock stays narrow)
  layout->addWidget(spaceBox_);
  // SUSAN's mask radius δ and brightness threshold T (the IS paper: T = 10 for CT, 20 for noisy MR).
  radiusBox_ = new QDoubleSpinBox(this);
  radiusBox_->setRange(kernel::ranges::kSusanRadius.lo, kernel::ranges::kSusanRadius.hi);
  radiusBox_->setDecimals(1);
  radiusBox_->setPrefix(tr("δ "));
  radiusBox_->setValue(wanted_.susan.radius);
  radiusBox_->setToolTip(tr("SUSAN mask radius in voxels (4: the paper's 251 voxels)"));
  layout->addWidget(radiusBox_);
  thresholdBox_ = new QDoubleSpinBox(this);
  thresholdBox_->setRange(1.0, kernel::ranges::kSusanThreshold.hi);
  thresholdBox_->setDecimals(1);
  thresholdBox_->setPrefix(tr("T "));
  thresholdBox_->setValue(wanted_.susan.threshold);
  thresholdBox_->setToolTip(tr("SUSAN brightness threshold on 0-255 (10 for CT, 20 for noisy MR)"));
  layout->addWidget(thresholdBox_);
  layout->addStretch();
  rows->addLayout(layout);
  layout = new QHBoxLayout;
  shapeBox_ = new QComboBox(this);
  shapeBox_->addItem(tr("New: rectangle"));  // (index = TransferWidget2D::Shape)
  shapeBox_->addItem(tr("New: trapezoid"));
  shapeBox_->setToolTip(tr("The shape a drag on an empty spot draws"));
  shapeBox_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  shapeBox_->setMinimumContentsLength(6);
  layout->addWidget(shapeBox_);
  opacityBox_ = new QDoubleSpinBox(this);
  opacityBox_->setRange(0.0, 1.0);
  opacityBox_->setSingleStep(0.05);
  opacityBox_->setDecimals(3);
  opacityBox_->setPrefix(tr("opacity "));
  opacityBox_->setObjectName("opacity");
  opacityBox_->setToolTip(tr("The picked widget's opacity per voxel of path length"));
  opacityBox_->setEnabled(false);
  layout->addWidget(opacityBox_);
  layout->addStretch();
  rows->addLayout(layout);
  rows->addStretch();
  setFocusPolicy(Qt::ClickFocus);  // Delete removes the widget picked last
  setToolTip(tr("Drag on an empty spot to draw a widget; drag one to move it, a corner to resize it; "
                "double-click for its colour; right-click or Delete removes it"));
  connect(opacityBox_, &QDoubleSpinBox::valueChanged, this, [this](double v) { setWidgetOpacity(current_, v); });
  for (QDoubleSpinBox* box : {radiusBox_, thresholdBox_})
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
      setSusan({radiusBox_->value(), thresholdBox_->value(), wanted_.susan.k});
    });
  connect(spaceBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
    setSpace(i == 0 ? kernel::FeatureSpace::IntensitySusan : kernel::FeatureSpace::IntensityGradient);
  });
  worker_ = std::make_unique<LatestJobWorker>();
  connect(&document_, &StudioDocument::opened, this, &Histogram2DPanel::reopen);
  connect(&document_, &StudioDocument::changed, this, &Histogram2DPanel::refresh);
  connect(&document_, &StudioDocument::changed, this, &Histogram2DPanel::reloadWidgets);
  connect(&document_, &StudioDocument::widgetsUnavailable, this, [this](const QString& why) {
    editError_ = why;
    update();
  });
  if (document_.isOpen()) reopen();
}

Histogram2DPanel::~Histogram2DPanel() { worker_.reset(); }  // its job may still post to us

void Histogram2DPanel::setSpace(kernel::FeatureSpace space) {
  spaceBox_->setCurrentIndex(space == kernel::FeatureSpace::IntensitySusan ? 0 : 1);  // (re-enters once, then returns below)
  if (space == wanted_.space) return;
  wanted_.space = space;
  requested_ = false;
  radiusBox_->setVisible(space == kernel::FeatureSpace::IntensitySusan);
  thresholdBox_->setVisible(space == kernel::FeatureSpace::IntensitySusan);
  pick(-1);
  refresh();
}

void Histogram2DPanel::setSusan(const kernel::SusanParams& susan) {
  {
    const QSignalBlocker b1(radiusBox_), b2(thresholdBox_);
    radiusBox_->setValue(susan.radius);
    thresholdBox_->setValue(susan.threshold);
  }
  if (susan == wanted_.susan) return;
  wanted_.susan = susan;
  requested_ = false;
  pick(-1);
  refresh();
}

// A new bundle: its fields start empty, and whatever the worker makes of the old one is dropped.
void Histogram2DPanel::reopen() {
  fields_ = document_.featureFields();
  current_ = -1;
  reloadWidgets();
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

// Below the two rows of controls: the status lines, then the plot.
int Histogram2DPanel::controlsBottom() const { return std::max(shapeBox_->geometry().bottom(), opacityBox_->geometry().bottom()); }

QRectF Histogram2DPanel::plotRect() const {
  // Room for the switch above, the y ticks to the left, the x ticks, the bracket and the title below.
  const QRectF free = QRectF(rect()).adjusted(58, statusRect().bottom() + 24, -12, -52);  // (the y title between)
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
  drawWidgets(p);
}

// --- the 2-D widgets ---------------------------------------------------------------------------

// Row r of the histogram counts the property byte r, which a widget reads as r / 255: the centre
// of the row's band, (r + 0.5) / 256 of the plot's height, is that value. Columns are the
// intensity itself (bin c holds [c, c + 1) / 256).
QPointF Histogram2DPanel::toPanel(float x, float y) const {
  const QRectF plot = plotRect();
  return {plot.left() + plot.width() * x, plot.bottom() - plot.height() * ((y * 255.0 + 0.5) / 256.0)};
}

std::array<float, 2> Histogram2DPanel::fromPanel(QPointF position) const {
  const QRectF plot = plotRect();
  const double fx = (position.x() - plot.left()) / plot.width(), fy = (plot.bottom() - position.y()) / plot.height();
  return {static_cast<float>(std::clamp(fx, 0.0, 1.0)), static_cast<float>(std::clamp((fy * 256.0 - 0.5) / 255.0, 0.0, 1.0))};
}

kernel::TransferFunction2DSpec Histogram2DPanel::spaceSpec() const {
  kernel::TransferFunction2DSpec spec;
  spec.property = wanted_.property();
  spec.susan = wanted_.susan;
  return spec;
}

// The widgets share one property: they are edited in its space only.
bool Histogram2DPanel::widgetsEditableHere(QString* why) const {
  if (draft_.function.empty() || kernel::propertyKey(draft_) == kernel::propertyKey(spaceSpec())) return true;
  if (why) *why = tr("The 2-D widgets are over %1: switch to that space to edit them").arg(spaceName(draft_));
  return false;
}

void Histogram2DPanel::reloadWidgets() {
  if (drag_ != Drag::None || !document_.isOpen()) return;  // the drag's release commits, then reloads
  draft_ = document_.edits().widgets2D();
  pick(std::min(current_, static_cast<int>(draft_.function.widgets.size()) - 1));
}

void Histogram2DPanel::pick(int index) {
  current_ = index;
  const QSignalBlocker quiet(opacityBox_);
  const bool picked = current_ >= 0 && current_ < static_cast<int>(draft_.function.widgets.size());
  opacityBox_->setEnabled(picked);
  if (picked) opacityBox_->setValue(draft_.function.widgets[static_cast<std::size_t>(current_)].opacity);
  update();
}

bool Histogram2DPanel::commit(const kernel::TransferFunction2DSpec& next) {
  editError_.clear();
  if (next == document_.edits().widgets2D()) {
    reloadWidgets();
    return false;
  }
  try {
    document_.apply(kernel::SetTf2dCommand{next});  // (changed: reloadWidgets takes them from the document)
  } catch (const kernel::InputError& e) {
    editError_ = QString::fromStdString(e.what());
    reloadWidgets();
    return false;
  }
  return true;
}

bool Histogram2DPanel::setWidgetColor(int index, const QColor& color) {
  if (index < 0 || index >= static_cast<int>(draft_.function.widgets.size()) || !color.isValid() || !widgetsEditableHere(&editError_)) return false;
  kernel::TransferFunction2DSpec next = document_.edits().widgets2D();
  next.function.widgets[static_cast<std::size_t>(index)].color = {static_cast<float>(color.redF()), static_cast<float>(color.greenF()),
                                                                  static_cast<float>(color.blueF())};
  return commit(next);
}

bool Histogram2DPanel::setWidgetOpacity(int index, double opacity) {
  if (index < 0 || index >= static_cast<int>(draft_.function.widgets.size()) || !widgetsEditableHere(&editError_)) return false;
  kernel::TransferFunction2DSpec next = document_.edits().widgets2D();
  next.function.widgets[static_cast<std::size_t>(index)].opacity = static_cast<float>(std::clamp(opacity, 0.0, 1.0));
  return commit(next);
}

bool Histogram2DPanel::removeWidget(int index) {
  if (index < 0 || index >= static_cast<int>(draft_.function.widgets.size()) || !widgetsEditableHere(&editError_)) return false;
  kernel::TransferFunction2DSpec next = document_.edits().widgets2D();
  next.function.widgets.erase(next.function.widgets.begin() + index);
  current_ = -1;
  return commit(next);
}

void Histogram2DPanel::setNewShape(lwv::TransferWidget2D::Shape shape) {
  shapeBox_->setCurrentIndex(shape == lwv::TransferWidget2D::Shape::Rectangle ? 0 : 1);
}

QPolygonF Histogram2DPanel::outline(const lwv::TransferWidget2D& w) const {
  return QPolygonF({toPanel(w.x0, w.y0), toPanel(w.x1, w.y0), toPanel(w.topX1, w.y1), toPanel(w.topX0, w.y1)});
}

int Histogram2DPanel::widgetAt(QPointF position) const {
  if (!widgetsEditableHere(nullptr)) return -1;
  for (int i = static_cast<int>(draft_.function.widgets.size()) - 1; i >= 0; --i)  // the one drawn on top first
    if (outline(draft_.function.widgets[static_cast<std::size_t>(i)]).containsPoint(position, Qt::OddEvenFill)) return i;
  return -1;
}

int Histogram2DPanel::cornerAt(QPointF position) const {
  if (current_ < 0 || current_ >= static_cast<int>(draft_.function.widgets.size()) || !widgetsEditableHere(nullptr)) return -1;
  const QPolygonF corners = outline(draft_.function.widgets[static_cast<std::size_t>(current_)]);
  for (int c = 0; c < 4; ++c)
    if (QLineF(corners[c], position).length() <= kGrab) return c;
  return -1;
}

void Histogram2DPanel::mousePressEvent(QMouseEvent* event) {
  if (!hasHistogram() || !plotRect().adjusted(-kGrab, -kGrab, kGrab, kGrab).contains(event->position())) return;
  editError_.clear();
  if (event->button() == Qt::RightButton) {
    removeWidget(widgetAt(event->position()));
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  pressedAt_ = event->position();
  moved_ = false;
  if ((corner_ = cornerAt(pressedAt_)) >= 0) drag_ = Drag::Resize;
  else if (const int hit = widgetAt(pressedAt_); hit >= 0) pick(hit), drag_ = Drag::Move;
  else if (!widgetsEditableHere(&editError_)) drag_ = Drag::None;
  else if (draft_.function.widgets.size() >= lwv::kMaxWidgets2D) editError_ = tr("At most 32 widgets: delete one first"), drag_ = Drag::None;
  else pick(-1), drag_ = Drag::Create;
  if (drag_ != Drag::None && current_ >= 0) pressed_ = draft_.function.widgets[static_cast<std::size_t>(current_)];
  update();
}

void Histogram2DPanel::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) return;
  if (!moved_ && QLineF(pressedAt_, event->position()).length() < kMinDrag) return;
  if (!moved_ && drag_ == Drag::Create) {  // the widget appears once the press moves: a click draws none
    if (draft_.function.empty()) {
      const auto widgets = std::move(draft_.function);
      draft_ = spaceSpec();  // the first widget sets the space all of them live in
      draft_.function = widgets;
    }
    lwv::TransferWidget2D w;
    w.shape = shapeBox_->currentIndex() == 1 ? lwv::TransferWidget2D::Shape::Trapezoid : lwv::TransferWidget2D::Shape::Rectangle;
    w.color = newColour(draft_.function.widgets.size());
    w.opacity = kNewOpacity;
    const kernel::EditDocument& edits = document_.edits();
    for (auto b : edits.sets().selection)  // the selection's widget: it classifies the voxels the histogram shows
      if (!edits.sets().locks.count(b)) w.branches.push_back(b);
    if (!edits.sets().selection.empty() && w.branches.empty()) {
      editError_ = tr("The selected branches are locked: unlock them to give them a widget");
      drag_ = Drag::None;
      update();
      return;
    }
    draft_.function.widgets.push_back(w);
    current_ = static_cast<int>(draft_.function.widgets.size()) - 1;
    pressed_ = w;
  }
  moved_ = true;
  dragTo(event->position());
  update();  // only the panel: the widgets change on release
}

void Histogram2DPanel::dragTo(QPointF position) {
  auto& w = draft_.function.widgets[static_cast<std::size_t>(current_)];
  const bool trapezoid = w.shape == lwv::TransferWidget2D::Shape::Trapezoid;
  const auto [px, py] = fromPanel(position);
  if (drag_ == Drag::Create) {
    const auto [ax, ay] = fromPanel(pressedAt_);
    w.x0 = std::min(ax, px), w.x1 = std::max(ax, px), w.y0 = std::min(ay, py), w.y1 = std::max(ay, py);
    const float inset = trapezoid ? (w.x1 - w.x0) / 4 : 0.f;
    w.topX0 = w.x0 + inset, w.topX1 = w.x1 - inset;
    return;
  }
  w = pressed_;
  if (drag_ == Drag::Move) {  // by the hand's offset, kept inside the space
    const QRectF plot = plotRect();
    const double dx = (position.x() - pressedAt_.x()) / plot.width(), dy = (pressedAt_.y() - position.y()) / plot.height() * 256.0 / 255.0;
    const auto fx = static_cast<float>(std::clamp(dx, -static_cast<double>(std::min(w.x0, w.topX0)), 1.0 - std::max(w.x1, w.topX1)));
    const auto fy = static_cast<float>(std::clamp(dy, -static_cast<double>(w.y0), 1.0 - w.y1));
    w.x0 += fx, w.x1 += fx, w.topX0 += fx, w.topX1 += fx, w.y0 += fy, w.y1 += fy;
    return;
  }
  const bool top = corner_ >= 2, right = corner_ == 1 || corner_ == 2;  // Resize: the corner follows the hand
  if (top) w.y1 = std::max(py, w.y0);
  else w.y0 = std::min(py, w.y1);
  float& lo = trapezoid && top ? w.topX0 : w.x0;
  float& hi = trapezoid && top ? w.topX1 : w.x1;
  if (right) hi = std::max(px, lo);
  else lo = std::min(px, hi);
  if (!trapezoid) w.topX0 = w.x0, w.topX1 = w.x1;
}

void Histogram2DPanel::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || drag_ == Drag::None) return;
  const Drag was = drag_;
  drag_ = Drag::None;
  if (moved_) commit(draft_);
  else if (was == Drag::Create) pick(-1);  // a click on an empty spot picks nothing
  else reloadWidgets();
}

void Histogram2DPanel::mouseDoubleClickEvent(QMouseEvent* event) {
  const int hit = event->button() == Qt::LeftButton ? widgetAt(event->position()) : -1;
  if (hit < 0) return;
  const auto& c = draft_.function.widgets[static_cast<std::size_t>(hit)].color;
  const QColor chosen = QColorDialog::getColor(QColor::fromRgbF(c[0], c[1], c[2]), this, tr("Widget colour"));
  if (chosen.isValid()) setWidgetColor(hit, chosen);
}

void Histogram2DPanel::keyPressEvent(QKeyEvent* event) {
  if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && current_ >= 0) {
    removeWidget(current_);
    return;
  }
  QWidget::keyPressEvent(event);
}

void Histogram2DPanel::drawWidgets(QPainter& p) const {
  if (draft_.function.empty() || !widgetsEditableHere(nullptr)) return;
  p.save();
  p.setClipRect(plotRect().adjusted(-kGrab, -kGrab, kGrab, kGrab));
  p.setRenderHint(QPainter::Antialiasing);
  for (std::size_t i = 0; i < draft_.function.widgets.size(); ++i) {
    const auto& w = draft_.function.widgets[i];
    const QColor colour = QColor::fromRgbF(w.color[0], w.color[1], w.color[2]);
    QColor fill = colour;
    fill.setAlphaF(0.15f + 0.5f * w.opacity);
    const bool picked = static_cast<int>(i) == current_;
    p.setPen(QPen(picked ? QColor(255, 220, 80) : colour, picked ? 2.0 : 1.2));
    p.setBrush(fill);
    const QPolygonF shape = outline(w);
    p.drawPolygon(shape);
    if (!picked) continue;
    p.setBrush(QColor(255, 220, 80));
    for (const QPointF& corner : shape) p.drawRect(QRectF(corner - QPointF(3, 3), QSizeF(6, 6)));
  }
  p.restore();
}

QString Histogram2DPanel::statusText() const {
  QString line;
  if (!error_.isEmpty()) line = error_;
  else if (!document_.isOpen()) line = tr("Open a volume to see its 2-D histogram");
  else if (!hasHistogram()) line = tr("Counting… (the SUSAN field takes a few seconds the first time)");
  else {
    const auto& h = *histogram_;
    line = shown_.branches.empty() ? tr("Every voxel") : tr("The %n selected branch(es)' voxels", nullptr, static_cast<int>(shown_.branches.size()));
    line += tr(", log-scaled counts");
    if (h.excludedBorder) line += tr("; %1 border voxels left out (their SUSAN mask leaves the grid)").arg(h.excludedBorder);
    QString why;
    if (!editError_.isEmpty()) line += "\n" + editError_;
    else if (!widgetsEditableHere(&why)) line += "\n" + why;
  }
  return line;
}

// Three lines, whatever they say: the plot must not move under the hand when a message comes or goes.
QRectF Histogram2DPanel::statusRect() const {
  const QRectF room = QRectF(rect()).adjusted(8, controlsBottom() + 2, -8, 0);
  return {room.left(), room.top(), room.width(), 3.0 * fontMetrics().lineSpacing()};
}

void Histogram2DPanel::drawTitle(QPainter& p) const {
  p.setPen(error_.isEmpty() && editError_.isEmpty() ? QColor(200, 200, 200) : QColor(255, 140, 120));
  p.save();
  p.setClipRect(statusRect());
  p.drawText(statusRect(), Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap, statusText());
  p.restore();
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
  p.drawText(QRectF(0, plot.bottom() + 36, width(), 14), Qt::AlignHCenter | Qt::AlignTop, tr("intensity (the volume's units)"));
  p.drawText(QRectF(8, plot.top() - 18, width() - 16, 14), Qt::AlignLeft | Qt::AlignTop, propertyTitle(shown_, h));
}

}  // namespace lwv::studio
