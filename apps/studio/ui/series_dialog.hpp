// Asks which series of a DICOM folder to open when it holds several (File ▸ Open folder, a
// dropped folder): one row per series — description, modality, grid, slices, UID — with the
// one lwv info would read (the largest) chosen; a series that cannot be read as one volume shows
// why and cannot be chosen.
#pragma once

#include <QDialog>

#include "core/io/dicom/dicom_series.hpp"

class QTableWidget;
class QPushButton;

namespace lwv::studio {

class SeriesDialog : public QDialog {
  Q_OBJECT

 public:
  SeriesDialog(const kernel::dicom::DicomFolder& folder, QWidget* parent = nullptr);
  /// The SeriesInstanceUID of the chosen row.
  std::string chosenUid() const;
  QTableWidget* table() const { return table_; }

 private:
  void updateOpenButton();

  std::vector<std::string> uids_;
  std::vector<bool> readable_;
  QTableWidget* table_;
  QPushButton* open_;
};

}  // namespace lwv::studio
