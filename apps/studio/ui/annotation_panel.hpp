// The annotations of the document: text and anchor (voxel coordinates). Adding one is the
// Annotate mode of the render view; undo removes it.
#pragma once

#include <QWidget>

#include "model/studio_document.hpp"

class QListWidget;

namespace lwv::studio {

class AnnotationPanel : public QWidget {
  Q_OBJECT

 public:
  explicit AnnotationPanel(StudioDocument& document, QWidget* parent = nullptr);
  void refresh();
  QListWidget* list() const { return list_; }

 private:
  StudioDocument& document_;
  QListWidget* list_;
};

}  // namespace lwv::studio
