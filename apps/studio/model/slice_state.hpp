// What the three slice views share (issue 27 item 6): the crosshair — one voxel, the point every
// slice passes through, set by a click in a slice or in the 3-D view — the window/level and the
// labels' overlay. Not part of the document (nothing here is an edit: the session does not record
// it); reset when a volume opens.
#pragma once

#include <QObject>

#include <array>

#include "model/slice_geometry.hpp"

namespace lwv::studio {

class SliceState : public QObject {
  Q_OBJECT

 public:
  explicit SliceState(QObject* parent = nullptr) : QObject(parent) {}

  /// A new volume: the crosshair at its centre, its full range, the overlay as it was.
  void reset(const lwv::Dims& dims, double minValue, double maxValue);
  const lwv::Dims& dims() const { return dims_; }
  double minValue() const { return min_; }
  double maxValue() const { return max_; }

  const std::array<int, 3>& crosshair() const { return crosshair_; }
  /// Clamped to the grid; crosshairChanged when it moved.
  void setCrosshair(const std::array<int, 3>& voxel);
  /// Moves the crosshair by `steps` voxels along index axis `axis` (the wheel in a slice).
  void step(int axis, int steps);

  const WindowLevel& windowLevel() const { return windowLevel_; }
  void setWindowLevel(const WindowLevel& wl);

  /// The labels' opacity over the slices (0: off).
  float overlayOpacity() const { return overlayOn_ ? overlayOpacity_ : 0.f; }
  bool overlayOn() const { return overlayOn_; }
  void setOverlayOn(bool on);
  /// The overlay's opacity when on, clamped to [kMinOverlayOpacity, 1]; turns it on.
  void setOverlayOpacity(float opacity);
  static constexpr float kMinOverlayOpacity = 0.05f;

 signals:
  void crosshairChanged();
  void windowLevelChanged();
  void overlayChanged();
  /// A volume was opened (reset).
  void volumeChanged();

 private:
  lwv::Dims dims_{1, 1, 1};
  double min_ = 0, max_ = 1;
  std::array<int, 3> crosshair_{0, 0, 0};
  WindowLevel windowLevel_;
  float overlayOpacity_ = 0.4f;
  bool overlayOn_ = true;
};

}  // namespace lwv::studio
