#include "ui/series_dialog.hpp"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace lwv::studio {

namespace {

QString gridOf(const kernel::dicom::DicomSeries& s) {
  return QString("%1 × %2 × %3").arg(s.dims[0]).arg(s.dims[1]).arg(s.dims[2]);
}

}  // namespace

SeriesDialog::SeriesDialog(const kernel::dicom::DicomFolder& folder, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Choose a series"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("%1 holds %2 series (%3 other files skipped). Open which one?")
                                   .arg(QString::fromStdString(folder.folder.string()))
                                   .arg(folder.series.size())
                                   .arg(folder.skippedFiles),
                               this));
  table_ = new QTableWidget(static_cast<int>(folder.series.size()), 5, this);
  table_->setHorizontalHeaderLabels({tr("Description"), tr("Modality"), tr("Grid"), tr("Slices"), tr("Series UID")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  for (int row = 0; row < static_cast<int>(folder.series.size()); ++row) {
    const auto& s = folder.series[static_cast<std::size_t>(row)];
    uids_.push_back(s.uid);
    readable_.push_back(s.problem.empty());
    const QString description = s.description.empty() ? tr("(no description)") : QString::fromStdString(s.description);
    const QString cells[] = {s.problem.empty() ? description : tr("%1 — cannot be opened: %2").arg(description, QString::fromStdString(s.problem)),
                             QString::fromStdString(s.modality), s.problem.empty() ? gridOf(s) : QString("—"),
                             QString::number(s.files.size()), QString::fromStdString(s.uid)};
    for (int column = 0; column < 5; ++column) {
      auto* item = new QTableWidgetItem(cells[column]);
      if (!s.problem.empty()) item->setToolTip(QString::fromStdString(s.problem));
      table_->setItem(row, column, item);
    }
  }
  table_->resizeColumnsToContents();
  layout->addWidget(table_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  open_ = buttons->button(QDialogButtonBox::Open);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &SeriesDialog::updateOpenButton);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row) {
    if (readable_[static_cast<std::size_t>(row)]) accept();
  });
  layout->addWidget(buttons);
  // The series lwv info and lwv preprocess read without --series: the largest that can be read.
  int first = 0;
  while (first < table_->rowCount() && !readable_[static_cast<std::size_t>(first)]) ++first;
  table_->selectRow(first < table_->rowCount() ? first : 0);
  updateOpenButton();
  resize(720, 320);
}

std::string SeriesDialog::chosenUid() const {
  const int row = table_->currentRow();
  return row >= 0 && row < static_cast<int>(uids_.size()) ? uids_[static_cast<std::size_t>(row)] : std::string();
}

void SeriesDialog::updateOpenButton() {
  const int row = table_->currentRow();
  open_->setEnabled(row >= 0 && row < static_cast<int>(readable_.size()) && readable_[static_cast<std::size_t>(row)]);
}

}  // namespace lwv::studio
