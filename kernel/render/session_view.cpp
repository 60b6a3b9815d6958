#include "render/session_view.hpp"

#include <cmath>

namespace lwv::kernel {

lwv::Camera sessionCamera(const SessionView& view, const lwv::Dims& dims, const std::array<double, 3>& spacing) {
  lwv::Camera camera = lwv::framingCamera(dims, spacing, view.azimuth, view.elevation, view.zoom, view.orthographic);
  camera.roll = view.roll;
  const lwv::Vec3 extent = lwv::boxExtent(dims, spacing);
  double radius = 0.5 * std::sqrt(lwv::dot(extent, extent));
  if (!(radius > 0.0)) radius = 1.0;
  const lwv::CameraBasis basis = lwv::basisOf(camera);
  camera.target = camera.target + (view.panX * radius) * basis.right + (view.panY * radius) * basis.up;
  return camera;
}

}  // namespace lwv::kernel
