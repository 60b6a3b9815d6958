// A ghost view (Guo & Yuan §4.3): a window of its own showing the branches an arrow ghosted, alone
// and unghosted, with its own camera (drag rotates, Shift/middle-drag pans, wheel zooms) and its
// own renderer. It follows the document's edits and closes when roll-up closes the ghost view.
#pragma once

#include <QImage>
#include <QWidget>

#include <memory>

#include "model/studio_document.hpp"

namespace lwv::studio {

class GhostWindow : public QWidget {
  Q_OBJECT

 public:
  GhostWindow(StudioDocument& document, QWidget* parent = nullptr);
  /// Re-renders; hides the window when the document has no ghost view open.
  void refresh();
  const QImage& image() const { return image_; }
  const kernel::SessionView& view() const { return view_; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  StudioDocument& document_;
  std::shared_ptr<const kernel::FeatureField> property_;  // what renderer_ reads the 2-D widgets over
  std::unique_ptr<kernel::RendererSession> renderer_;
  kernel::SessionView view_;
  QImage image_;
  QPointF last_;
  bool panning_ = false;
};

}  // namespace lwv::studio
