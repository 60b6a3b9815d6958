#include "ui/ghost_window.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "core/common/input_error.hpp"
#include "editing/annotations.hpp"
#include "model/view_navigation.hpp"
#include "editing/sketch/ghost_camera.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "ui/image_convert.hpp"

namespace lwv::studio {

GhostWindow::GhostWindow(StudioDocument& document, QWidget* parent) : QWidget(parent, Qt::Window), document_(document) {
  setWindowTitle(tr("Ghost view"));
  setObjectName("ghost-view");
  view_ = document.view();  // the main view's angles; zoom and pan about the ghost view's branches
  view_.zoom = 1, view_.panX = view_.panY = 0;
  view_.width = 480, view_.height = 360;
  resize(480, 360);
  renderer_ = document.makeRenderer();
  connect(&document_, &StudioDocument::changed, this, &GhostWindow::refresh);
  connect(&document_, &StudioDocument::opened, this, &QWidget::close);
}

void GhostWindow::refresh() {
  if (!document_.isOpen() || document_.edits().sets().ghostView.empty()) {
    hide();
    return;
  }
  try {
    renderer_->setSplits(document_.edits().splits());  // the main view's regions, before their rows
    renderer_->setTables(kernel::ghostViewTable(document_.edits(), "the ghost view"));
    renderer_->setLitSpheres(document_.edits().litSpheres().styles, document_.edits().litSpheres().light);
    // The 2-D widgets over the property the main view has (none until its worker has computed it).
    if (auto [field, key] = document_.widgetProperty(); field && key != renderer_->propertyKey()) {
      renderer_->setProperty(field->values.data(), key);
      property_ = std::move(field);  // (after: the renderer read the old one until now)
      renderer_->setTables(kernel::ghostViewTable(document_.edits(), "the ghost view"));
    }
    renderer_->showWidgets2D(document_.edits().widgets2D());
    const lwv::Camera camera =  // framing the ghost view's branches (their voxels' bounding box)
        kernel::ghostCamera(renderer_->labels(), document_.edits().sets().ghostView, document_.bundle().volume.spacing, view_);
    renderer_->setView(camera, view_.viewport(), document_.settings());
    lwv::Image image = renderer_->render();
    kernel::drawAnnotations(image, document_.edits().annotations(), camera, view_.viewport(), document_.bundle().volume.spacing);
    image_ = toQImage(image);
  } catch (const kernel::InputError& e) {
    setWindowTitle(tr("Ghost view — %1").arg(QString::fromStdString(e.what())));
  }
  update();
}

void GhostWindow::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(40, 44, 50));
  if (!image_.isNull()) p.drawImage(rect(), image_);
}

void GhostWindow::resizeEvent(QResizeEvent*) {
  view_.width = static_cast<std::uint32_t>(std::max(1, width())), view_.height = static_cast<std::uint32_t>(std::max(1, height()));
  if (isVisible()) refresh();
}

void GhostWindow::mousePressEvent(QMouseEvent* e) {
  last_ = e->position();
  panning_ = e->button() == Qt::MiddleButton || e->modifiers() & Qt::ShiftModifier;
}

void GhostWindow::mouseMoveEvent(QMouseEvent* e) {
  if (!(e->buttons() & (Qt::LeftButton | Qt::MiddleButton | Qt::RightButton))) return;
  const QPointF d = e->position() - last_;
  last_ = e->position();
  view_ = panning_ ? panned(view_, d.x(), d.y()) : orbited(view_, -0.4 * d.x(), 0.4 * d.y());
  refresh();
}

void GhostWindow::wheelEvent(QWheelEvent* e) {
  view_ = zoomed(view_, std::pow(1.1, e->angleDelta().y() / 120.0));
  refresh();
}

}  // namespace lwv::studio
