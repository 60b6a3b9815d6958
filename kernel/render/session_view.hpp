// The view of a session's {"view":{...}} entry, and the camera it gives for a volume: what the
// CLI's view flags, the studio's navigation and the ghost view frame, below the session format
// that reads and writes it.
#pragma once

#include <array>
#include <cstdint>

#include <lwv/camera.hpp>
#include <lwv/renderer.hpp>
#include <lwv/volume.hpp>

namespace lwv::kernel {

/// The camera of the operations after a {"view":{...}} entry (the studio records one whenever the
/// user moved the camera or resized the view between two operations). Angles in degrees; pan in
/// units of the volume's bounding-sphere radius, along the view's right and up axes.
struct SessionView {
  std::uint32_t width = 800, height = 600;
  double azimuth = 0, elevation = 0, zoom = 1, panX = 0, panY = 0;
  double roll = 0;  ///< degrees about the view direction (lwv::Camera::roll): the view presets' upright
  bool orthographic = false;
  lwv::Viewport viewport() const { return {width, height}; }
  bool operator==(const SessionView&) const = default;
};

/// The camera of a session view for a volume: framingCamera, the roll, then the pan (along the
/// rolled image axes, so that a pan moves the picture the same way in any preset).
lwv::Camera sessionCamera(const SessionView& view, const lwv::Dims& dims, const std::array<double, 3>& spacing);

}  // namespace lwv::kernel
