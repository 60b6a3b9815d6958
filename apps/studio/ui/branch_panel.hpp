// The branch list: every branch of the simplified decomposition with its colour (the
// opacity-weighted mean of its local TF), voxel count, kind, and state (selected, locked, grouped,
// hidden, ghosted). A click selects the branch (Ctrl+click adds or removes), recorded in the session.
#pragma once

#include <QWidget>

#include "model/studio_document.hpp"

class QTableWidget;

namespace lwv::studio {

class BranchPanel : public QWidget {
  Q_OBJECT

 public:
  explicit BranchPanel(StudioDocument& document, QWidget* parent = nullptr);
  void refresh();
  QTableWidget* table() const { return table_; }

 signals:
  void message(const QString& text);

 private:
  void clicked(int row);
  StudioDocument& document_;
  QTableWidget* table_;
};

/// The opacity-weighted mean colour of a branch's row (straight RGB), and its largest opacity.
QColor branchColour(const lwv::TransferFunctionTable& table, lwv::BranchId branch);

}  // namespace lwv::studio
