// Sampling the scene in index space (voxel centres at integer coordinates): trilinear scalar,
// central-difference gradients, nearest labels, and the 8 corners for classified interpolation.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <string>

#include <lwv/error.hpp>
#include <lwv/renderer.hpp>
#include <lwv/volume.hpp>

#include "march/cell_interpolation.hpp"

namespace lwv::rendering {

/// The scene's voxels as the renderer keeps them: scalars normalized to [0,1] as float.
struct SampledVolume {
  lwv::Dims dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::vector<float> values;            ///< normalized scalars
  std::vector<lwv::BranchId> labels;    ///< empty: every voxel is branch 0
  std::vector<float> gradients;         ///< precomputed, 3 per voxel (index-space units), or empty
  std::vector<float> property;          ///< the scene's second property on [0,1], or empty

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

/// The scene's grid and second property, without a copy of its scalars or labels (the compact
/// layouts read those in place: issue 28). Throws PluginError (naming `renderer`) for a scene
/// without voxels or with labels of another size.
inline SampledVolume sceneOutline(const lwv::Scene& scene, const std::string& renderer) {
  const lwv::VolumeView& v = scene.volume;
  if (!v.data || v.size() == 0) throw lwv::PluginError(renderer + " renderer: the scene has no volume");
  if (scene.labels.data && scene.labels.dims != v.dims) throw lwv::PluginError(renderer + " renderer: labels and volume differ in size");
  SampledVolume s;
  s.dims = v.dims;
  s.spacing = v.spacing;
  if (scene.property) {
    s.property.resize(v.size());
    for (std::size_t i = 0; i < s.property.size(); ++i) s.property[i] = static_cast<float>(scene.property[i]) / 255.f;
  }
  return s;
}

/// The volume's normalized scalars as floats (what every layout's reads give a voxel).
inline std::vector<float> normalizedValuesOf(const lwv::VolumeView& v) {
  std::vector<float> values(v.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(v.normalizedAt(i));
  return values;
}

/// The renderer's copy of a scene: normalized float scalars and the labels, besides the outline.
inline SampledVolume sampleScene(const lwv::Scene& scene, const std::string& renderer) {
  SampledVolume s = sceneOutline(scene, renderer);
  s.values = normalizedValuesOf(scene.volume);
  if (scene.labels.data) s.labels.assign(scene.labels.data, scene.labels.data + scene.labels.size());
  return s;
}

/// For 8- and 16-bit voxels, float(normalize(code)) of every code: the value sampleScene gives a
/// voxel of that code, so that a layout reading codes in place gives the float layout's values.
/// int16 is indexed by its 16 bits as unsigned. Empty for float32.
inline std::vector<float> normalizedTableOf(const lwv::VolumeView& v) {
  std::vector<float> table;
  switch (v.type) {
    case lwv::ScalarType::UInt8:
      table.resize(256);
      for (std::size_t c = 0; c < table.size(); ++c) table[c] = static_cast<float>(v.normalize(static_cast<double>(c)));
      break;
    case lwv::ScalarType::UInt16:
      table.resize(65536);
      for (std::size_t c = 0; c < table.size(); ++c) table[c] = static_cast<float>(v.normalize(static_cast<double>(c)));
      break;
    case lwv::ScalarType::Int16:
      table.resize(65536);
      for (std::size_t c = 0; c < table.size(); ++c)
        table[c] = static_cast<float>(v.normalize(static_cast<double>(static_cast<std::int16_t>(static_cast<std::uint16_t>(c)))));
      break;
    case lwv::ScalarType::Float32: break;
  }
  return table;
}

/// What a Cell needs of the volume's grid, worked out once per frame instead of per sample.
struct CellGrid {
  lwv::Dims dims{0, 0, 0};
  std::size_t sx = 0, sy = 0, sz = 0;  // strides to the +1 corner on each axis (0 on single-voxel axes)
  std::size_t rowStride = 0, sliceStride = 0;

  explicit CellGrid(const SampledVolume& v)
      : dims(v.dims),
        sx(v.dims[0] > 1 ? 1 : 0),
        sy(v.dims[1] > 1 ? std::size_t{v.dims[0]} : 0),
        sz(v.dims[2] > 1 ? std::size_t{v.dims[0]} * v.dims[1] : 0),
        rowStride(v.dims[0]),
        sliceStride(std::size_t{v.dims[0]} * v.dims[1]) {}
};

/// The 8 voxels around a position and their trilinear weights. The cell's lower corner is kept
/// one voxel inside the upper border (weight 1 on the border voxel) and single-voxel axes use a
/// zero stride, so the 8 loads need no per-load clamping.
template <typename Real>
struct Cell {
  std::int64_t x0, y0, z0;
  std::size_t base;
  std::size_t sx, sy, sz;  // strides to the +1 corner on each axis
  Real fx, fy, fz;

  Cell(const SampledVolume& v, Real px, Real py, Real pz) : Cell(CellGrid(v), px, py, pz) {}
  [[gnu::always_inline]] Cell(const CellGrid& g, Real px, Real py, Real pz) : sx(g.sx), sy(g.sy), sz(g.sz) {
    axis(px, g.dims[0], x0, fx);
    axis(py, g.dims[1], y0, fy);
    axis(pz, g.dims[2], z0, fz);
    base = static_cast<std::size_t>(x0) + static_cast<std::size_t>(y0) * g.rowStride +
           static_cast<std::size_t>(z0) * g.sliceStride;
  }
  [[gnu::always_inline]] static void axis(Real p, std::uint32_t n, std::int64_t& i0, Real& f) { cellAxis(p, n, i0, f); }
  [[gnu::always_inline]] Real weight(int corner) const { return cornerWeight(corner, fx, fy, fz); }
  [[gnu::always_inline]] std::size_t offset(int c) const { return (c & 1 ? sx : 0) + (c & 2 ? sy : 0) + (c & 4 ? sz : 0); }
  /// Trilinear interpolation (rendering::trilinearLerps) of a field read as f[i] at voxel index i
  /// times `stride`.
  template <typename Field>
  [[gnu::always_inline]] Real interpolate(const Field& f, std::size_t stride = 1) const {
    const std::size_t b = base * stride, x = sx * stride, y = sy * stride, z = sz * stride;
    return trilinearLerps(f[b], f[b + x], f[b + y], f[b + y + x], f[b + z], f[b + z + x], f[b + z + y], f[b + z + y + x], fx, fy, fz);
  }
};

/// Trilinear interpolation over a cell of any per-voxel field of the volume's grid.
template <typename Real>
Real trilinearField(const float* field, const Cell<Real>& c) {
  return c.interpolate(field);
}

template <typename Real>
Real trilinear(const SampledVolume& v, const Cell<Real>& c) {
  return trilinearField(v.values.data(), c);
}

template <typename Real>
Real sampleScalar(const SampledVolume& v, Real px, Real py, Real pz) {
  return trilinear(v, Cell<Real>(v, px, py, pz));
}

/// Trilinear interpolation of the precomputed per-voxel gradients over a cell (as lerps).
template <typename Real>
std::array<Real, 3> interpolatedGradient(const SampledVolume& v, const Cell<Real>& c) {
  std::array<Real, 3> g;
  for (int a = 0; a < 3; ++a) {
    g[static_cast<std::size_t>(a)] = c.interpolate(v.gradients.data() + a, 3);
  }
  return g;
}

/// Gradient in index space (per voxel step) at a position: central differences of the
/// interpolated field, or the trilinear interpolation of precomputed per-voxel gradients.
template <typename Real>
std::array<Real, 3> sampleGradient(const SampledVolume& v, Real px, Real py, Real pz) {
  if (!v.gradients.empty()) return interpolatedGradient(v, Cell<Real>(v, px, py, pz));
  const Real h = Real(0.5);  // half a voxel each way: one voxel of central difference
  return {sampleScalar<Real>(v, px + h, py, pz) - sampleScalar<Real>(v, px - h, py, pz),
          sampleScalar<Real>(v, px, py + h, pz) - sampleScalar<Real>(v, px, py - h, pz),
          sampleScalar<Real>(v, px, py, pz + h) - sampleScalar<Real>(v, px, py, pz - h)};
}

/// The central difference of voxel (x, y, z) on axis a (one-sided at the border), in
/// normalized value per voxel step.
inline float centralDifference(const SampledVolume& v, std::int64_t x, std::int64_t y, std::int64_t z, int a) {
  std::int64_t lo[3] = {x, y, z}, hi[3] = {x, y, z};
  const std::int64_t p = lo[a];
  lo[a] = std::max<std::int64_t>(p - 1, 0);
  hi[a] = std::min<std::int64_t>(p + 1, v.dims[a] - 1);
  const double span = static_cast<double>(hi[a] - lo[a]);
  return span > 0 ? static_cast<float>((v.at(hi[0], hi[1], hi[2]) - v.at(lo[0], lo[1], lo[2])) / span) : 0.f;
}

/// Per-voxel central differences (one-sided at the border), for GradientMode::Precomputed.
inline std::vector<float> precomputeGradients(const SampledVolume& v) {
  std::vector<float> g(3 * v.values.size());
  for (std::int64_t z = 0; z < v.dims[2]; ++z)
    for (std::int64_t y = 0; y < v.dims[1]; ++y)
      for (std::int64_t x = 0; x < v.dims[0]; ++x) {
        const std::size_t i = 3 * v.index(x, y, z);
        for (int a = 0; a < 3; ++a) g[i + static_cast<std::size_t>(a)] = centralDifference(v, x, y, z, a);
      }
  return g;
}

}  // namespace lwv::rendering
