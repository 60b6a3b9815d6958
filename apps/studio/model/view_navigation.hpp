// Camera moves on a session view, shared by the render view and the ghost-view windows: orbit
// (degrees; elevation kept off the poles), pan (by pixels of the view, in bounding radii at the
// target) and zoom (a factor, kept in [0.05, 50]).
#pragma once

#include <algorithm>
#include <cmath>

#include "session/session.hpp"

namespace lwv::studio {

inline kernel::SessionView orbited(kernel::SessionView v, double degreesAzimuth, double degreesElevation) {
  v.azimuth = std::fmod(v.azimuth + degreesAzimuth, 360.0);
  v.elevation = std::clamp(v.elevation + degreesElevation, -89.0, 89.0);
  return v;
}

inline kernel::SessionView panned(kernel::SessionView v, double dxPixels, double dyPixels) {
  const double perPixel = 2.0 / std::max<std::uint32_t>(1, v.height) / v.zoom;  // bounding radii per pixel
  v.panX -= dxPixels * perPixel, v.panY += dyPixels * perPixel;
  return v;
}

inline kernel::SessionView zoomed(kernel::SessionView v, double factor) {
  v.zoom = std::clamp(v.zoom * factor, 0.05, 50.0);
  return v;
}

}  // namespace lwv::studio
