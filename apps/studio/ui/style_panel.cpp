#include "ui/style_panel.hpp"

#include <QCheckBox>
#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>

#include "core/common/input_error.hpp"
#include "ui/image_convert.hpp"

namespace lwv::studio {

// --- the sphere -------------------------------------------------------------------------------

SpherePreview::SpherePreview(QWidget* parent) : QWidget(parent) {
  setMinimumSize(96, 96);
  setToolTip(tr("Click or drag on the sphere to move the light (it shines along the normal there)"));
}

void SpherePreview::show(const kernel::LitSphereStyle& style, const lwv::Vec3& light) {
  try {
    map_ = toQImage(kernel::generateSphereMap(style, light, 128));  // (16 K pixels: a few ms)
  } catch (const kernel::InputError&) {
    map_ = {};  // an unreadable texture: the panel's caption says so when it is applied
  }
  update();
}

QRectF SpherePreview::sphereRect() const {
  const double side = std::min(width(), height()) - 4.0;
  return {(width() - side) / 2, (height() - side) / 2, side, side};
}

// The map's convention (lit_sphere.hpp): u right, v up, the normal (u, v, √(1 − u² − v²)).
std::optional<lwv::Vec3> SpherePreview::normalAt(QPointF position) const {
  const QRectF r = sphereRect();
  const double u = 2 * (position.x() - r.left()) / r.width() - 1, v = 1 - 2 * (position.y() - r.top()) / r.height();
  const double rr = u * u + v * v;
  if (rr >= 1) return std::nullopt;
  return lwv::Vec3{u, v, std::sqrt(1 - rr)};
}

void SpherePreview::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(60, 62, 66));
  if (!map_.isNull()) p.drawImage(sphereRect(), map_);
}

void SpherePreview::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  dragged_ = normalAt(event->position());
  if (dragged_) emit lightDragged(*dragged_);
}

void SpherePreview::mouseMoveEvent(QMouseEvent* event) {
  if (!dragged_) return;
  if (auto n = normalAt(event->position())) {
    dragged_ = n;
    emit lightDragged(*n);
  }
}

void SpherePreview::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !dragged_) return;
  const lwv::Vec3 light = *dragged_;
  dragged_.reset();
  emit lightPicked(light);
}

// --- the panel --------------------------------------------------------------------------------

namespace {

QDoubleSpinBox* spinBox(QWidget* parent, double lo, double hi, double step, int decimals) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(lo, hi);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  return box;
}

}  // namespace

StylePanel::StylePanel(StudioDocument& document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  caption_ = new QLabel(this);
  caption_->setWordWrap(true);
  layout->addWidget(caption_);
  preview_ = new SpherePreview(this);
  layout->addWidget(preview_);
  auto* form = new QFormLayout;
  on_ = new QCheckBox(tr("Lit-sphere style (off: Phong)"), this);
  on_->setObjectName("styled");
  form->addRow(on_);
  colour_ = new QPushButton(tr("Colour…"), this);
  form->addRow(tr("Base"), colour_);
  specular_ = spinBox(this, 0, 1, 0.05, 2);
  specular_->setObjectName("specular");
  form->addRow(tr("Specular"), specular_);
  shininess_ = spinBox(this, 1, 256, 4, 0);
  form->addRow(tr("Shininess"), shininess_);
  contour_ = new QCheckBox(tr("Contour"), this);
  contour_->setObjectName("contour");
  contourWidth_ = spinBox(this, 0.01, 1, 0.05, 2);
  form->addRow(contour_, contourWidth_);
  transparency_ = new QCheckBox(tr("Central transparency"), this);
  transparencyRadius_ = spinBox(this, 0, 1, 0.05, 2);
  form->addRow(transparency_, transparencyRadius_);
  layout->addLayout(form);
  layout->addStretch();

  connect(on_, &QCheckBox::toggled, this, [this](bool on) { setStyled(on); });
  connect(colour_, &QPushButton::clicked, this, [this] {
    const auto& c = style_.color;
    const QColor chosen = QColorDialog::getColor(QColor::fromRgbF(c[0], c[1], c[2]), this, tr("Style colour"));
    if (!chosen.isValid()) return;
    kernel::LitSphereStyle next = fromControls();
    next.color = {static_cast<float>(chosen.redF()), static_cast<float>(chosen.greenF()), static_cast<float>(chosen.blueF())};
    setStyle(next);
  });
  for (QDoubleSpinBox* box : {specular_, shininess_, contourWidth_, transparencyRadius_})
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] { setStyle(fromControls()); });
  for (QCheckBox* box : {contour_, transparency_})
    connect(box, &QCheckBox::toggled, this, [this] { setStyle(fromControls()); });
  connect(preview_, &SpherePreview::lightDragged, this, [this](const lwv::Vec3& light) { preview_->show(style_, light); });
  connect(preview_, &SpherePreview::lightPicked, this, [this](const lwv::Vec3& light) {
    if (!setLight(light)) preview_->show(style_, light_);
  });
  connect(&document_, &StudioDocument::changed, this, &StylePanel::reload);
  connect(&document_, &StudioDocument::opened, this, &StylePanel::reload);
  reload();
}

// The first selected branch's style (cheap: a map lookup and one 128² map).
void StylePanel::reload() {
  selection_.clear();
  styled_ = false;
  style_ = {};
  if (document_.isOpen()) {
    const kernel::EditDocument& edits = document_.edits();
    selection_ = edits.sets().selection;
    light_ = edits.litSpheres().light;
    if (!selection_.empty())
      if (const auto it = edits.litSpheres().styles.find(*selection_.begin()); it != edits.litSpheres().styles.end())
        styled_ = true, style_ = it->second;
  }
  showControls();
}

void StylePanel::showControls() {
  const QSignalBlocker b1(on_), b2(specular_), b3(shininess_), b4(contour_), b5(contourWidth_), b6(transparency_), b7(transparencyRadius_);
  const bool any = !selection_.empty();
  on_->setEnabled(any);
  on_->setChecked(styled_);
  for (QWidget* w : std::initializer_list<QWidget*>{colour_, specular_, shininess_, contour_, contourWidth_, transparency_, transparencyRadius_})
    w->setEnabled(any && styled_);
  specular_->setValue(style_.specular);
  shininess_->setValue(style_.shininess);
  contour_->setChecked(style_.contour);
  contourWidth_->setValue(style_.contourWidth);
  transparency_->setChecked(style_.centralTransparency);
  transparencyRadius_->setValue(style_.transparencyRadius);
  const auto& c = style_.color;
  colour_->setStyleSheet(QString("background-color: %1").arg(QColor::fromRgbF(c[0], c[1], c[2]).name()));
  QString text = !document_.isOpen() ? tr("Open a volume first")
                 : !any              ? tr("Select branches (magic wand or the branch list) to give them a style")
                                     : tr("Branch %1%2: %3").arg(*selection_.begin()).arg(selection_.size() > 1 ? tr(" and %n more", nullptr, static_cast<int>(selection_.size() - 1)) : QString()).arg(styled_ ? tr("lit-sphere style") : tr("Phong"));
  if (!error_.isEmpty()) text += "\n" + error_;
  caption_->setText(text);
  preview_->show(style_, light_);
}

kernel::LitSphereStyle StylePanel::fromControls() const {
  kernel::LitSphereStyle s = style_;
  s.specular = specular_->value();
  s.shininess = shininess_->value();
  s.contour = contour_->isChecked();
  s.contourWidth = contourWidth_->value();
  s.centralTransparency = transparency_->isChecked();
  s.transparencyRadius = transparencyRadius_->value();
  return s;
}

bool StylePanel::apply(const kernel::SessionOperation& op) {
  error_.clear();
  try {
    document_.apply(op);  // (changed: reload shows what it set)
    return true;
  } catch (const kernel::InputError& e) {
    error_ = QString::fromStdString(e.what());
    reload();
    return false;
  }
}

bool StylePanel::setStyled(bool on) {
  if (selection_.empty() || on == styled_) return false;
  kernel::StyleCommand command;
  if (on) command.style = style_;  // the default style, or the one shown
  return apply(command);
}

bool StylePanel::setStyle(const kernel::LitSphereStyle& style) {
  if (selection_.empty() || (styled_ && style == style_)) return false;
  return apply(kernel::StyleCommand{style});
}

bool StylePanel::setLight(const lwv::Vec3& direction) {
  if (!document_.isOpen() || direction == light_) return false;
  return apply(kernel::LightCommand{direction});
}

}  // namespace lwv::studio
