// Sampling the scene in index space (voxel centres at integer coordinates): trilinear scalar,
// central-difference gradients, nearest labels, and the 8 corners for classified interpolation.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv::cpu {

/// The scene's voxels as the renderer keeps them: scalars normalized to [0,1] as float.
struct SampledVolume {
  lwv::Dims dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::vector<float> values;            ///< normalized scalars
  std::vector<lwv::BranchId> labels;    ///< empty: every voxel is branch 0
  std::vector<float> gradients;         ///< precomputed, 3 per voxel (index-space units), or empty

  std::size_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
    return static_cast<std::size_t>(x + std::int64_t{dims[0]} * (y + std::int64_t{dims[1]} * z));
  }
  float at(std::int64_t x, std::int64_t y, std::int64_t z) const {
    x = std::clamp<std::int64_t>(x, 0, dims[0] - 1);
    y = std::clamp<std::int64_t>(y, 0, dims[1] - 1);
    z = std::clamp<std::int64_t>(z, 0, dims[2] - 1);
    return values[index(x, y, z)];
  }
  lwv::BranchId labelAt(std::int64_t x, std::int64_t y, std::int64_t z) const {
    if (labels.empty()) return 0;
    x = std::clamp<std::int64_t>(x, 0, dims[0] - 1);
    y = std::clamp<std::int64_t>(y, 0, dims[1] - 1);
    z = std::clamp<std::int64_t>(z, 0, dims[2] - 1);
    return labels[index(x, y, z)];
  }
};

/// The 8 voxels around a position and their trilinear weights.
template <typename Real>
struct Cell {
  std::int64_t x0, y0, z0;
  Real fx, fy, fz;

  Cell(const SampledVolume& v, Real px, Real py, Real pz) {
    px = std::clamp<Real>(px, 0, static_cast<Real>(v.dims[0] - 1));
    py = std::clamp<Real>(py, 0, static_cast<Real>(v.dims[1] - 1));
    pz = std::clamp<Real>(pz, 0, static_cast<Real>(v.dims[2] - 1));
    const Real bx = std::floor(px), by = std::floor(py), bz = std::floor(pz);
    x0 = static_cast<std::int64_t>(bx);
    y0 = static_cast<std::int64_t>(by);
    z0 = static_cast<std::int64_t>(bz);
    fx = px - bx;
    fy = py - by;
    fz = pz - bz;
  }
  Real weight(int corner) const {
    return ((corner & 1) ? fx : 1 - fx) * ((corner & 2) ? fy : 1 - fy) * ((corner & 4) ? fz : 1 - fz);
  }
  std::array<std::int64_t, 3> corner(int c) const { return {x0 + (c & 1), y0 + ((c >> 1) & 1), z0 + ((c >> 2) & 1)}; }
};

template <typename Real>
Real trilinear(const SampledVolume& v, const Cell<Real>& c) {
  Real sum = 0;
  for (int k = 0; k < 8; ++k) {
    const auto p = c.corner(k);
    sum += c.weight(k) * static_cast<Real>(v.at(p[0], p[1], p[2]));
  }
  return sum;
}

template <typename Real>
Real sampleScalar(const SampledVolume& v, Real px, Real py, Real pz) {
  return trilinear(v, Cell<Real>(v, px, py, pz));
}

/// Gradient in index space (per voxel step) at a position: central differences of the
/// interpolated field, or the trilinear interpolation of precomputed per-voxel gradients.
template <typename Real>
std::array<Real, 3> sampleGradient(const SampledVolume& v, Real px, Real py, Real pz) {
  if (!v.gradients.empty()) {
    const Cell<Real> c(v, px, py, pz);
    std::array<Real, 3> g{0, 0, 0};
    for (int k = 0; k < 8; ++k) {
      const auto p = c.corner(k);
      const std::size_t i = 3 * v.index(std::min<std::int64_t>(p[0], v.dims[0] - 1),
                                        std::min<std::int64_t>(p[1], v.dims[1] - 1),
                                        std::min<std::int64_t>(p[2], v.dims[2] - 1));
      for (int a = 0; a < 3; ++a) g[a] += c.weight(k) * static_cast<Real>(v.gradients[i + a]);
    }
    return g;
  }
  const Real h = Real(0.5);  // half a voxel each way: one voxel of central difference
  return {sampleScalar<Real>(v, px + h, py, pz) - sampleScalar<Real>(v, px - h, py, pz),
          sampleScalar<Real>(v, px, py + h, pz) - sampleScalar<Real>(v, px, py - h, pz),
          sampleScalar<Real>(v, px, py, pz + h) - sampleScalar<Real>(v, px, py, pz - h)};
}

/// Per-voxel central differences (one-sided at the border), for GradientMode::Precomputed.
inline std::vector<float> precomputeGradients(const SampledVolume& v) {
  std::vector<float> g(3 * v.values.size());
  for (std::int64_t z = 0; z < v.dims[2]; ++z)
    for (std::int64_t y = 0; y < v.dims[1]; ++y)
      for (std::int64_t x = 0; x < v.dims[0]; ++x) {
        const std::size_t i = 3 * v.index(x, y, z);
        const std::int64_t p[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          std::int64_t lo[3] = {x, y, z}, hi[3] = {x, y, z};
          lo[a] = std::max<std::int64_t>(p[a] - 1, 0);
          hi[a] = std::min<std::int64_t>(p[a] + 1, v.dims[a] - 1);
          const double span = static_cast<double>(hi[a] - lo[a]);
          g[i + a] = span > 0 ? static_cast<float>((v.at(hi[0], hi[1], hi[2]) - v.at(lo[0], lo[1], lo[2])) / span) : 0.f;
        }
      }
  return g;
}

}  // namespace lwv::cpu
