// The cell of 8 voxels around a position and how values are interpolated over it — host and
// device. Voxel centres sit at integer index coordinates.
//
// The cell's lower corner is kept one voxel inside the upper border (weight 1 on the border
// voxel) and a single-voxel axis has one corner, so the 8 reads need no clamping of their own.
#pragma once

#include "host_device.hpp"

namespace lwv::rendering {

/// One axis of the cell around position p on an axis of n voxels: its lower corner i0 and the
/// fraction f towards the upper one (p clamped into the voxels' range first).
template <typename Real>
LWV_HOST_DEVICE inline void cellAxis(Real p, std::uint32_t n, std::int64_t& i0, Real& f) {
  if (n == 1) {
    i0 = 0;
    f = 0;
    return;
  }
  p = hd::clampTo<Real>(p, 0, static_cast<Real>(n - 1));
  i0 = hd::minOf<std::int64_t>(static_cast<std::int64_t>(p), n - 2);
  f = p - static_cast<Real>(i0);
}

/// Whether the nearest voxel on an axis is the cell's upper corner (ties go up).
template <typename Real>
LWV_HOST_DEVICE inline bool nearestIsUpper(Real f) { return f >= Real(0.5); }

/// Corner c's trilinear weight (bit 0: upper on x, bit 1: on y, bit 2: on z).
template <typename Real>
LWV_HOST_DEVICE inline Real cornerWeight(int c, Real fx, Real fy, Real fz) {
  return ((c & 1) ? fx : 1 - fx) * ((c & 2) ? fy : 1 - fy) * ((c & 4) ? fz : 1 - fz);
}

/// Trilinear interpolation as three rounds of lerps, x first. `at(c)` reads corner c (the bits of
/// cornerWeight); its differences are taken in the values' own type, as the CPU renderer always
/// has (a float field interpolated in double subtracts in float).
template <typename Real, typename At>
LWV_HOST_DEVICE inline Real trilinearLerps(const At& at, Real fx, Real fy, Real fz) {
  const Real c00 = at(0) + fx * (at(1) - at(0));
  const Real c10 = at(2) + fx * (at(3) - at(2));
  const Real c01 = at(4) + fx * (at(5) - at(4));
  const Real c11 = at(6) + fx * (at(7) - at(6));
  const Real c0 = c00 + fy * (c10 - c00);
  const Real c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

}  // namespace lwv::rendering
