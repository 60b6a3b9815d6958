#include "editing/sketch/ghost_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace lwv::kernel {

std::pair<std::array<double, 3>, std::array<double, 3>> boundingBoxOf(const lwv::LabelView& labels, const std::set<lwv::BranchId>& branches) {
  const lwv::Dims& d = labels.dims;
  std::vector<bool> wanted(std::size_t{std::numeric_limits<lwv::BranchId>::max()} + 1, false);
  for (auto b : branches) wanted[b] = true;
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-lo[0], -lo[1], -lo[2]};
  if (!labels.data) return {{0, 0, 0}, {d[0] - 1.0, d[1] - 1.0, d[2] - 1.0}};
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < d[2]; ++z)
    for (std::uint32_t y = 0; y < d[1]; ++y)
      for (std::uint32_t x = 0; x < d[0]; ++x, ++i) {
        if (!wanted[labels.data[i]]) continue;
        const std::array<double, 3> p{double(x), double(y), double(z)};
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
      }
  if (!(lo[0] <= hi[0])) return {{0, 0, 0}, {d[0] - 1.0, d[1] - 1.0, d[2] - 1.0}};
  return {lo, hi};
}

lwv::Camera ghostCamera(const lwv::LabelView& labels, const std::set<lwv::BranchId>& branches, const std::array<double, 3>& spacing,
                        const SessionView& view) {
  const auto [lo, hi] = boundingBoxOf(labels, branches);
  // framingCamera frames a box from the origin: frame one of the branches' extent, then move it.
  const lwv::Dims extent{static_cast<std::uint32_t>(hi[0] - lo[0] + 1), static_cast<std::uint32_t>(hi[1] - lo[1] + 1),
                         static_cast<std::uint32_t>(hi[2] - lo[2] + 1)};
  lwv::Camera camera = sessionCamera(view, extent, spacing);  // zoom and pan about the branches' box
  camera.target = camera.target + lwv::Vec3{lo[0] * spacing[0], lo[1] * spacing[1], lo[2] * spacing[2]};
  return camera;
}

}  // namespace lwv::kernel
