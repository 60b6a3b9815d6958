// Asks for what a headerless raw file does not say: its grid size, voxel type, byte order and
// spacing, prefilled from the file name (e.g. tooth_103x94x161_uint8.raw).
#pragma once

#include <QDialog>

#include <array>
#include <optional>

#include "core/io/volume_reader.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace lwv::studio {

class RawVolumeDialog : public QDialog {
  Q_OBJECT

 public:
  /// `spacing`: what the spacing fields start at (lwv-studio --spacing), else 1, 1, 1.
  RawVolumeDialog(const QString& path, std::optional<std::array<double, 3>> spacing = std::nullopt, QWidget* parent = nullptr);
  kernel::VolumeReadOptions options() const;

 private:
  QSpinBox* dims_[3];
  QDoubleSpinBox* spacing_[3];
  QComboBox* type_;
  QCheckBox* bigEndian_;
};

}  // namespace lwv::studio
