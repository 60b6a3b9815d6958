// Asks for what a headerless raw file does not say: its grid size, voxel type, byte order and
// spacing, prefilled from the file name (e.g. tooth_103x94x161_uint8.raw).
#pragma once

#include <QDialog>

#include "io/volume_reader.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace lwv::studio {

class RawVolumeDialog : public QDialog {
  Q_OBJECT

 public:
  RawVolumeDialog(const QString& path, QWidget* parent = nullptr);
  kernel::VolumeReadOptions options() const;

 private:
  QSpinBox* dims_[3];
  QDoubleSpinBox* spacing_[3];
  QComboBox* type_;
  QCheckBox* bigEndian_;
};

}  // namespace lwv::studio
