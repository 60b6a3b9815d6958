#include "model/slice_state.hpp"

#include <algorithm>

namespace lwv::studio {

void SliceState::reset(const lwv::Dims& dims, double minValue, double maxValue) {
  dims_ = dims;
  min_ = minValue, max_ = maxValue;
  crosshair_ = {static_cast<int>(dims[0] / 2), static_cast<int>(dims[1] / 2), static_cast<int>(dims[2] / 2)};
  windowLevel_ = fullRange(minValue, maxValue);
  emit volumeChanged();
  emit windowLevelChanged();
  emit crosshairChanged();
}

void SliceState::setCrosshair(const std::array<int, 3>& voxel) {
  std::array<int, 3> v{};
  for (std::size_t a = 0; a < 3; ++a) v[a] = std::clamp(voxel[a], 0, static_cast<int>(dims_[a]) - 1);
  if (v == crosshair_) return;
  crosshair_ = v;
  emit crosshairChanged();
}

void SliceState::step(int axis, int steps) {
  std::array<int, 3> v = crosshair_;
  v[static_cast<std::size_t>(axis)] += steps;
  setCrosshair(v);
}

void SliceState::setWindowLevel(const WindowLevel& wl) {
  if (wl == windowLevel_) return;
  windowLevel_ = wl;
  emit windowLevelChanged();
}

void SliceState::setOverlayOn(bool on) {
  if (on == overlayOn_) return;
  overlayOn_ = on;
  emit overlayChanged();
}

void SliceState::setOverlayOpacity(float opacity) {
  const float a = std::clamp(std::isfinite(opacity) ? opacity : overlayOpacity_, kMinOverlayOpacity, 1.f);
  if (a == overlayOpacity_ && overlayOn_) return;
  overlayOpacity_ = a;
  overlayOn_ = true;
  emit overlayChanged();
}

}  // namespace lwv::studio
