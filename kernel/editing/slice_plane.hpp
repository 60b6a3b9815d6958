// The plane a stroke painted in a slice view lies in (issue 27 item 6; editing/slice_stroke.hpp
// reads what it covers there).
#pragma once

#include <array>
#include <cstdint>

namespace lwv::kernel {

/// Index `index` along index axis `axis` (0 x, 1 y, 2 z). A slice stroke's points are in the
/// plane's own coordinates, voxel units with voxel centres at integers: (u, v) = the other two
/// index axes in increasing order — (y, z) for axis 0, (x, z) for 1, (x, y) for 2.
struct SlicePlane {
  int axis = 2;
  std::int64_t index = 0;
  bool operator==(const SlicePlane&) const = default;
};

/// The plane's two in-plane index axes, (u, v).
inline std::array<int, 2> planeAxes(int axis) {
  return axis == 0 ? std::array<int, 2>{1, 2} : axis == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1};
}

}  // namespace lwv::kernel
