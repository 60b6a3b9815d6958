#include "ui/branch_panel.hpp"

#include <QApplication>
#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/common/input_error.hpp"

namespace lwv::studio {

QColor branchColour(const lwv::TransferFunctionTable& table, lwv::BranchId branch) {
  double r = 0, g = 0, b = 0, weight = 0, peak = 0;
  for (std::size_t i = 0; i < table.bins(); ++i) {
    const auto& e = table.at(branch, i);
    r += e.a * e.r, g += e.a * e.g, b += e.a * e.b, weight += e.a;
    peak = std::max(peak, static_cast<double>(e.a));
  }
  if (!(weight > 0)) return QColor(128, 128, 128, 40);
  return QColor::fromRgbF(static_cast<float>(r / weight), static_cast<float>(g / weight), static_cast<float>(b / weight),
                          static_cast<float>(std::max(0.15, peak)));
}

BranchPanel::BranchPanel(StudioDocument& document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(this);
  table_->setObjectName("branches");
  table_->setColumnCount(5);
  table_->setHorizontalHeaderLabels({tr("Branch"), tr("Colour"), tr("Voxels"), tr("Kind"), tr("State")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  layout->addWidget(table_);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) { clicked(row); });
  connect(&document_, &StudioDocument::changed, this, &BranchPanel::refresh);
}

void BranchPanel::refresh() {
  if (!document_.isOpen()) {
    table_->setRowCount(0);
    return;
  }
  const auto& branches = document_.branches();
  const auto& edits = document_.edits();
  const auto& sets = edits.sets();
  table_->setRowCount(static_cast<int>(branches.size()));
  for (std::size_t i = 0; i < branches.size(); ++i) {
    const auto& b = branches[i];
    const int row = static_cast<int>(i);
    auto item = [&](int column, const QString& text) {
      auto* it = table_->item(row, column);
      if (!it) table_->setItem(row, column, it = new QTableWidgetItem);
      it->setText(text);
      return it;
    };
    item(0, QString::number(b.id));
    item(1, QString())->setBackground(branchColour(edits.table(), b.id));
    item(2, QString::number(b.voxels))->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    item(3, QString::fromStdString(lwv::toString(b.kind)));
    QStringList state;
    if (sets.selection.count(b.id)) state << tr("selected");
    if (sets.locks.count(b.id)) state << tr("locked");
    if (sets.groupOf(b.id)) state << tr("grouped");
    if (edits.table().style(b.id).hidden) state << tr("hidden");
    if (sets.ghostView.count(b.id)) state << tr("ghost view");
    item(4, state.join(", "));
    QFont f = table_->font();
    f.setBold(sets.selection.count(b.id) > 0);
    for (int c = 0; c < 5; ++c) table_->item(row, c)->setFont(f);
  }
}

void BranchPanel::clicked(int row) {
  if (!document_.isOpen() || row < 0) return;
  kernel::SelectCommand select;
  const auto id = static_cast<lwv::BranchId>(row);
  select.branches = {id};
  if (QApplication::keyboardModifiers() & Qt::ControlModifier)
    select.mode = document_.edits().sets().selection.count(id) ? lwv::SelectionMode::Remove : lwv::SelectionMode::Add;
  try {
    document_.apply(select);
  } catch (const kernel::InputError& e) {
    emit message(QString::fromStdString(e.what()));
  }
}

}  // namespace lwv::studio
