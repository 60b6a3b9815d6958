#include "ui/raw_volume_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>

#include "core/io/raw_name.hpp"

namespace lwv::studio {

namespace {

const char* const kTypes[] = {"uint8", "uint16", "int16", "float32"};

}  // namespace

RawVolumeDialog::RawVolumeDialog(const QString& path, std::optional<std::array<double, 3>> spacing, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Raw volume: %1").arg(QFileInfo(path).fileName()));
  const auto known = kernel::parseRawName(QFileInfo(path).fileName().toStdString());
  auto* form = new QFormLayout(this);
  form->addRow(new QLabel(known.dims && known.type ? tr("The file name gives the grid and type; check them.")
                                                  : tr("A raw file has no header: give its grid and voxel type."),
                          this));
  auto* dimsRow = new QHBoxLayout;
  auto* spacingRow = new QHBoxLayout;
  for (int k = 0; k < 3; ++k) {
    dims_[k] = new QSpinBox(this);
    dims_[k]->setRange(1, 65535);
    dims_[k]->setValue(known.dims ? static_cast<int>((*known.dims)[static_cast<std::size_t>(k)]) : 1);
    dims_[k]->setObjectName(QString("dims%1").arg(k));
    dimsRow->addWidget(dims_[k]);
    spacing_[k] = new QDoubleSpinBox(this);
    spacing_[k]->setRange(1e-6, 1e6);
    spacing_[k]->setDecimals(8);  // 1.40625 mm stays 1.40625 (4 decimals made it 1.4062)
    spacing_[k]->setValue(spacing ? (*spacing)[static_cast<std::size_t>(k)] : 1.0);
    spacing_[k]->setObjectName(QString("spacing%1").arg(k));
    spacingRow->addWidget(spacing_[k]);
  }
  form->addRow(tr("Grid X × Y × Z"), dimsRow);
  type_ = new QComboBox(this);
  for (const char* t : kTypes) type_->addItem(t);
  if (known.type) type_->setCurrentIndex(static_cast<int>(*known.type));
  form->addRow(tr("Voxel type"), type_);
  bigEndian_ = new QCheckBox(tr("Big-endian (most significant byte first)"), this);
  form->addRow(QString(), bigEndian_);
  form->addRow(tr("Spacing"), spacingRow);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

kernel::VolumeReadOptions RawVolumeDialog::options() const {
  kernel::VolumeReadOptions o;
  o.dims = lwv::Dims{static_cast<std::uint32_t>(dims_[0]->value()), static_cast<std::uint32_t>(dims_[1]->value()),
                     static_cast<std::uint32_t>(dims_[2]->value())};
  o.type = kernel::parseScalarType(kTypes[type_->currentIndex()]);
  o.bigEndian = bigEndian_->isChecked();
  o.spacing = std::array<double, 3>{spacing_[0]->value(), spacing_[1]->value(), spacing_[2]->value()};
  return o;
}

}  // namespace lwv::studio
