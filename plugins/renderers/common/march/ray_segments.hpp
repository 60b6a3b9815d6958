// How a ray is sampled and composited — host and device, one definition for the CPU ray marcher
// and the CUDA kernels.
//
// Samples sit at the midpoints of segments [t_k, t_k + Δ] from the box entry, the last one
// shortened at the box exit, so that the segment lengths add up exactly to the path length. Each
// sample's opacity is corrected for its segment: α' = 1 − (1 − α)^(ℓ / voxel), with the voxel
// length the smallest spacing. Empty bricks are skipped by resuming at the first segment whose
// midpoint lies beyond them, so the samples taken are the same as without skipping.
#pragma once

#include "host_device.hpp"
#include "rgba.hpp"

namespace lwv::rendering {

/// The segments of a ray between its box entry and exit.
template <typename Real>
struct RaySegments {
  Real tEnter = 0, tExit = 0, delta = 1;

  /// How many segments the path holds (the last one possibly shorter).
  LWV_HOST_DEVICE LWV_MARCH_INLINE std::int64_t count() const { return static_cast<std::int64_t>(hd::ceiling((tExit - tEnter) / delta)); }

  /// Segment k's midpoint t and length; false where nothing of the path is left.
  LWV_HOST_DEVICE LWV_MARCH_INLINE bool at(std::int64_t k, Real& t, Real& length) const {
    const Real t0 = tEnter + static_cast<Real>(k) * delta;
    length = hd::minOf(delta, tExit - t0);
    if (!(length > 0)) return false;
    t = t0 + Real(0.5) * length;
    return true;
  }

  /// The first segment whose midpoint lies beyond ray parameter `leave` (the far side of an empty brick).
  LWV_HOST_DEVICE LWV_MARCH_INLINE std::int64_t firstBeyond(Real leave) const {
    return static_cast<std::int64_t>(hd::ceiling((leave - tEnter) / delta - Real(0.5)));
  }
};

/// A sample's opacity corrected for its segment of `length` (world units): the table's
/// pre-corrected opacity where the segment is a whole step and the table has one (≥ 0), else
/// the exact power.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE Real correctedOpacity(Real opacity, Real preCorrected, Real length, Real delta, Real invVoxel) {
  if (opacity >= Real(1)) return Real(1);
  if (preCorrected >= 0 && length == delta) return preCorrected;
  return Real(1) - hd::power(Real(1) - opacity, length * invVoxel);
}

/// Premultiplied colour `p` (alpha `opacity`) rescaled to the corrected opacity.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE void rescalePremultiplied(Rgba4<Real>& p, Real opacity, Real corrected) {
  if (corrected == opacity) return;
  const Real scale = corrected / opacity;
  p.r *= scale;
  p.g *= scale;
  p.b *= scale;
  p.a = corrected;
}

/// Front-to-back compositing of premultiplied `p` under `acc`; returns the sample's visibility
/// (its opacity times what was still transparent in front of it).
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE Real compositeUnder(Rgba4<Real>& acc, const Rgba4<Real>& p) {
  const Real remaining = Real(1) - acc.a;
  acc.r += remaining * p.r;
  acc.g += remaining * p.g;
  acc.b += remaining * p.b;
  acc.a += remaining * p.a;
  return p.a * remaining;
}

}  // namespace lwv::rendering
