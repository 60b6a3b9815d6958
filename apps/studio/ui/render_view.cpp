#include "ui/render_view.hpp"

#include <QCoreApplication>
#include <QMessageBox>

#include <QInputDialog>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "core/common/input_error.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "model/view_navigation.hpp"
#include "model/orientation_marker.hpp"
#include "ui/image_convert.hpp"
#include "ui/selection_outline.hpp"

namespace lwv::studio {

namespace {

constexpr double kTargetInteractiveMs = 40.0;  // coarse frames aim at this while the camera moves
constexpr double kTargetFirstMs = 20.0;        // a progressive first frame aims at this (issue 27: ≤ 50 ms)

}  // namespace

std::optional<EditMode> editModeNamed(const QString& name) {
  static const std::pair<const char*, EditMode> kNames[] = {{"navigate", EditMode::Navigate}, {"paint", EditMode::Paint},
                                                            {"sketch", EditMode::Sketch},     {"annotate", EditMode::Annotate},
                                                            {"split", EditMode::Split}};
  for (const auto& [word, mode] : kNames)
    if (name == QLatin1String(word)) return mode;
  return std::nullopt;
}

RenderView::RenderView(StudioDocument& document, QWidget* parent) : QWidget(parent), document_(document) {
  worker_ = std::make_unique<RenderWorker>(
      [&document](const FrameRequest& request, const std::atomic<bool>& cancel, lwv::RenderStats& stats) {
        return document.renderFrame(request, &cancel, &stats);
      });
  document_.addRenderWorker(worker_.get());
  connect(worker_.get(), &RenderWorker::frameReady, this, &RenderView::showFrame);
  connect(worker_.get(), &RenderWorker::failed, this, [this](quint64, const QString& text) { emit message(text); });
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(64, 64);
  refineTimer_.setSingleShot(true);
  refineTimer_.setInterval(250);
  connect(&refineTimer_, &QTimer::timeout, this, &RenderView::refineSoon);
  antsTimer_.setInterval(120);
  connect(&antsTimer_, &QTimer::timeout, this, [this] {
    antsOffset_ = (antsOffset_ + 1) % 8;
    update();
  });
  labelTimer_.setSingleShot(true);
  labelTimer_.setInterval(2500);
  connect(&labelTimer_, &QTimer::timeout, this, [this] {
    label_.clear();
    update();
  });
  textProvider_ = [this] { return QInputDialog::getText(this, tr("Annotation"), tr("Text:")); };
  connect(&document_, &StudioDocument::changed, this, [this] {
    fullFrameValid_ = false;
    requestProgressive();
    refineTimer_.start();  // the outline follows the selection once the view is still
  });
  connect(&document_, &StudioDocument::viewChanged, this, [this] {
    fullFrameValid_ = false;
    ++outlineGeneration_;  // an outline on its way shows the view before
    if (!outline_.empty()) setOutline({});
    if (drag_ == Drag::Rotate || drag_ == Drag::Pan) requestRender(pendingScale_, true);
    else requestProgressive();  // a preset, Home, a loaded session: one change, not a drag
  });
  // Each batch of a stroke's points: a coarse frame that is let finish, then the full one (which
  // the next batch's request cancels), so that the painting shows while the hand moves on.
  connect(&document_, &StudioDocument::strokeProgressed, this, [this] {
    fullFrameValid_ = false;
    requestProgressive();
  });
  connect(&document_, &StudioDocument::strokeFailed, this, [this](const QString& text) {
    if (drag_ == Drag::Paint) drag_ = Drag::None;
    emit message(text);
  });
  connect(&document_, &StudioDocument::opened, this, [this] {
    kernel::SessionView v = document_.view();
    v.width = static_cast<std::uint32_t>(std::max(1, width())), v.height = static_cast<std::uint32_t>(std::max(1, height()));
    document_.setView(v);
    cancelPending();
    fullFrameValid_ = false;
    requestProgressive();  // (not refine(): the GUI thread does not wait for the new volume's frame)
  });
}

void RenderView::setMode(EditMode mode) {
  cancelPending();
  mode_ = mode;
  setCursor(mode == EditMode::Navigate ? Qt::OpenHandCursor : Qt::CrossCursor);
  update();
}

void RenderView::cancelPending() {
  if (pendingTransfer_) emit message(tr("Style transfer cancelled"));
  pendingTransfer_ = 0;
  arrow_.clear(), source_.clear();
  if (drag_ == Drag::Paint) document_.cancelToolStroke();
  drag_ = Drag::None;
  stroke_.clear();
  update();
}

QImage RenderView::frame() { return grab().toImage(); }

void RenderView::setCrosshairMarker(std::optional<std::array<int, 3>> voxel) {
  if (voxel == crosshair_) return;
  crosshair_ = voxel;
  update();
}

void RenderView::stopRendering() {
  if (stopped_) return;
  stopped_ = true;
  document_.removeRenderWorker(worker_.get());
  worker_->stop();
  outlineWorker_.reset();  // the outline being traced is finished, none waiting starts (the document may go next)
}

// The request carries the view and settings of now: the worker renders them whatever the GUI does next.
quint64 RenderView::requestRender(double imageScale, bool interactive) {
  pendingScale_ = imageScale;
  if (!document_.isOpen() || stopped_) return 0;
  FrameRequest request;
  request.view = document_.view();
  request.settings = document_.settings();
  request.settings.imageScale = imageScale;
  request.interactive = interactive;
  return lastRequestId_ = worker_->request(request);
}

double RenderView::coarseScaleFor(double targetMs) const {
  return lastFullMs_ > 0 ? std::clamp(std::sqrt(targetMs / lastFullMs_), 0.1, 1.0) : 0.5;
}

quint64 RenderView::requestProgressive() {
  if (!document_.isOpen() || stopped_) return 0;
  pendingScale_ = 1.0;
  FrameRequest request;
  request.view = document_.view();
  request.settings = document_.settings();
  // (The coarse stage marches at twice the step: about half the samples a ray of that scale takes.)
  const double coarse = coarseScaleFor(kTargetFirstMs);
  if (coarse < 1.0) request.coarseScale = coarse;
  return refineId_ = lastRequestId_ = worker_->request(request);
}

void RenderView::showFrame(quint64 id, const QImage& image, double milliseconds, quint64 samples, double imageScale) {
  // A newer frame is already on screen (a progressive request's coarse and full frames share an id).
  if (id < shownId_ || (id == shownId_ && imageScale <= shownScale_)) return;
  shownId_ = id;
  shownScale_ = imageScale;
  image_ = image;
  if (imageScale >= 1.0) lastFullMs_ = milliseconds;
  // Only the newest request's full frame shows the current view and tables.
  fullFrameValid_ = imageScale >= 1.0 && id == lastRequestId_;
  emit frameRendered(milliseconds, samples, imageScale);
  if (id == refineId_ && imageScale >= 1.0) updateOutline();
  update();
}

// The view is still: a full frame on the worker, then the outline.
void RenderView::refineSoon() {
  if (!document_.isOpen() || stopped_) return;
  if (fullFrameValid_) return updateOutline();
  refineId_ = requestRender(1.0, false);
}

void RenderView::refine() {
  if (!document_.isOpen() || stopped_) return;
  refineTimer_.stop();  // refined now: nothing left for the timer
  pendingScale_ = 1.0;
  if (!fullFrameValid_) {  // the last full frame still shows this view and these tables
    const quint64 id = refineId_ = requestRender(1.0, false);
    const auto frame = worker_->waitUntilIdle();
    if (frame && frame->id == id) showFrame(frame->id, frame->image, frame->stats.milliseconds, frame->stats.samples, frame->imageScale);
  }
  updateOutline();
  waitForOutline();
}

// The selection's outline in the view of now, traced on the outline worker (a quarter of a second
// of rays on the chest with the CPU renderer: never on the GUI thread). A newer request, a camera
// move or a pigtail's outline meanwhile makes its result stale: it is dropped.
void RenderView::updateOutline() {
  // A stroke running: the selection is read once it ends (its `changed` refines the view again).
  // Reading it now would settle the stroke — the GUI thread waiting for every batch queued, which
  // it did after each full frame that came between two batches (the CUDA renderer's do).
  if (document_.toolStrokeInProgress()) return;
  const quint64 generation = ++outlineGeneration_;
  const std::set<lwv::BranchId> selection = document_.edits().sets().selection;
  if (selection.empty() || !document_.isOpen() || stopped_) return setOutline({});
  const kernel::SessionView view = document_.view();
  const lwv::RenderSettings settings = document_.settings();
  outlineWorker_->post([this, view, settings, selection, generation] {
    std::vector<QLineF> lines;
    QString error;
    try {
      const auto trace = [&](const std::vector<lwv::PixelPoint>& pixels) { return document_.traceView(view, settings, pixels); };
      const auto stale = [this, generation] { return generation != outlineGeneration_.load(); };
      lines = selectionOutline(trace, static_cast<int>(view.width), static_cast<int>(view.height), selection, 4, stale);
    } catch (const kernel::InputError& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(this, [this, lines = std::move(lines), error, generation] {
      if (generation != outlineGeneration_) return;
      if (!error.isEmpty()) emit message(error);
      setOutline(lines);
    }, Qt::QueuedConnection);
  });
}

void RenderView::waitForOutline() {
  if (!outlineWorker_) return;
  outlineWorker_->waitUntilIdle();
  QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);  // its result, queued to this view
}

void RenderView::setOutline(std::vector<QLineF> lines) {
  outline_ = std::move(lines);
  if (outline_.empty()) antsTimer_.stop();
  else if (!antsTimer_.isActive()) antsTimer_.start();
  update();
}

void RenderView::interacted() {
  // Coarse while moving: the image scale at which a frame takes about kTargetInteractiveMs.
  const double scale = lastFullMs_ > 0 ? std::clamp(std::sqrt(kTargetInteractiveMs / lastFullMs_), 0.25, 1.0) : 0.5;
  ++outlineGeneration_;  // (an outline on its way shows the view before the move)
  outline_.clear();
  requestRender(scale, true);
  refineTimer_.start();
}

// Bottom left: the volume's axes as the camera sees them (model/orientation_marker.hpp), red,
// green and blue for x, y and z as in Slicer, the nearer arrows over the farther.
void RenderView::drawOrientationMarker(QPainter& p) const {
  constexpr double kLength = 28.0, kMargin = 14.0;
  const QPointF origin(kMargin + kLength, height() - kMargin - kLength);
  static const QColor kColours[] = {QColor(230, 80, 80), QColor(90, 200, 90), QColor(90, 140, 240)};
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  for (const MarkerArrow& arrow : orientationMarker(document_.camera(), document_.bundle().volume.orientation)) {
    const QPointF tip = origin + QPointF(arrow.x, arrow.y) * kLength;
    const QColor colour = arrow.depth < 0 ? kColours[arrow.axis].darker(150) : kColours[arrow.axis];
    p.setPen(QPen(colour, 2.0, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(origin, tip);
    p.drawText(QRectF(tip.x() - 8, tip.y() - 8, 16, 16), Qt::AlignCenter, QString(QChar(arrow.label)));
  }
  p.restore();
}

void RenderView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  QLinearGradient background(0, 0, 0, height());
  background.setColorAt(0, QColor(58, 62, 70));
  background.setColorAt(1, QColor(24, 26, 30));
  p.fillRect(rect(), background);
  if (!image_.isNull()) p.drawImage(rect(), image_);
  if (!document_.isOpen()) {
    p.setPen(QColor(200, 200, 200));
    p.drawText(rect(), Qt::AlignCenter, tr("File ▸ Open… a volume or a bundle"));
    return;
  }
  if (!outline_.empty()) {  // marching ants: black and white dashes moving along the outline
    QPen white(Qt::white, 1.0), black(Qt::black, 1.0, Qt::CustomDashLine);
    black.setDashPattern({4, 4});
    black.setDashOffset(antsOffset_);
    p.setPen(white);
    p.drawLines(outline_.data(), static_cast<int>(outline_.size()));
    p.setPen(black);
    p.drawLines(outline_.data(), static_cast<int>(outline_.size()));
  }
  if (drag_ == Drag::Paint && hand_.points().size() > 1) {  // the stroke's trace, as the hand drew it
    QPainterPath path(QPointF(hand_.points().front().x, hand_.points().front().y));
    for (const auto& q : hand_.points()) path.lineTo(q.x, q.y);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(255, 255, 255, 110), 1.5, Qt::SolidLine, Qt::RoundCap));
    p.drawPath(path);
  }
  if (stroke_.size() > 1 && (drag_ == Drag::Sketch)) {
    QPainterPath path(stroke_.front());
    for (const auto& q : stroke_) path.lineTo(q);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor::fromRgbF(sketchColor_[0], sketchColor_[1], sketchColor_[2]), 2.5, Qt::SolidLine, Qt::RoundCap));
    if (mode_ == EditMode::Annotate || pendingTransfer_) p.setPen(QPen(QColor(255, 230, 80), 2.0, Qt::DashLine));
    if (mode_ == EditMode::Split) p.setPen(QPen(QColor(240, 240, 240), 1.5, Qt::DashDotLine));  // a knife, not paint
    p.drawPath(path);
  }
  if (mode_ == EditMode::Paint && underMouse() && toolOperation_) {  // the brush: how far seeds may grow
    const double r = toolOperation_().brush;
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(255, 255, 255, 160), 1.0, Qt::DotLine));
    p.drawEllipse(cursor_, r, r);
  }
  if (crosshair_) {  // the slices' crosshair where it lies (in front of or behind what shows)
    const auto& v = document_.bundle().volume;
    const lwv::Vec3 world{(*crosshair_)[0] * v.spacing[0], (*crosshair_)[1] * v.spacing[1], (*crosshair_)[2] * v.spacing[2]};
    double px = 0, py = 0;
    if (lwv::projectToPixel(document_.camera(), document_.view().viewport(), world, px, py)) {
      p.setRenderHint(QPainter::Antialiasing);
      for (const auto& [colour, width] : {std::pair{QColor(0, 0, 0, 160), 3.0}, std::pair{QColor(255, 230, 60), 1.5}}) {
        p.setPen(QPen(colour, width));
        p.drawLine(QPointF(px - 7, py), QPointF(px - 2, py));
        p.drawLine(QPointF(px + 2, py), QPointF(px + 7, py));
        p.drawLine(QPointF(px, py - 7), QPointF(px, py - 2));
        p.drawLine(QPointF(px, py + 2), QPointF(px, py + 7));
      }
    }
  }
  drawOrientationMarker(p);
  if (shownScale_ < 1.0) {  // a coarse image on screen: the full one is on its way
    p.setPen(QColor(230, 230, 230, 200));
    p.drawText(rect().adjusted(8, 8, -10, -8), Qt::AlignBottom | Qt::AlignRight, tr("refining…"));
  }
  QString text = label_;
  if (pendingTransfer_ == 1) text = tr("Style transfer: draw over the source feature (Esc cancels)");
  if (pendingTransfer_ == 2) text = tr("Style transfer: now draw over the destination");
  if (!text.isEmpty()) {
    p.setPen(Qt::white);
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 1.3);
    p.setFont(f);
    p.drawText(rect().adjusted(12, 8, -12, -8), Qt::AlignTop | Qt::AlignLeft, text);
  }
}

void RenderView::resizeEvent(QResizeEvent*) {
  kernel::SessionView v = document_.view();
  v.width = static_cast<std::uint32_t>(std::max(1, width())), v.height = static_cast<std::uint32_t>(std::max(1, height()));
  document_.setView(v);
  interacted();
}

bool RenderView::inside(const QPointF& p) const { return p.x() >= 0 && p.y() >= 0 && p.x() < width() && p.y() < height(); }

void RenderView::mousePressEvent(QMouseEvent* e) {
  setFocus();
  last_ = cursor_ = pressed_ = e->position();
  dragged_ = false;
  if (!document_.isOpen()) return;
  const bool navigate = e->button() == Qt::RightButton || e->button() == Qt::MiddleButton ||
                        (e->button() == Qt::LeftButton && (mode_ == EditMode::Navigate || e->modifiers() & Qt::AltModifier));
  if (navigate) {
    const bool panning = e->button() == Qt::MiddleButton || e->modifiers() & Qt::ShiftModifier;
    drag_ = panning ? Drag::Pan : Drag::Rotate;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  hand_.start({e->position().x(), e->position().y(), e->timestamp()});
  if (mode_ == EditMode::Paint) {
    if (!toolOperation_) return emit message(tr("Choose a tool in the palette first"));
    try {
      document_.beginToolStroke(toolOperation_());  // returns at once: the stroke runs on a worker
      drag_ = Drag::Paint;
      document_.addToolPoint({e->position().x(), e->position().y()});
    } catch (const kernel::InputError& err) {
      drag_ = Drag::None;
      emit message(QString::fromStdString(err.what()));
    }
    update();
    return;
  }
  drag_ = Drag::Sketch;  // sketch, annotate and split: collect the stroke, act when it ends
  stroke_ = {e->position()};
}

void RenderView::mouseMoveEvent(QMouseEvent* e) {
  const QPointF d = e->position() - last_;
  cursor_ = e->position();
  if (drag_ == Drag::Paint || drag_ == Drag::Sketch) hand_.add({e->position().x(), e->position().y(), e->timestamp()});
  if ((drag_ == Drag::Rotate || drag_ == Drag::Pan) && !dragged_) {  // a click moves less than this
    const QPointF moved = e->position() - pressed_;
    if (std::hypot(moved.x(), moved.y()) < 3.0) return;
    dragged_ = true;
  }
  switch (drag_) {
    case Drag::Rotate:
      rotate(-0.4 * d.x(), 0.4 * d.y());
      break;
    case Drag::Pan:
      pan(d.x(), d.y());
      break;
    case Drag::Paint:  // handed over, nothing computed here: the stroke queue takes it
      if (inside(e->position())) document_.addToolPoint({e->position().x(), e->position().y()});
      break;
    case Drag::Sketch:
      if (inside(e->position())) stroke_.push_back(e->position());
      break;
    case Drag::None:
      break;
  }
  last_ = e->position();
  update();
}

void RenderView::mouseReleaseEvent(QMouseEvent* e) {
  const Drag was = drag_;
  drag_ = Drag::None;
  setCursor(mode_ == EditMode::Navigate ? Qt::OpenHandCursor : Qt::CrossCursor);
  if (was == Drag::Rotate && !dragged_ && e->button() == Qt::LeftButton && mode_ == EditMode::Navigate) {
    emit clicked(e->position());
  } else if (was == Drag::Paint) {
    document_.finishToolStroke();  // recorded when the worker is done (StudioDocument::changed)
  } else if (was == Drag::Sketch) {
    drag_ = Drag::Sketch;  // keep drawing the stroke until it is handled
    if (mode_ == EditMode::Annotate) finishAnnotation();
    else if (mode_ == EditMode::Split) finishSplit();
    else finishSketch();
    drag_ = Drag::None;
    stroke_.clear();
  }
  update();
}

std::vector<lwv::PixelPoint> RenderView::strokePoints() const {
  std::vector<lwv::PixelPoint> points;
  for (const auto& q : stroke_)
    if (inside(q)) points.push_back({q.x(), q.y()});
  return points;
}

void RenderView::applyOrReport(const kernel::SessionOperation& operation) {
  try {
    emit message(QString::fromStdString(kernel::reportLine(document_.apply(operation))));
  } catch (const kernel::InputError& e) {
    emit message(QString::fromStdString(e.what()));
  }
}

// Before a pigtail acts, what it will remove is outlined (one frame at least), and a removal of a
// branch that fills half the view or more is asked about. False: the user said no.
bool RenderView::confirmPigtail(const std::vector<lwv::PixelPoint>& points) {
  const auto removal = document_.pigtailTarget(points);
  if (!removal) return true;  // the shaft decides: what it covers is what the stroke covered
  ++outlineGeneration_;  // (the selection's outline on its way would replace this one)
  setOutline(selectionOutline(document_, removal->branches));
  repaint();
  if (removal->viewShare < kernel::kLargeRemovalShare) return true;  // the frame after shows it gone
  QStringList ids;
  for (lwv::BranchId b : removal->branches) ids << QString::number(b);
  const QString what = removal->branches.size() == 1 ? tr("branch %1").arg(ids.front()) : tr("branches %1").arg(ids.join(", "));
  const QString question =
      tr("The pigtail removes %1, which fills %2 % of the view. Remove it?").arg(what).arg(std::lround(100 * removal->viewShare));
  const bool yes = confirm_ ? confirm_(question)
                            : QMessageBox::question(this, tr("Remove a large feature?"), question) == QMessageBox::Yes;
  if (!yes) {
    refine();  // the selection's outline again
    emit message(tr("Pigtail cancelled: %1 stays").arg(what));
  }
  return yes;
}

void RenderView::finishSketch() {
  const auto points = strokePoints();
  kernel::Recognition recognition;
  try {
    recognition = kernel::recognizeSketch(document_.host(), kernel::strokeThrough(points), "the stroke");
  } catch (const kernel::InputError& e) {
    emit message(QString::fromStdString(e.what()));
    return;
  }
  if (pendingTransfer_ == 1) {
    source_ = points;
    pendingTransfer_ = 2;
    return;
  }
  kernel::SketchOperation op;
  op.color = sketchColor_;
  op.gesture = recognition.gesture;  // as a parsed session has it (the report reads it)
  if (pendingTransfer_ == 2) {
    op.gesture = "arrow";
    op.points = arrow_, op.source = source_, op.destination = points;
    pendingTransfer_ = 0;
    label_ = tr("style transfer");
    emit gestureRecognized(label_);
    applyOrReport(op);
    labelTimer_.start();
    return;
  }
  label_ = recognition.gesture.empty() ? tr("colored line") : QString::fromStdString(recognition.gesture);
  emit gestureRecognized(label_);
  labelTimer_.start();
  if (recognition.gesture == "arrow" && document_.edits().sets().selection.empty()) {
    arrow_ = points;  // nothing selected to ghost: the arrow starts a style transfer
    pendingTransfer_ = 1;
    update();
    return;
  }
  if (recognition.gesture == "pigtail" && !confirmPigtail(points)) return;
  op.points = points;
  applyOrReport(op);
}

void RenderView::finishAnnotation() {
  const auto points = strokePoints();
  if (points.empty()) return;
  const QString text = textProvider_ ? textProvider_() : QString();
  if (text.trimmed().isEmpty()) return;
  applyOrReport(kernel::AnnotateOperation{points, text.toStdString()});
}

void RenderView::finishSplit() {
  const auto points = strokePoints();
  if (points.size() < 2) return;
  applyOrReport(kernel::SplitOperation{points});  // the new branch appears in the branch list; the image is unchanged until one side is edited
}

void RenderView::rotate(double degreesAzimuth, double degreesElevation) {
  document_.setView(orbited(document_.view(), degreesAzimuth, degreesElevation));
  interacted();
}

void RenderView::pan(double dx, double dy) {
  document_.setView(panned(document_.view(), dx, dy));
  interacted();
}

void RenderView::zoomBy(double factor) {
  document_.setView(zoomed(document_.view(), factor));
  interacted();
}

void RenderView::wheelEvent(QWheelEvent* e) {
  if (!document_.isOpen()) return;
  zoomBy(std::pow(1.1, e->angleDelta().y() / 120.0));
}

std::vector<std::pair<QString, QString>> RenderView::viewKeys() {
  return {{tr("Rotate the camera 5°"), tr("Left, Right, Up, Down (in the view)")},
          {tr("Zoom in / out"), tr("+ / − or the mouse wheel")},
          {tr("Rotate / pan the camera"), tr("Drag / Shift+drag in Navigate mode (F1)")},
          {tr("Cancel a pending style transfer or stroke"), tr("Esc")}};
}

void RenderView::keyPressEvent(QKeyEvent* e) {
  if (!document_.isOpen()) return QWidget::keyPressEvent(e);
  switch (e->key()) {
    case Qt::Key_Left: rotate(5, 0); break;
    case Qt::Key_Right: rotate(-5, 0); break;
    case Qt::Key_Up: rotate(0, 5); break;
    case Qt::Key_Down: rotate(0, -5); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomBy(1.1); break;
    case Qt::Key_Minus: zoomBy(1 / 1.1); break;
    case Qt::Key_Escape: cancelPending(); return;
    default: QWidget::keyPressEvent(e); return;
  }
  refineTimer_.stop();  // a key is one change: a coarse first frame, then the full one at once
  requestProgressive();
}

}  // namespace lwv::studio
