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
LWV_HOST_DEVICE LWV_MARCH_INLINE void cellAxis(Real p, std::uint32_t n, std::int64_t& i0, Real& f) {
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
LWV_HOST_DEVICE LWV_MARCH_INLINE bool nearestIsUpper(Real f) { return f >= Real(0.5); }

/// Corner c's trilinear weight (bit 0: upper on x, bit 1: on y, bit 2: on z).
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE Real cornerWeight(int c, Real fx, Real fy, Real fz) {
  return ((c & 1) ? fx : 1 - fx) * ((c & 2) ? fy : 1 - fy) * ((c & 4) ? fz : 1 - fz);
}

/// Trilinear interpolation as three rounds of lerps, x first, of the corners' values v[c] (c in
/// the bits of cornerWeight). The differences are taken in the values' own type, as the CPU
/// renderer always has (a float field interpolated in double subtracts in float).
/// (The corners are arguments, not an array, so that the CPU's loads stay in registers.)
template <typename Real, typename V>
LWV_HOST_DEVICE LWV_MARCH_INLINE Real trilinearLerps(V v0, V v1, V v2, V v3, V v4, V v5, V v6, V v7, Real fx, Real fy, Real fz) {
  const Real c00 = v0 + fx * (v1 - v0);
  const Real c10 = v2 + fx * (v3 - v2);
  const Real c01 = v4 + fx * (v5 - v4);
  const Real c11 = v6 + fx * (v7 - v6);
  const Real c0 = c00 + fy * (c10 - c00);
  const Real c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

template <typename Real, typename V>
LWV_HOST_DEVICE LWV_MARCH_INLINE Real trilinearLerps(const V* v, Real fx, Real fy, Real fz) {
  return trilinearLerps(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], fx, fy, fz);
}

}  // namespace lwv::rendering
