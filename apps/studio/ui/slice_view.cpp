#include "ui/slice_view.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "core/common/input_error.hpp"

namespace lwv::studio {

namespace {

// Slicer's colours: the red (axial), green (coronal) and yellow (sagittal) slice views.
QColor colourOf(SliceAxis axis) {
  switch (axis) {
    case SliceAxis::Axial: return QColor(240, 80, 70);
    case SliceAxis::Coronal: return QColor(110, 200, 90);
    case SliceAxis::Sagittal: return QColor(240, 210, 70);
  }
  return Qt::white;
}

constexpr double kClickSlop = 3.0;  // pixels a press may move and still be a click
constexpr double kZoomPerNotch = 1.25;
constexpr double kMinZoom = 0.25, kMaxZoom = 64.0;  // (a 512² slice: two screen pixels to 32 voxels across a view)
constexpr float kOverlayStep = 0.1f;

}  // namespace

SliceView::SliceView(StudioDocument& document, SliceState& state, SliceAxis axis, QWidget* parent)
    : QWidget(parent), document_(document), state_(state), axis_(axis) {
  setObjectName(QStringLiteral("slice:") + sliceAxisName(axis).toLower());
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(64, 64);
  setCursor(Qt::CrossCursor);
  connect(&state_, &SliceState::volumeChanged, this, [this] {
    updateGeometry();
    invalidate();
  });
  connect(&state_, &SliceState::crosshairChanged, this, [this] {
    if (sliceIndex() != imageIndex_) dirty_ = true;  // another slice; else only the lines move
    update();
  });
  connect(&state_, &SliceState::windowLevelChanged, this, &SliceView::invalidate);
  connect(&state_, &SliceState::overlayChanged, this, &SliceView::invalidate);
  connect(&document_, &StudioDocument::strokeFailed, this, [this](const QString& text) {
    if (drag_ != Drag::Paint) return;  // (the 3-D view's own stroke: it says so itself)
    drag_ = Drag::None;
    stroke_.clear();
    emit message(text);
  });
  connect(&document_, &StudioDocument::strokeProgressed, this, [this] {
    // A stroke's batch applied (in this view or another): the overlay follows it while it runs.
    if (document_.strokeOverlayColours().empty()) return;
    colours_ = document_.strokeOverlayColours();
    invalidate();
  });
  connect(&document_, &StudioDocument::changed, this, [this] {
    // The colours (and, after a split, the labels) are read again — here, not in paintEvent:
    // reading the tables settles a stroke, which the GUI thread must not wait for while one runs
    // (a `changed` may come mid-stroke from the property worker; the stroke's end sends another).
    if (!document_.isOpen() || document_.toolStrokeInProgress()) return;
    colours_ = overlayColours(document_.edits().table());
    invalidate();
  });
  if (document_.isOpen()) updateGeometry();
}

void SliceView::updateGeometry() {
  if (!document_.isOpen()) return;
  const auto& v = document_.bundle().volume;
  geometry_ = sliceGeometry(axis_, v.dims, v.spacing, v.orientation);
}

void SliceView::invalidate() {
  dirty_ = true;
  update();
}

int SliceView::sliceIndex() const { return state_.crosshair()[static_cast<std::size_t>(geometry_.nAxis)]; }

const QImage& SliceView::sliceImage() {
  if (!dirty_ || !document_.isOpen()) return image_;
  if (colours_.empty() && !document_.toolStrokeInProgress()) colours_ = overlayColours(document_.edits().table());
  const auto& volume = document_.bundle().volume;
  SliceStyle style;
  style.windowLevel = state_.windowLevel();
  style.overlayOpacity = state_.overlayOpacity();
  imageIndex_ = sliceIndex();
  image_ = studio::sliceImage(volume.view(), document_.labels(), colours_, geometry_, imageIndex_, style);
  dirty_ = false;
  return image_;
}

QRectF SliceView::fittedRect() const {
  const double w = std::max(1, geometry_.width) * geometry_.pixelWidth, h = std::max(1, geometry_.height) * geometry_.pixelHeight;
  const double scale = std::min(width() / w, height() / h);
  const double dw = w * scale, dh = h * scale;
  return {(width() - dw) / 2, (height() - dh) / 2, dw, dh};
}

QRectF SliceView::imageRect() const {
  const QRectF fitted = fittedRect();
  const QPointF centre = fitted.center() + pan_;
  const QSizeF size = fitted.size() * zoom_;
  return {centre.x() - size.width() / 2, centre.y() - size.height() / 2, size.width(), size.height()};
}

void SliceView::zoomAbout(const QPointF& anchor, double factor) {
  const double zoom = std::clamp(zoom_ * factor, kMinZoom, kMaxZoom);
  if (!std::isfinite(zoom) || zoom == zoom_) return;
  // The point under the anchor stays there: the image's centre moves away from the anchor by the
  // zoom's ratio.
  const QPointF centre = imageRect().center();
  const QPointF moved = anchor + (centre - anchor) * (zoom / zoom_);
  zoom_ = zoom;
  pan_ = moved - fittedRect().center();
  update();
}

void SliceView::resetZoom() {
  zoom_ = 1.0;
  pan_ = {};
  update();
}

QPointF SliceView::positionOf(const std::array<int, 3>& voxel) const {
  const auto p = geometry_.pixelOf(voxel);
  const QRectF r = imageRect();
  return {r.left() + (p[0] + 0.5) * r.width() / std::max(1, geometry_.width),
          r.top() + (p[1] + 0.5) * r.height() / std::max(1, geometry_.height)};
}

std::optional<std::array<int, 3>> SliceView::voxelAt(const QPointF& position) const {
  const QRectF r = imageRect();
  if (!document_.isOpen() || r.isEmpty()) return std::nullopt;
  const int column = static_cast<int>(std::floor((position.x() - r.left()) / r.width() * geometry_.width));
  const int row = static_cast<int>(std::floor((position.y() - r.top()) / r.height() * geometry_.height));
  if (column < 0 || row < 0 || column >= geometry_.width || row >= geometry_.height) return std::nullopt;
  return geometry_.voxelAt(column, row, sliceIndex());
}

std::vector<std::pair<QString, QString>> SliceView::viewKeys() {
  return {{tr("Slice views: window/level"), tr("Left-drag (right: wider, down: brighter)")},
          {tr("Slice views: move the crosshair"), tr("Click, Shift+drag or Shift+move; a click in the 3-D view (Navigate)")},
          {tr("Slice views: next / previous slice"), tr("Mouse wheel, Up / Down, Page Up / Page Down")},
          {tr("Slice views: zoom about the mouse"), tr("Ctrl+wheel, right-drag (up: closer)")},
          {tr("Slice views: pan"), tr("Middle-drag")},
          {tr("Slice views: fit the slice to the view"), tr("R")},
          {tr("Slice views: labels' overlay more / less opaque"), tr("] / [")}};
}

std::optional<lwv::PixelPoint> SliceView::planePoint(const QPointF& position) const {
  const QRectF r = imageRect();
  if (!document_.isOpen() || r.isEmpty()) return std::nullopt;
  const double column = (position.x() - r.left()) / r.width() * geometry_.width;  // continuous, voxel edges at integers
  const double row = (position.y() - r.top()) / r.height() * geometry_.height;
  if (!(column >= 0 && row >= 0 && column < geometry_.width && row < geometry_.height)) return std::nullopt;
  // (Between the first voxel's centre and the last's: the session's points lie there.)
  const double u = std::clamp(geometry_.uFlip ? geometry_.width - column - 0.5 : column - 0.5, 0.0, geometry_.width - 1.0);
  const double v = std::clamp(geometry_.vFlip ? geometry_.height - row - 0.5 : row - 0.5, 0.0, geometry_.height - 1.0);
  return geometry_.uAxis < geometry_.vAxis ? lwv::PixelPoint{u, v} : lwv::PixelPoint{v, u};
}

QPointF SliceView::positionOfPlanePoint(const lwv::PixelPoint& point) const {
  const double u = geometry_.uAxis < geometry_.vAxis ? point.x : point.y, v = geometry_.uAxis < geometry_.vAxis ? point.y : point.x;
  const double column = geometry_.uFlip ? geometry_.width - u - 0.5 : u + 0.5, row = geometry_.vFlip ? geometry_.height - v - 0.5 : v + 0.5;
  const QRectF r = imageRect();
  return {r.left() + column * r.width() / std::max(1, geometry_.width), r.top() + row * r.height() / std::max(1, geometry_.height)};
}

int SliceView::brushVoxels(int brushPixels) const {
  const QRectF r = imageRect();
  const double voxel = std::min(r.width() / std::max(1, geometry_.width), r.height() / std::max(1, geometry_.height));
  return std::clamp(static_cast<int>(std::lround(brushPixels / std::max(1e-6, voxel))), 1, 200);  // (a session's brush: 1–200)
}

void SliceView::setMode(EditMode mode) {
  if (drag_ == Drag::Paint) document_.cancelToolStroke();
  stroke_.clear();
  mode_ = mode;
  drag_ = Drag::None;
  update();
}

void SliceView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::black);
  const QColor own = colourOf(axis_);
  if (!document_.isOpen()) return;
  const QImage& image = sliceImage();
  const QRectF r = imageRect();
  p.setRenderHint(QPainter::SmoothPixmapTransform, false);  // voxels as voxels, as the labels are
  p.drawImage(r, image);
  // The crosshair: the planes of the other two views, each in its view's colour.
  const QPointF c = positionOf(state_.crosshair());
  for (SliceAxis other : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) {
    if (other == axis_) continue;
    const auto& v = document_.bundle().volume;
    const int normal = sliceGeometry(other, v.dims, v.spacing, v.orientation).nAxis;
    QColor colour = colourOf(other);
    colour.setAlpha(200);
    p.setPen(QPen(colour, 1.0));
    if (normal == geometry_.uAxis) p.drawLine(QPointF(c.x(), r.top()), QPointF(c.x(), r.bottom()));
    else if (normal == geometry_.vAxis) p.drawLine(QPointF(r.left(), c.y()), QPointF(r.right(), c.y()));
  }
  if (drag_ == Drag::Paint && stroke_.size() > 1) {
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(255, 255, 255, 140), 1.5));
    for (std::size_t i = 1; i < stroke_.size(); ++i) p.drawLine(stroke_[i - 1], stroke_[i]);
  }
  // Top left: the view's name in its colour, the slice; bottom left: window/level and the voxel
  // under the mouse with its value, in the volume's units.
  p.setPen(own);
  p.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignLeft,
             tr("%1  %2 / %3").arg(sliceAxisName(axis_)).arg(sliceIndex() + 1).arg(geometry_.depth));
  p.setPen(QColor(220, 220, 220));
  QString text = tr("W %1  L %2").arg(state_.windowLevel().window, 0, 'g', 5).arg(state_.windowLevel().level, 0, 'g', 5);
  if (underMouse())
    if (const auto voxel = voxelAt(cursor_)) {
      const auto& v = document_.bundle().volume;
      const std::size_t i = lwv::voxelIndex(v.dims, static_cast<std::uint32_t>((*voxel)[0]), static_cast<std::uint32_t>((*voxel)[1]),
                                            static_cast<std::uint32_t>((*voxel)[2]));
      text += tr("   (%1, %2, %3) = %4  branch %5")
                  .arg((*voxel)[0])
                  .arg((*voxel)[1])
                  .arg((*voxel)[2])
                  .arg(v.view().valueAt(i), 0, 'g', 6)
                  .arg(document_.labels().data[i]);
    }
  p.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignBottom | Qt::AlignLeft, text);
  if (mode_ == EditMode::Paint && underMouse() && toolOperation_) {  // the brush, in screen pixels
    const double radius = brushVoxels(toolOperation_().brush) * std::min(imageRect().width() / std::max(1, geometry_.width),
                                                                         imageRect().height() / std::max(1, geometry_.height));
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(255, 255, 255, 160), 1.0, Qt::DotLine));
    p.drawEllipse(cursor_, radius, radius);
  }
  if (hasFocus()) {
    p.setPen(QPen(own, 2.0));
    p.drawRect(rect().adjusted(1, 1, -1, -1));
  }
}

void SliceView::moveCrosshairTo(const QPointF& position) {
  if (const auto voxel = voxelAt(position)) state_.setCrosshair(*voxel);
}

void SliceView::mousePressEvent(QMouseEvent* e) {
  setFocus();
  cursor_ = pressed_ = e->position();
  if (!document_.isOpen()) return;
  if (e->button() == Qt::MiddleButton || e->button() == Qt::RightButton) {
    drag_ = e->button() == Qt::MiddleButton ? Drag::Pan : Drag::Zoom;
    last_ = e->position();
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  if (e->modifiers() & Qt::ShiftModifier) {
    drag_ = Drag::Crosshair;
    moveCrosshairTo(e->position());
    return;
  }
  if (mode_ == EditMode::Paint) {
    const auto point = planePoint(e->position());
    if (!point) return;
    if (!toolOperation_) return emit message(tr("Choose a tool in the palette first"));
    kernel::ToolOperation op = toolOperation_();
    op.slice = kernel::SlicePlane{geometry_.nAxis, sliceIndex()};
    op.brush = brushVoxels(op.brush);
    try {
      document_.beginToolStroke(op);  // returns at once: the stroke runs on the stroke worker
      document_.addToolPoint(*point);
      drag_ = Drag::Paint;
      stroke_ = {e->position()};
    } catch (const kernel::InputError& err) {
      emit message(QString::fromStdString(err.what()));
    }
    return;
  }
  drag_ = Drag::Pending;  // a click (crosshair) or a drag (window/level), told apart by the motion
  pressedWindow_ = state_.windowLevel();
}

void SliceView::mouseMoveEvent(QMouseEvent* e) {
  cursor_ = e->position();
  const QPointF d = e->position() - pressed_;
  if (drag_ == Drag::Pending && std::hypot(d.x(), d.y()) > kClickSlop) drag_ = Drag::WindowLevel;
  switch (drag_) {
    case Drag::WindowLevel:
      state_.setWindowLevel(dragged(pressedWindow_, d.x(), d.y(), state_.maxValue() - state_.minValue()));
      break;
    case Drag::Crosshair:
      moveCrosshairTo(e->position());
      break;
    case Drag::None:
      if (e->modifiers() & Qt::ShiftModifier) moveCrosshairTo(e->position());  // Slicer's Shift+move
      break;
    case Drag::Paint:
      if (const auto point = planePoint(e->position())) {
        document_.addToolPoint(*point);
        stroke_.push_back(e->position());
      }
      break;
    case Drag::Pan:
      pan_ += e->position() - last_;
      last_ = e->position();
      break;
    case Drag::Zoom:  // about where the drag began; a hundred pixels up is e (2.7×) closer
      zoomAbout(pressed_, std::exp((last_.y() - e->position().y()) / 100.0));
      last_ = e->position();
      break;
    case Drag::Pending:
      break;
  }
  update();
}

void SliceView::mouseReleaseEvent(QMouseEvent* e) {
  const Drag was = drag_;
  drag_ = Drag::None;
  if (was == Drag::Pending || was == Drag::Crosshair) moveCrosshairTo(e->position());  // a click, or where a Shift+drag ends
  if (was == Drag::Paint) {
    document_.finishToolStroke();  // recorded when the worker is done (changed: the slices follow)
    stroke_.clear();
  }
  update();
}

void SliceView::wheelEvent(QWheelEvent* e) {
  if (!document_.isOpen()) return;
  if (e->modifiers() & Qt::ControlModifier) {  // zoom: fractions of a notch zoom by as much
    zoomAbout(e->position(), std::pow(kZoomPerNotch, e->angleDelta().y() / 120.0));
    return;
  }
  // High-resolution wheels and touchpads send fractions of a notch (120): they add up to steps.
  wheelRemainder_ += e->angleDelta().y();
  const int steps = wheelRemainder_ / 120;
  wheelRemainder_ -= steps * 120;
  if (steps != 0) state_.step(geometry_.nAxis, steps);
}

void SliceView::keyPressEvent(QKeyEvent* e) {
  if (!document_.isOpen()) return QWidget::keyPressEvent(e);
  switch (e->key()) {
    case Qt::Key_Up: state_.step(geometry_.nAxis, 1); break;
    case Qt::Key_Down: state_.step(geometry_.nAxis, -1); break;
    case Qt::Key_PageUp: state_.step(geometry_.nAxis, std::max(1, geometry_.depth / 10)); break;
    case Qt::Key_PageDown: state_.step(geometry_.nAxis, -std::max(1, geometry_.depth / 10)); break;
    case Qt::Key_R: resetZoom(); break;  // (Slicer's key; Home resets the 3-D camera)
    case Qt::Key_BracketRight:
    case Qt::Key_BracketLeft: {
      const float step = e->key() == Qt::Key_BracketRight ? kOverlayStep : -kOverlayStep;
      state_.setOverlayOpacity((state_.overlayOn() ? state_.overlayOpacity() : 0.f) + step);
      emit message(tr("Labels' overlay: %1 % opaque").arg(std::lround(100 * state_.overlayOpacity())));
      break;
    }
    default: QWidget::keyPressEvent(e); return;
  }
}

}  // namespace lwv::studio
