#include "ui/annotation_panel.hpp"

#include <QListWidget>
#include <QVBoxLayout>

namespace lwv::studio {

AnnotationPanel::AnnotationPanel(StudioDocument& document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  list_ = new QListWidget(this);
  list_->setObjectName("annotations");
  layout->addWidget(list_);
  connect(&document_, &StudioDocument::changed, this, &AnnotationPanel::refresh);
}

void AnnotationPanel::refresh() {
  list_->clear();
  if (!document_.isOpen()) return;
  for (const auto& a : document_.edits().annotations())
    list_->addItem(tr("%1  — at voxel (%2, %3, %4)")
                       .arg(QString::fromStdString(a.text))
                       .arg(a.position[0], 0, 'f', 1)
                       .arg(a.position[1], 0, 'f', 1)
                       .arg(a.position[2], 0, 'f', 1));
  if (list_->count() == 0) list_->addItem(tr("(none: choose Annotate and draw over a feature)"));
}

}  // namespace lwv::studio
