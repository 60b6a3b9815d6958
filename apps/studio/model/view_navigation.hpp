// Camera moves on a session view, shared by the render view and the ghost-view windows: orbit
// (degrees; elevation kept off the poles), pan (by pixels of the view, in bounding radii at the
// target), zoom (a factor, kept in [0.05, 50]) and the patient-orientation presets.
#pragma once

#include <algorithm>
#include <cmath>

#include "render/view_presets.hpp"
#include "session/session.hpp"

namespace lwv::studio {

/// `v` turned by `degrees` about the unit `axis` (Rodrigues).
inline lwv::Vec3 turnedAbout(const lwv::Vec3& v, const lwv::Vec3& axis, double degrees) {
  const double r = degrees * lwv::kDegToRad, c = std::cos(r), s = std::sin(r);
  return c * v + s * lwv::cross(axis, v) + ((1 - c) * lwv::dot(axis, v)) * axis;
}

/// An unrolled view orbits as a turntable: azimuth about +y, elevation kept off the poles, +y
/// stays up. A rolled view (a preset) turns as a trackball about the image's own up and right
/// axes: its azimuth and elevation are not the image's axes, so a horizontal drag of a lateral
/// preset would tumble the head over instead of turning it.
inline kernel::SessionView orbited(kernel::SessionView v, double degreesAzimuth, double degreesElevation) {
  if (v.roll != 0.0) {
    lwv::Camera camera;
    camera.azimuth = v.azimuth, camera.elevation = v.elevation, camera.roll = v.roll;
    const lwv::CameraBasis b = lwv::basisOf(camera);
    const lwv::Vec3 forward = turnedAbout(b.forward, b.up, degreesAzimuth);  // the eye moves as +azimuth moves it
    const lwv::Vec3 right = turnedAbout(b.right, b.up, degreesAzimuth);
    const auto angles = kernel::cameraAngles(turnedAbout(forward, right, -degreesElevation), turnedAbout(b.up, right, -degreesElevation));
    v.azimuth = angles.azimuth, v.elevation = angles.elevation, v.roll = angles.roll;
    return v;
  }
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

/// The view of a patient-orientation preset (View ▸ View from): its angles, the whole volume
/// framed as lwv render --view frames it (zoom 1, no pan); the window's size and projection kept.
inline kernel::SessionView presetView(kernel::SessionView v, const kernel::PresetAngles& angles) {
  v.azimuth = angles.azimuth, v.elevation = angles.elevation, v.roll = angles.roll;
  v.zoom = 1, v.panX = 0, v.panY = 0;
  return v;
}

}  // namespace lwv::studio
