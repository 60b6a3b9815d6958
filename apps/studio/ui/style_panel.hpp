// The lit-sphere style panel: the selected branches' style (styles/lit_sphere.hpp) — a sphere map
// drawn from it under the one light all styles share — and its controls: on or off (Phong), base
// colour, specular and shininess, contour highlighting and its width, central transparency and its
// radius. Each change is one "style" operation on the selection (locked branches excepted); a
// click or drag on the sphere moves the light to the normal there, one "light" operation on
// release. Both undoable, recorded in the session and replayed by lwv apply.
#pragma once

#include <QWidget>

#include <optional>
#include <set>

#include "model/studio_document.hpp"
#include "render/styles/lit_sphere.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace lwv::studio {

/// The sphere map of a style, drawn as big as fits; a press or drag picks the light (its normal).
class SpherePreview : public QWidget {
  Q_OBJECT

 public:
  explicit SpherePreview(QWidget* parent = nullptr);
  QSize sizeHint() const override { return {132, 132}; }
  void show(const kernel::LitSphereStyle& style, const lwv::Vec3& light);
  /// The eye-space normal under a point of the widget, or none outside the sphere.
  std::optional<lwv::Vec3> normalAt(QPointF position) const;
  QRectF sphereRect() const;

 signals:
  void lightDragged(const lwv::Vec3& direction);  ///< while the hand moves (preview only)
  void lightPicked(const lwv::Vec3& direction);   ///< on release: the light to set

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  QImage map_;
  std::optional<lwv::Vec3> dragged_;
};

class StylePanel : public QWidget {
  Q_OBJECT

 public:
  explicit StylePanel(StudioDocument& document, QWidget* parent = nullptr);

  /// The style shown: the first selected branch's, or the default one when it has none.
  const kernel::LitSphereStyle& style() const { return style_; }
  bool styled() const { return styled_; }
  /// The edits the controls make, each one operation; false when nothing changed or it failed (error()).
  bool setStyled(bool on);
  bool setStyle(const kernel::LitSphereStyle& style);
  bool setLight(const lwv::Vec3& direction);
  const QString& error() const { return error_; }
  SpherePreview* preview() const { return preview_; }

 private:
  void reload();
  void showControls();
  kernel::LitSphereStyle fromControls() const;
  bool apply(const kernel::SessionOperation& op);

  StudioDocument& document_;
  std::set<lwv::BranchId> selection_;
  kernel::LitSphereStyle style_;
  bool styled_ = false;
  lwv::Vec3 light_ = kernel::defaultStyleLight();
  QString error_;
  SpherePreview* preview_;
  QLabel* caption_;
  QCheckBox *on_, *contour_, *transparency_;
  QPushButton* colour_;
  QDoubleSpinBox *specular_, *shininess_, *contourWidth_, *transparencyRadius_;
};

}  // namespace lwv::studio
