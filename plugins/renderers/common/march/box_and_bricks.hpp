// Where a ray meets the volume's box and leaves a brick of the occupancy grid — host and device.
// Positions are in index space (voxel centres at integers); the box is the voxels' extent.
#pragma once

#include "host_device.hpp"

namespace lwv::rendering {

/// Slab clipping of the ray o + t·d against [lo, hi]; false if the ray misses (or only touches) it.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE bool clipToBox(const Real* o, const Real* d, const Real* lo, const Real* hi, Real& tEnter, Real& tExit) {
  tEnter = 0;
  tExit = hd::largest<Real>();
  for (int a = 0; a < 3; ++a) {
    if (hd::absOf(d[a]) < Real(1e-12)) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    Real t1 = (lo[a] - o[a]) / d[a], t2 = (hi[a] - o[a]) / d[a];
    if (t1 > t2) {
      const Real t = t1;
      t1 = t2;
      t2 = t;
    }
    tEnter = hd::maxOf(tEnter, t1);
    tExit = hd::minOf(tExit, t2);
  }
  return tExit > tEnter;
}

/// The brick (of `brickSize` voxels a side) holding position p, within a grid of `bricks` bricks.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE void brickOf(const Real* p, const std::int64_t* bricks, int brickSize, std::int64_t* b) {
  for (int a = 0; a < 3; ++a) b[a] = hd::minOf<std::int64_t>(hd::floorNonNegative(p[a] * (Real(1) / brickSize)), bricks[a] - 1);
}

/// The ray parameter where o + t·d leaves brick b.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE Real leaveBrick(const std::int64_t* b, int brickSize, const Real* o, const Real* d) {
  Real leave = hd::largest<Real>();
  for (int a = 0; a < 3; ++a) {
    if (hd::absOf(d[a]) < Real(1e-12)) continue;
    const Real face = static_cast<Real>((d[a] > 0 ? b[a] + 1 : b[a]) * brickSize);
    leave = hd::minOf(leave, (face - o[a]) / d[a]);
  }
  return leave;
}

}  // namespace lwv::rendering
