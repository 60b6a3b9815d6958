// How the kernels read the scene on the device: scalars from the volume's 3-D texture (hardware
// trilinear, for the sample's scalar) or point-sampled with exact weights (for gradients and
// widgets), labels and the property from global memory, table rows from 2-D textures. What is
// done with the values is the shared code of renderers/common/march/.
#pragma once

#include "device_params.hpp"
#include "march/cell_interpolation.hpp"
#include "march/rgba.hpp"

namespace lwv::cuda {

using rendering::Rgba4;

/// The cell around an index-space position (rendering::cellAxis on each axis).
struct DeviceCell {
  std::int64_t i0[3];
  float f[3];
  __device__ DeviceCell(const DeviceParams& p, const float* q) {
    for (int a = 0; a < 3; ++a) rendering::cellAxis(q[a], p.dims[a], i0[a], f[a]);
  }
};

/// The filtered scalar at a position already clamped into the voxels' range: the texture unit's
/// trilinear (8-bit weights; fast), in the compact layout mapped from the codes' [0,1].
__device__ inline float filteredScalar(const DeviceParams& p, const float* clamped) {
  const float t = tex3D<float>(p.volume, clamped[0] + 0.5f, clamped[1] + 0.5f, clamped[2] + 0.5f);
  return p.valueTable ? fminf(fmaxf(fmaf(t, p.valueScale, p.valueOffset), 0.f), 1.f) : t;
}

/// One voxel's normalized value. The compact layout's table stays in global memory (L1-cached):
/// a copy in each block's shared memory was slower (1.54× the float layout's frame against 1.38×
/// on an H200; likely the lookups' bank conflicts).
__device__ inline float voxelValue(const DeviceParams& p, std::int64_t x, std::int64_t y, std::int64_t z) {
  const float tx = static_cast<float>(x) + 0.5f, ty = static_cast<float>(y) + 0.5f, tz = static_cast<float>(z) + 0.5f;
  if (!p.valueTable) return tex3D<float>(p.voxels, tx, ty, tz);
  if (p.codeBytes == 1) return p.valueTable[tex3D<unsigned char>(p.voxels, tx, ty, tz)];
  return p.valueTable[tex3D<unsigned short>(p.voxels, tx, ty, tz)];
}

/// The upper corner's index on an axis of n voxels (the lower one on a single-voxel axis).
__device__ inline std::int64_t upper(std::int64_t i0, std::uint32_t n) { return n > 1 ? i0 + 1 : i0; }

/// Corner c's voxel of the cell (bits of rendering::cornerWeight).
__device__ inline void cornerOf(const DeviceParams& p, const DeviceCell& cell, int c, std::int64_t* v) {
  for (int a = 0; a < 3; ++a) v[a] = ((c >> a) & 1) ? upper(cell.i0[a], p.dims[a]) : cell.i0[a];
}

/// The scalar with exact weights, as the CPU renderer interpolates it (rendering::trilinearLerps).
/// Gradients and widgets take this one: central differences of nearby samples would amplify the
/// texture unit's 8-bit weights into visibly different normals, and widgets' hard edges would
/// flip samples on them.
__device__ inline float exactScalar(const DeviceParams& p, const DeviceCell& cell) {
  float values[8];
  for (int c = 0; c < 8; ++c) {
    std::int64_t v[3];
    cornerOf(p, cell, c, v);
    values[c] = voxelValue(p, v[0], v[1], v[2]);
  }
  return rendering::trilinearLerps(values, cell.f[0], cell.f[1], cell.f[2]);
}

__device__ inline std::size_t voxelIndex(const DeviceParams& p, std::int64_t x, std::int64_t y, std::int64_t z) {
  return static_cast<std::size_t>(x + std::int64_t{p.dims[0]} * (y + std::int64_t{p.dims[1]} * z));
}

/// The second property (2-D widgets) with exact weights.
__device__ inline float propertyAt(const DeviceParams& p, const DeviceCell& cell) {
  float values[8];
  for (int c = 0; c < 8; ++c) {
    std::int64_t v[3];
    cornerOf(p, cell, c, v);
    values[c] = p.property[voxelIndex(p, v[0], v[1], v[2])];
  }
  return rendering::trilinearLerps(values, cell.f[0], cell.f[1], cell.f[2]);
}

/// The precomputed gradient (index space) with exact weights, component by component.
__device__ inline void precomputedGradient(const DeviceParams& p, const DeviceCell& cell, float* g) {
  float x[8], y[8], z[8];
  for (int c = 0; c < 8; ++c) {
    std::int64_t v[3];
    cornerOf(p, cell, c, v);
    const float4 t = tex3D<float4>(p.gradientVoxels, static_cast<float>(v[0]) + 0.5f, static_cast<float>(v[1]) + 0.5f,
                                   static_cast<float>(v[2]) + 0.5f);
    x[c] = t.x, y[c] = t.y, z[c] = t.z;
  }
  g[0] = rendering::trilinearLerps(x, cell.f[0], cell.f[1], cell.f[2]);
  g[1] = rendering::trilinearLerps(y, cell.f[0], cell.f[1], cell.f[2]);
  g[2] = rendering::trilinearLerps(z, cell.f[0], cell.f[1], cell.f[2]);
}

/// The label of voxel (x, y, z), or 0 without labels.
__device__ inline unsigned short labelOf(const DeviceParams& p, std::int64_t x, std::int64_t y, std::int64_t z) {
  return p.labels ? p.labels[voxelIndex(p, x, y, z)] : 0;
}

/// The label of the cell's corner nearest to the sample (rendering::nearestIsUpper per axis).
__device__ inline unsigned short nearestLabel(const DeviceParams& p, const DeviceCell& cell) {
  std::int64_t v[3];
  for (int a = 0; a < 3; ++a) v[a] = rendering::nearestIsUpper(cell.f[a]) ? upper(cell.i0[a], p.dims[a]) : cell.i0[a];
  return labelOf(p, v[0], v[1], v[2]);
}

/// A branch's table entry at a value: the styled row's RGBA and its step-corrected opacity (−1
/// where not prepared), the texture unit's linear filtering between bin centres.
__device__ inline Rgba4<float> tableEntry(const DeviceParams& p, int branch, float value) {
  const int row = min(branch, p.rows - 1);
  const float x = fminf(fmaxf(value, 0.f), 1.f) * p.bins;  // texel centres at b + 0.5
  const float4 e = tex2D<float4>(p.table, x, row + 0.5f);
  Rgba4<float> c;
  c.r = e.x, c.g = e.y, c.b = e.z, c.a = e.w;
  c.corrected = tex2D<float>(p.corrected, x, row + 0.5f);
  c.brightness = p.brightness ? p.brightness[row] : 1.f;
  return c;
}

}  // namespace lwv::cuda
