// Device side of the CUDA renderer: the CPU reference's sampling (ray_marcher.hpp), per pixel on
// the GPU. Scalars come from a 3-D texture with hardware trilinear filtering — of normalized floats
// (the float layout) or of the volume's own 8/16-bit codes (the compact layout, issue 28) — the styled
// table and its corrected opacities from 2-D textures (linear along the value axis, rows at their
// centres), labels and the occupancy grid from global memory.
#include <cuda_runtime.h>
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <lwv/error.hpp>

#include "device_scene.hpp"

namespace lwv::cuda {

namespace {

void check(cudaError_t status, const char* what) {
  if (status != cudaSuccess)
    throw lwv::PluginError(std::string("cuda renderer: ") + what + ": " + cudaGetErrorString(status));
}

struct DeviceParams {
  cudaTextureObject_t volume = 0, table = 0, corrected = 0, gradients = 0;
  cudaTextureObject_t voxels = 0;  // the volume's array again, point-sampled: exact voxel values
  cudaTextureObject_t gradientVoxels = 0;  // the gradients' array, point-sampled
  // The compact layout: the array holds the volume's codes — 8-bit ones as they are, 16-bit ones
  // spread over the full 16 bits (the texture unit filters 16-bit texels to 16-bit precision: a
  // volume spanning a few thousand codes would have its interpolated values rounded to whole
  // codes). Point reads look a code's normalized value up in valueTable (from the host's
  // rendering::normalizedTableOf, so that they equal the float layout's values); filtered reads
  // map the texture's [0,1] through
  // valueScale and valueOffset. valueTable null: the float layout.
  const float* valueTable = nullptr;
  int codeBytes = 0;
  float valueScale = 1, valueOffset = 0;
  const unsigned short* labels = nullptr;
  const unsigned char* occupancy = nullptr;
  const float* silhouette = nullptr;  // per row
  // 2-D transfer functions: the property per voxel on [0,1], the widgets, per row the widgets'
  // bits and the style's brightness and opacity factor (as TableCopy::blendWidgets).
  const float* property = nullptr;
  const float* widgets = nullptr;  // 12 floats per widget: shape, x0, x1, topX0, topX1, y0, y1, r, g, b, opacity, 0
  int widgetCount = 0;
  const unsigned* widgetMask = nullptr;
  const float* brightness = nullptr;
  const float* keep = nullptr;
  // Lit-sphere styles: the maps (RGBA, sphereSize² each, one after the other) and per row the map or −1.
  const float* sphereMaps = nullptr;
  int sphereSize = 0;
  const int* litSphere = nullptr;
  int litSphereRows = 0;
  int dims[3] = {0, 0, 0};
  long long bricks[3] = {0, 0, 0};
  double spacing[3] = {1, 1, 1};
  double boxLo[3], boxHi[3];
  float voxel = 1;
  int rows = 0, bins = 0;
  float transparentBelow = 0;
  // Frame:
  double eye[3], forward[3], right[3], up[3];
  double halfX = 1, halfY = 1;
  int width = 0, height = 0;
  bool ortho = false;
  float step = 0.5f, earlyTermination = 2.f;
  bool skipping = true, shading = true, classified = false, precomputed = false;
  float background[4] = {0, 0, 0, 0};
  // Trace output:
  const double* tracePixels = nullptr;
  int traceCount = 0, traceCapacity = 0;
  float* traceOut = nullptr;  // 8 floats per sample
  int* traceLengths = nullptr;
};

constexpr int kBrick = rendering::OccupancyGrid::kBrick;

__device__ void primaryRay(const DeviceParams& p, double px, double py, double o[3], double d[3]) {
  const double ndcX = 2.0 * px / p.width - 1.0, ndcY = 1.0 - 2.0 * py / p.height;
  if (p.ortho) {
    for (int a = 0; a < 3; ++a) {
      o[a] = p.eye[a] + (ndcX * p.halfX) * p.right[a] + (ndcY * p.halfY) * p.up[a];
      d[a] = p.forward[a];
    }
    return;
  }
  double n = 0;
  for (int a = 0; a < 3; ++a) {
    o[a] = p.eye[a];
    d[a] = p.forward[a] + (ndcX * p.halfX) * p.right[a] + (ndcY * p.halfY) * p.up[a];
    n += d[a] * d[a];
  }
  n = sqrt(n);
  for (int a = 0; a < 3; ++a) d[a] = n > 0 ? d[a] / n : 0.0;
}

__device__ bool clip(const DeviceParams& p, const float o[3], const float d[3], float& t0, float& t1) {
  t0 = 0;
  t1 = 3.4e38f;
  for (int a = 0; a < 3; ++a) {
    const float lo = static_cast<float>(p.boxLo[a]), hi = static_cast<float>(p.boxHi[a]);
    if (fabsf(d[a]) < 1e-12f) {
      if (o[a] < lo || o[a] > hi) return false;
      continue;
    }
    float a1 = (lo - o[a]) / d[a], a2 = (hi - o[a]) / d[a];
    if (a1 > a2) {
      const float t = a1;
      a1 = a2;
      a2 = t;
    }
    t0 = fmaxf(t0, a1);
    t1 = fminf(t1, a2);
  }
  return t1 > t0;
}

__device__ long long floorNonNegative(float x) { return x > 0 ? static_cast<long long>(x) : 0; }

__device__ float brickExit(const DeviceParams& p, const float q[3], const float o[3], const float d[3]) {
  long long b[3];
  for (int a = 0; a < 3; ++a) b[a] = min(floorNonNegative(q[a] * (1.f / kBrick)), p.bricks[a] - 1);
  if (p.occupancy[b[0] + p.bricks[0] * (b[1] + p.bricks[1] * b[2])]) return -1.f;
  float leave = 3.4e38f;
  for (int a = 0; a < 3; ++a) {
    if (fabsf(d[a]) < 1e-12f) continue;
    const float face = static_cast<float>((d[a] > 0 ? b[a] + 1 : b[a]) * kBrick);
    leave = fminf(leave, (face - o[a]) / d[a]);
  }
  return leave;
}

__device__ float scalarAt(const DeviceParams& p, float x, float y, float z) {
  const float t = tex3D<float>(p.volume, x + 0.5f, y + 0.5f, z + 0.5f);
  return p.valueTable ? fminf(fmaxf(fmaf(t, p.valueScale, p.valueOffset), 0.f), 1.f) : t;
}

// One voxel's normalized value, at texel coordinates (centres at +0.5). The table stays in global
// memory (L1-cached): a copy in each block's shared memory was slower (1.54× the float layout's
// frame against 1.38× on an H200; likely the lookups' bank conflicts).
__device__ float voxelValue(const DeviceParams& p, float x, float y, float z) {
  if (!p.valueTable) return tex3D<float>(p.voxels, x, y, z);
  if (p.codeBytes == 1) return p.valueTable[tex3D<unsigned char>(p.voxels, x, y, z)];
  return p.valueTable[tex3D<unsigned short>(p.voxels, x, y, z)];
}

// Trilinear interpolation with exact float weights, as the CPU renderer computes it. Used for the
// central differences of shading: their differences of nearby samples would amplify the texture
// unit's 8-bit weight quantization into visibly different normals (and specular highlights).
__device__ float exactScalarAt(const DeviceParams& p, float x, float y, float z) {
  const float pos[3] = {x, y, z};
  float base[3], f[3], step[3];
  for (int a = 0; a < 3; ++a) {
    if (p.dims[a] == 1) {
      base[a] = 0, f[a] = 0, step[a] = 0;
      continue;
    }
    const float q = fminf(fmaxf(pos[a], 0.f), static_cast<float>(p.dims[a] - 1));
    base[a] = fminf(floorf(q), static_cast<float>(p.dims[a] - 2));
    f[a] = q - base[a];
    step[a] = 1;
  }
  auto at = [&](int dx, int dy, int dz) {
    return voxelValue(p, base[0] + dx * step[0] + 0.5f, base[1] + dy * step[1] + 0.5f, base[2] + dz * step[2] + 0.5f);
  };
  const float c00 = at(0, 0, 0) + f[0] * (at(1, 0, 0) - at(0, 0, 0));
  const float c10 = at(0, 1, 0) + f[0] * (at(1, 1, 0) - at(0, 1, 0));
  const float c01 = at(0, 0, 1) + f[0] * (at(1, 0, 1) - at(0, 0, 1));
  const float c11 = at(0, 1, 1) + f[0] * (at(1, 1, 1) - at(0, 1, 1));
  const float c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
  return c0 + f[2] * (c1 - c0);
}

__device__ float clampPosition(float x, int n) { return n == 1 ? 0.f : fminf(fmaxf(x, 0.f), static_cast<float>(n - 1)); }

__device__ unsigned short labelAt(const DeviceParams& p, long long x, long long y, long long z) {
  return p.labels ? p.labels[x + p.dims[0] * (y + static_cast<long long>(p.dims[1]) * z)] : 0;
}

struct Entry {
  float r, g, b, a, corrected;
};

__device__ Entry lookup(const DeviceParams& p, int branch, float value) {
  const int row = min(branch, p.rows - 1);
  const float x = fminf(fmaxf(value, 0.f), 1.f) * p.bins;  // texel centres at b + 0.5
  const float4 e = tex2D<float4>(p.table, x, row + 0.5f);
  return {e.x, e.y, e.z, e.w, tex2D<float>(p.corrected, x, row + 0.5f)};
}

struct Sample {
  float scalar, opacity, preCorrected, r, g, b;
  unsigned short branch;
};

// TableCopy::sphereMapAt and RayMarcher::styleShade, in the same operations.
__device__ void styleShade(const DeviceParams& p, const float n[3], float length, int style, int row, float& r, float& g, float& b,
                           float& a) {
  float e[3] = {0, 0, 0};
  const double* axes[3] = {p.right, p.up, p.forward};
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) e[k] += (n[c] / length) * static_cast<float>(axes[k][c]);
  if (-e[2] < 0) e[0] = -e[0], e[1] = -e[1];
  const float size = static_cast<float>(p.sphereSize);
  const float radius = sqrtf(e[0] * e[0] + e[1] * e[1]), limit = 1 - 1.5f / size;
  if (radius > limit) e[0] *= limit / radius, e[1] *= limit / radius;
  const float fx = (e[0] + 1) * 0.5f * size - 0.5f, fy = (1 - e[1]) * 0.5f * size - 0.5f;
  const long long ix = min(max(static_cast<long long>(fx), 0LL), static_cast<long long>(p.sphereSize - 2));
  const long long iy = min(max(static_cast<long long>(fy), 0LL), static_cast<long long>(p.sphereSize - 2));
  const float tx = fminf(fmaxf(fx - static_cast<float>(ix), 0.f), 1.f), ty = fminf(fmaxf(fy - static_cast<float>(iy), 0.f), 1.f);
  const float* m = p.sphereMaps + static_cast<long long>(style) * p.sphereSize * p.sphereSize * 4;
  float out[4];
  for (int k = 0; k < 4; ++k) {
    auto at = [&](long long x, long long y) { return m[(y * p.sphereSize + x) * 4 + k]; };
    const float top = at(ix, iy) + tx * (at(ix + 1, iy) - at(ix, iy));
    const float bottom = at(ix, iy + 1) + tx * (at(ix + 1, iy + 1) - at(ix, iy + 1));
    out[k] = top + ty * (bottom - top);
  }
  if (out[3] > 0) out[0] /= out[3], out[1] /= out[3], out[2] /= out[3];
  const float bright = p.brightness ? p.brightness[row] : 1.f;
  r = fminf(1.f, out[0] * bright);
  g = fminf(1.f, out[1] * bright);
  b = fminf(1.f, out[2] * bright);
  a = a * out[3];
}

__device__ void shade(const DeviceParams& p, const float q[3], const double dir[3], float& r, float& g, float& b,
                      float& a, float silhouette, int branch) {
  float grad[3];
  if (p.precomputed) {
    // Exact-weight trilinear of the per-voxel gradients (the texture unit's 8-bit weights would
    // show in the specular highlights, as for the central differences below).
    const float pos[3] = {q[0], q[1], q[2]};
    float base[3], f[3], step[3];
    for (int a = 0; a < 3; ++a) {
      if (p.dims[a] == 1) {
        base[a] = 0, f[a] = 0, step[a] = 0;
        continue;
      }
      const float c = fminf(fmaxf(pos[a], 0.f), static_cast<float>(p.dims[a] - 1));
      base[a] = fminf(floorf(c), static_cast<float>(p.dims[a] - 2));
      f[a] = c - base[a];
      step[a] = 1;
    }
    float4 acc = make_float4(0, 0, 0, 0);
    for (int c = 0; c < 8; ++c) {
      const float w = ((c & 1) ? f[0] : 1 - f[0]) * ((c & 2) ? f[1] : 1 - f[1]) * ((c & 4) ? f[2] : 1 - f[2]);
      const float4 t = tex3D<float4>(p.gradientVoxels, base[0] + ((c & 1) ? step[0] : 0.f) + 0.5f,
                                     base[1] + ((c & 2) ? step[1] : 0.f) + 0.5f, base[2] + ((c & 4) ? step[2] : 0.f) + 0.5f);
      acc.x += w * t.x, acc.y += w * t.y, acc.z += w * t.z;
    }
    grad[0] = acc.x;
    grad[1] = acc.y;
    grad[2] = acc.z;
  } else {
    grad[0] = exactScalarAt(p, q[0] + 0.5f, q[1], q[2]) - exactScalarAt(p, q[0] - 0.5f, q[1], q[2]);
    grad[1] = exactScalarAt(p, q[0], q[1] + 0.5f, q[2]) - exactScalarAt(p, q[0], q[1] - 0.5f, q[2]);
    grad[2] = exactScalarAt(p, q[0], q[1], q[2] + 0.5f) - exactScalarAt(p, q[0], q[1], q[2] - 0.5f);
  }
  float n[3];
  for (int k = 0; k < 3; ++k) n[k] = grad[k] / static_cast<float>(p.spacing[k]);
  const float length = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > static_cast<float>(lwv::ShadingModel::minGradient))) return;
  const int row = min(branch, p.rows - 1);
  const int style = p.litSphere && row < p.litSphereRows ? p.litSphere[row] : -1;
  if (style >= 0) return styleShade(p, n, length, style, row, r, g, b, a);
  float ndotv = 0;
  for (int k = 0; k < 3; ++k) ndotv += (n[k] / length) * static_cast<float>(-dir[k]);
  ndotv = fminf(1.f, fabsf(ndotv));
  using M = lwv::ShadingModel;
  const float diffuse = static_cast<float>(M::ambient) + static_cast<float>(M::diffuse) * ndotv;
  float power = ndotv;
  for (int i = 0; i < 5; ++i) power *= power;  // shininess 32
  const float specular = static_cast<float>(M::specular) * power;
  const float edge = silhouette > 0 ? M::silhouetteEdge<float>(ndotv, length * p.voxel) : 0.f;  // most samples have none
  const float darken = 1 - silhouette * edge;
  r = fminf(1.f, (r * diffuse + specular) * darken);
  g = fminf(1.f, (g * diffuse + specular) * darken);
  b = fminf(1.f, (b * diffuse + specular) * darken);
  a = fminf(1.f, a * (1 + static_cast<float>(M::silhouetteOpacityGain) * silhouette * edge));
}

// The property at a position: trilinear with exact weights, the lerp order of trilinearField.
__device__ float propertyAt(const DeviceParams& p, float x, float y, float z) {
  const float pos[3] = {x, y, z};
  long long base[3];
  long long stride[3] = {1, p.dims[0], static_cast<long long>(p.dims[0]) * p.dims[1]};
  float f[3];
  for (int a = 0; a < 3; ++a) {
    if (p.dims[a] == 1) {
      base[a] = 0, f[a] = 0, stride[a] = 0;
      continue;
    }
    base[a] = min(static_cast<long long>(pos[a]), static_cast<long long>(p.dims[a] - 2));
    f[a] = pos[a] - static_cast<float>(base[a]);
  }
  const float* q = p.property + base[0] + p.dims[0] * (base[1] + static_cast<long long>(p.dims[1]) * base[2]);
  const long long sx = stride[0], sy = stride[1], sz = stride[2];
  const float c00 = q[0] + f[0] * (q[sx] - q[0]);
  const float c10 = q[sy] + f[0] * (q[sy + sx] - q[sy]);
  const float c01 = q[sz] + f[0] * (q[sz + sx] - q[sz]);
  const float c11 = q[sz + sy] + f[0] * (q[sz + sy + sx] - q[sz + sy]);
  const float c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
  return c0 + f[2] * (c1 - c0);
}

// lwv::widgetWeight on a packed widget, in the same operations.
__device__ float widgetWeight(const float* w, float x, float y) {
  const float t = w[0] != 0.f && w[6] > w[5] ? (y - w[5]) / (w[6] - w[5]) : 0.f;
  const float lo = w[1] + t * (w[3] - w[1]), hi = w[2] + t * (w[4] - w[2]);
  const float wx = ((x - lo < hi - x ? x - lo : hi - x) + lwv::kWidgetEdge) / lwv::kWidgetEdge;
  const float wy = ((y - w[5] < w[6] - y ? y - w[5] : w[6] - y) + lwv::kWidgetEdge) / lwv::kWidgetEdge;
  const float cx = wx < 0.f ? 0.f : (wx > 1.f ? 1.f : wx), cy = wy < 0.f ? 0.f : (wy > 1.f ? 1.f : wy);
  return cx * cy;
}

// TableCopy::blendWidgets: the widgets of `branch` containing (value, property) added to e.
__device__ void blendWidgets(const DeviceParams& p, int branch, float value, float property, Entry& e) {
  const int row = min(branch, p.rows - 1);
  unsigned mask = p.widgetMask[row];
  if (!mask) return;
  float transmit = 1 - e.a, weight = e.a, r = e.a * e.r, g = e.a * e.g, b = e.a * e.b;
  bool any = false;
  for (int k = 0; mask; ++k, mask >>= 1) {
    if (!(mask & 1u)) continue;
    const float* w = p.widgets + 12 * k;
    const float weightHere = widgetWeight(w, value, property);
    if (!(weightHere > 0.f)) continue;
    const float a = weightHere * fminf(fmaxf(w[10], 0.f), 1.f) * p.keep[row];
    const float bright = p.brightness[row];
    transmit *= 1 - a;
    weight += a;
    r += a * fminf(1.f, w[7] * bright);
    g += a * fminf(1.f, w[8] * bright);
    b += a * fminf(1.f, w[9] * bright);
    any = true;
  }
  if (!any) return;
  if (weight > 0) e.r = r / weight, e.g = g / weight, e.b = b / weight;
  e.a = 1 - transmit;
  e.corrected = -1.f;
}

__device__ Sample classify(const DeviceParams& p, const float q[3], const double dir[3]) {
  Sample s{};
  const float x = clampPosition(q[0], p.dims[0]), y = clampPosition(q[1], p.dims[1]), z = clampPosition(q[2], p.dims[2]);
  s.scalar = scalarAt(p, x, y, z);
  const long long nx = min(floorNonNegative(q[0] + 0.5f), static_cast<long long>(p.dims[0] - 1));
  const long long ny = min(floorNonNegative(q[1] + 0.5f), static_cast<long long>(p.dims[1] - 1));
  const long long nz = min(floorNonNegative(q[2] + 0.5f), static_cast<long long>(p.dims[2] - 1));
  s.branch = labelAt(p, nx, ny, nz);
  if (s.scalar < p.transparentBelow && !p.classified) {
    s.opacity = 0;
    s.preCorrected = 0;
    return s;
  }
  float r = 0, g = 0, b = 0, a = 0, corrected = 0, silhouette = 0;
  // Widgets test the exactly interpolated scalar, as the CPU renderer does (hard edges would
  // otherwise flip samples on the texture unit's 8-bit interpolation weights).
  const bool widgets = p.widgetCount > 0 && p.property;
  const float exact = widgets ? exactScalarAt(p, x, y, z) : s.scalar;
  const float property = widgets ? propertyAt(p, x, y, z) : 0.f;
  if (!p.classified || !p.labels) {
    Entry e = lookup(p, s.branch, s.scalar);
    if (widgets) blendWidgets(p, s.branch, exact, property, e);
    r = e.r, g = e.g, b = e.b, a = e.a, corrected = e.corrected;
    silhouette = p.silhouette[min(static_cast<int>(s.branch), p.rows - 1)];
  } else {
    // Weber et al.: classify the 8 corners with their own branches' tables, interpolate RGBA.
    long long i0[3];
    float f[3];
    const float pos[3] = {x, y, z};
    for (int k = 0; k < 3; ++k) {
      if (p.dims[k] == 1) {
        i0[k] = 0;
        f[k] = 0;
        continue;
      }
      i0[k] = min(static_cast<long long>(pos[k]), static_cast<long long>(p.dims[k] - 2));
      f[k] = pos[k] - static_cast<float>(i0[k]);
    }
    for (int c = 0; c < 8; ++c) {
      const long long cx = i0[0] + ((c & 1) && p.dims[0] > 1), cy = i0[1] + ((c & 2) && p.dims[1] > 1),
                      cz = i0[2] + ((c & 4) && p.dims[2] > 1);
      const float w = ((c & 1) ? f[0] : 1 - f[0]) * ((c & 2) ? f[1] : 1 - f[1]) * ((c & 4) ? f[2] : 1 - f[2]);
      const int branch = labelAt(p, cx, cy, cz);
      Entry e = lookup(p, branch, s.scalar);
      if (widgets) blendWidgets(p, branch, exact, property, e);
      r += w * e.r * e.a;
      g += w * e.g * e.a;
      b += w * e.b * e.a;
      a += w * e.a;
      corrected = (e.corrected < 0 || corrected < 0) ? -1.f : corrected + w * e.corrected;
      silhouette += w * p.silhouette[min(branch, p.rows - 1)];
    }
    if (a > 0) {
      r /= a;
      g /= a;
      b /= a;
    }
  }
  if (a > 0 && p.shading) shade(p, q, dir, r, g, b, a, silhouette, s.branch);
  s.opacity = fminf(fmaxf(a, 0.f), 1.f);
  // Silhouettes, lit-sphere maps and widgets change the opacity after the lookup: correct it afresh.
  const int row = min(static_cast<int>(s.branch), p.rows - 1);
  const bool styled = p.shading && p.litSphere && row < p.litSphereRows && p.litSphere[row] >= 0;
  s.preCorrected = silhouette > 0 || corrected < 0 || styled ? -1.f : corrected;
  s.r = r;
  s.g = g;
  s.b = b;
  return s;
}

// The march of ray_marcher.hpp; `record` receives (sample, corrected opacity, visibility, depth, position).
template <typename Record>
__device__ float4 march(const DeviceParams& p, double px, double py, unsigned long long& samples, Record&& record) {
  double od[3], dd[3];
  primaryRay(p, px, py, od, dd);
  float o[3], d[3];
  for (int a = 0; a < 3; ++a) {
    o[a] = static_cast<float>(od[a] / p.spacing[a]);
    d[a] = static_cast<float>(dd[a] / p.spacing[a]);
  }
  float4 acc = make_float4(0, 0, 0, 0);
  float tEnter, tExit;
  if (!clip(p, o, d, tEnter, tExit)) return acc;
  const float delta = p.step * p.voxel, invVoxel = 1.f / p.voxel;
  const long long segments = static_cast<long long>(ceilf((tExit - tEnter) / delta));
  for (long long k = 0; k < segments; ++k) {
    const float t0 = tEnter + static_cast<float>(k) * delta;
    const float length = fminf(delta, tExit - t0);
    if (!(length > 0)) break;
    const float t = t0 + 0.5f * length;
    const float q[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
    if (p.skipping) {
      const float leave = brickExit(p, q, o, d);
      if (leave > t) {
        const long long next = static_cast<long long>(ceilf((leave - tEnter) / delta - 0.5f));
        k = max(k, next - 1);
        continue;
      }
    }
    ++samples;
    const Sample s = classify(p, q, dd);
    if (!(s.opacity > 0)) {
      record(s, 0.f, 0.f, t, q);
      continue;
    }
    const float corrected = s.opacity >= 1.f                           ? 1.f
                            : (s.preCorrected >= 0 && length == delta) ? s.preCorrected
                                                                       : 1.f - powf(1.f - s.opacity, length * invVoxel);
    const float remaining = 1.f - acc.w;
    acc.x += remaining * s.r * corrected;
    acc.y += remaining * s.g * corrected;
    acc.z += remaining * s.b * corrected;
    acc.w += remaining * corrected;
    record(s, corrected, corrected * remaining, t, q);
    if (acc.w >= p.earlyTermination) break;
  }
  return acc;
}

__global__ void renderKernel(DeviceParams p, float4* out, unsigned long long* sampleCount) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x >= p.width || y >= p.height) return;
  unsigned long long samples = 0;
  const float4 c = march(p, x + 0.5, y + 0.5, samples, [](const Sample&, float, float, float, const float*) {});
  const float rest = (1 - c.w) * p.background[3];
  out[static_cast<long long>(y) * p.width + x] =
      make_float4(fminf(fmaxf(c.x + rest * p.background[0], 0.f), 1.f), fminf(fmaxf(c.y + rest * p.background[1], 0.f), 1.f),
                  fminf(fmaxf(c.z + rest * p.background[2], 0.f), 1.f), fminf(fmaxf(c.w + rest, 0.f), 1.f));
  atomicAdd(sampleCount, samples);
}

__global__ void traceKernel(DeviceParams p) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= p.traceCount) return;
  unsigned long long samples = 0;
  int n = 0;
  float* out = p.traceOut + static_cast<long long>(i) * p.traceCapacity * 8;
  march(p, p.tracePixels[2 * i], p.tracePixels[2 * i + 1], samples,
        [&](const Sample& s, float opacity, float visibility, float depth, const float* q) {
          if (n >= p.traceCapacity) return;
          float* o = out + 8 * n++;
          o[0] = s.scalar, o[1] = opacity, o[2] = visibility, o[3] = depth, o[4] = static_cast<float>(s.branch);
          o[5] = q[0], o[6] = q[1], o[7] = q[2];
        });
  p.traceLengths[i] = n;
}

// ---- host-side resource handling ----------------------------------------------------------------

template <typename T>
struct DeviceBuffer {
  T* ptr = nullptr;
  std::size_t count = 0;
  void resize(std::size_t n, const char* what) {
    if (n == count) return;
    release();
    if (n) check(cudaMalloc(&ptr, n * sizeof(T)), what);
    count = n;
  }
  void release() {
    if (ptr) cudaFree(ptr);
    ptr = nullptr;
    count = 0;
  }
  ~DeviceBuffer() { release(); }
};

struct TextureArray {
  cudaArray_t array = nullptr;
  cudaTextureObject_t texture = 0;
  cudaTextureObject_t pointTexture = 0;  // the same array without filtering
  void release() {
    if (texture) cudaDestroyTextureObject(texture);
    if (pointTexture) cudaDestroyTextureObject(pointTexture);
    pointTexture = 0;
    if (array) cudaFreeArray(array);
    texture = 0;
    array = nullptr;
  }
  ~TextureArray() { release(); }
};

cudaTextureObject_t makeTexture(cudaArray_t array, bool linear, cudaTextureReadMode readMode = cudaReadModeElementType) {
  cudaResourceDesc res{};
  res.resType = cudaResourceTypeArray;
  res.res.array.array = array;
  cudaTextureDesc tex{};
  tex.addressMode[0] = tex.addressMode[1] = tex.addressMode[2] = cudaAddressModeClamp;
  tex.filterMode = linear ? cudaFilterModeLinear : cudaFilterModePoint;
  tex.readMode = readMode;
  tex.normalizedCoords = 0;
  cudaTextureObject_t object = 0;
  check(cudaCreateTextureObject(&object, &res, &tex, nullptr), "creating a texture");
  return object;
}

template <typename T>
void upload3d(TextureArray& t, const T* data, const lwv::Dims& dims, const char* what) {
  t.release();
  const cudaChannelFormatDesc format = cudaCreateChannelDesc<T>();
  const cudaExtent extent = make_cudaExtent(dims[0], dims[1], dims[2]);
  check(cudaMalloc3DArray(&t.array, &format, extent), what);
  cudaMemcpy3DParms copy{};
  copy.srcPtr = make_cudaPitchedPtr(const_cast<T*>(data), dims[0] * sizeof(T), dims[0], dims[1]);
  copy.dstArray = t.array;
  copy.extent = extent;
  copy.kind = cudaMemcpyHostToDevice;
  check(cudaMemcpy3D(&copy), what);
  t.texture = makeTexture(t.array, true);
  t.pointTexture = makeTexture(t.array, false);
}

// How the compact layout stores a volume's codes: 8-bit ones as they are; 16-bit ones (int16 read
// by its 16 bits) as round((value − min) · spread), spread = 65535 / (max − min) ≥ 1, so that
// distinct values stay distinct and the texture unit's 16-bit filtering is 1/65535 of the range.
// A 16-bit voxel's value from its bits (int16 read as signed).
double valueOfBits(std::uint16_t bits, bool isSigned) {
  return isSigned ? static_cast<double>(static_cast<std::int16_t>(bits)) : static_cast<double>(bits);
}

struct CodeSpread {
  bool bytes = true;
  double lowest = 0, spread = 1;
  std::uint16_t stored(std::uint16_t bits, bool isSigned) const {
    const double value = valueOfBits(bits, isSigned);
    return static_cast<std::uint16_t>(std::lround(std::clamp((value - lowest) * spread, 0.0, 65535.0)));
  }
};

CodeSpread spreadOf(const lwv::VolumeView& v) {
  CodeSpread c;
  c.bytes = v.type == lwv::ScalarType::UInt8;
  if (c.bytes) return c;
  c.lowest = v.minValue;
  c.spread = v.maxValue > v.minValue ? 65535.0 / (v.maxValue - v.minValue) : 1.0;
  return c;
}

// The compact layout's array: the codes as CodeSpread stores them (16-bit ones through a staging
// slab). Its filtered texture reads [0,1]; its point texture the stored codes.
void uploadCodes(TextureArray& t, const lwv::VolumeView& v, const CodeSpread& codes, const char* what) {
  t.release();
  const cudaChannelFormatDesc format = codes.bytes ? cudaCreateChannelDesc<unsigned char>() : cudaCreateChannelDesc<unsigned short>();
  const cudaExtent extent = make_cudaExtent(v.dims[0], v.dims[1], v.dims[2]);
  check(cudaMalloc3DArray(&t.array, &format, extent), what);
  const std::size_t elementBytes = codes.bytes ? 1 : 2, slice = std::size_t{v.dims[0]} * v.dims[1];
  const std::size_t slabSlices = std::max<std::size_t>(1, (std::size_t{32} << 20) / std::max<std::size_t>(slice, 1));
  const bool isSigned = v.type == lwv::ScalarType::Int16;
  std::vector<std::uint16_t> staging;
  for (std::size_t z0 = 0; z0 < v.dims[2]; z0 += slabSlices) {
    const std::size_t slices = std::min<std::size_t>(slabSlices, v.dims[2] - z0);
    const void* source = static_cast<const unsigned char*>(v.data) + z0 * slice * elementBytes;
    if (!codes.bytes) {
      const auto* bits = static_cast<const std::uint16_t*>(source);
      staging.resize(slices * slice);
      for (std::size_t i = 0; i < staging.size(); ++i) staging[i] = codes.stored(bits[i], isSigned);
      source = staging.data();
    }
    cudaMemcpy3DParms copy{};
    copy.srcPtr = make_cudaPitchedPtr(const_cast<void*>(source), v.dims[0] * elementBytes, v.dims[0], v.dims[1]);
    copy.dstArray = t.array;
    copy.dstPos = make_cudaPos(0, 0, z0);
    copy.extent = make_cudaExtent(v.dims[0], v.dims[1], slices);
    copy.kind = cudaMemcpyHostToDevice;
    check(cudaMemcpy3D(&copy), what);
  }
  t.texture = makeTexture(t.array, true, cudaReadModeNormalizedFloat);
  t.pointTexture = makeTexture(t.array, false);
}

// The device's table, indexed by stored code: the host table's value of each code the volume can
// hold (16-bit: every value in [min, max]; other entries are never read).
std::vector<float> storedCodeTable(const lwv::VolumeView& v, const CodeSpread& codes, const std::vector<float>& table) {
  if (codes.bytes) return table;
  std::vector<float> stored(65536, 0.f);
  const bool isSigned = v.type == lwv::ScalarType::Int16;
  for (std::uint32_t bits = 0; bits < 65536; ++bits) {
    const double value = valueOfBits(static_cast<std::uint16_t>(bits), isSigned);
    if (value >= v.minValue && value <= v.maxValue) stored[codes.stored(static_cast<std::uint16_t>(bits), isSigned)] = table[bits];
  }
  return stored;
}

}  // namespace

std::string deviceUnavailableReason() {
  int count = 0;
  const cudaError_t status = cudaGetDeviceCount(&count);
  if (status == cudaErrorNoDevice || (status == cudaSuccess && count == 0)) return "no CUDA device";
  if (status == cudaErrorInsufficientDriver) {
    if (void* driver = dlopen("libcuda.so.1", RTLD_LAZY | RTLD_LOCAL)) {
      dlclose(driver);
    } else {
      return "no NVIDIA driver (libcuda.so.1 not found)";
    }
  }
  if (status == cudaErrorInsufficientDriver)
    return "the NVIDIA driver is missing or too old for CUDA " + std::to_string(CUDART_VERSION / 1000) + "." +
           std::to_string(CUDART_VERSION % 1000 / 10);
  if (status != cudaSuccess) return std::string("CUDA is not usable: ") + cudaGetErrorString(status);
  cudaDeviceProp prop{};
  if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) return "cannot query the CUDA device";
  if (prop.major < 9)
    return std::string("the CUDA device ") + prop.name + " has compute capability " + std::to_string(prop.major) + "." +
           std::to_string(prop.minor) + "; this build targets 9.0 (Hopper) and later";
  return {};
}

struct DeviceScene::Impl {
  DeviceParams params;
  TextureArray volume, gradients, table, corrected;
  DeviceBuffer<unsigned short> labels;
  DeviceBuffer<unsigned char> occupancy;
  DeviceBuffer<float> silhouette, property, widgets, brightness, keep;
  DeviceBuffer<unsigned> widgetMask;
  DeviceBuffer<float> sphereMaps;
  DeviceBuffer<int> litSphere;
  DeviceBuffer<float> valueTable;  // the compact layout's normalized value per code
  std::size_t scalarBytes = 0;     // per voxel, as the volume's array holds it
  DeviceBuffer<float4> image;
  DeviceBuffer<unsigned long long> counter;
  std::vector<float> hostCorrected;
  std::uint64_t rowsUploaded = 0;
  cudaEvent_t start = nullptr, stop = nullptr;

  void setFrame(const FrameSettings& f, const lwv::Viewport& vp) {
    const lwv::CameraBasis b = lwv::basisOf(f.camera);
    for (int a = 0; a < 3; ++a) {
      params.eye[a] = b.eye[a];
      params.forward[a] = b.forward[a];
      params.right[a] = b.right[a];
      params.up[a] = b.up[a];
    }
    const double aspect = static_cast<double>(vp.width) / vp.height;
    params.halfY = f.camera.orthographic ? f.camera.orthoHalfHeight : std::tan(0.5 * f.camera.fovY * lwv::kDegToRad);
    params.halfX = params.halfY * aspect;
    params.ortho = f.camera.orthographic;
    params.width = static_cast<int>(vp.width);
    params.height = static_cast<int>(vp.height);
    const lwv::RenderSettings& s = f.settings;
    params.step = static_cast<float>(s.step);
    params.earlyTermination = s.referenceQuality ? 2.f : static_cast<float>(s.earlyTermination);
    params.skipping = s.emptySpaceSkipping && !s.referenceQuality;
    params.shading = s.shading;
    params.classified = s.labelMode == lwv::LabelMode::Classified;
    params.precomputed = s.gradientMode == lwv::GradientMode::Precomputed && params.gradients != 0;
    for (int c = 0; c < 4; ++c) params.background[c] = s.background[c];
  }
};

DeviceScene::DeviceScene() : impl_(std::make_unique<Impl>()) {
  check(cudaEventCreate(&impl_->start), "creating an event");
  check(cudaEventCreate(&impl_->stop), "creating an event");
  impl_->counter.resize(1, "allocating a counter");
}

DeviceScene::~DeviceScene() {
  if (impl_->start) cudaEventDestroy(impl_->start);
  if (impl_->stop) cudaEventDestroy(impl_->stop);
}

void DeviceScene::uploadLabels(const lwv::BranchId* labels, std::size_t count) {
  if (!labels || !impl_->params.labels) throw lwv::PluginError("cuda renderer: new labels for a scene that had none");
  if (count != impl_->labels.count) throw lwv::PluginError("cuda renderer: new labels of another grid than the scene's");
  check(cudaMemcpy(impl_->labels.ptr, labels, count * sizeof(lwv::BranchId), cudaMemcpyHostToDevice), "uploading labels");
}

namespace {

// What the compact layout's filtered read of [0,1] becomes, normalized as VolumeView::normalize
// does (without its clamp, which the kernel applies): 8-bit codes t·255 are the values; 16-bit
// stored codes t·65535 are (value − min)·spread, i.e. t is already the normalized value.
void mapFilteredCodes(const lwv::VolumeView& v, const CodeSpread& codes, float& scale, float& offset) {
  const double span = v.maxValue - v.minValue;
  if (!codes.bytes) {
    scale = 1.f, offset = 0.f;
  } else {
    scale = span > 0 ? static_cast<float>(255.0 / span) : 0.f;
    offset = span > 0 ? static_cast<float>(-v.minValue / span) : 0.f;
  }
}

}  // namespace

void DeviceScene::releaseVolume() {
  auto& p = impl_->params;
  impl_->volume.release();
  impl_->gradients.release();
  impl_->labels.release();
  impl_->property.release();
  impl_->valueTable.release();
  p.volume = p.voxels = p.gradients = p.gradientVoxels = 0;
  p.labels = nullptr;
  p.property = nullptr;
  p.valueTable = nullptr;
}

void DeviceScene::uploadVolume(const rendering::SampledVolume& v, const VoxelSource& voxels) {
  releaseVolume();  // the previous scene's memory is free before this one is measured against it
  const std::size_t n = std::size_t{v.dims[0]} * v.dims[1] * v.dims[2];
  const bool compact = voxels.values == nullptr;
  const std::size_t scalarBytes = compact ? (voxels.codes.type == lwv::ScalarType::UInt8 ? 1 : 2) : sizeof(float);
  std::size_t freeBytes = 0, totalBytes = 0;
  check(cudaMemGetInfo(&freeBytes, &totalBytes), "querying device memory");
  const std::size_t needed = n * (scalarBytes + (v.property.empty() ? 0 : sizeof(float)) +
                                  (voxels.labels ? sizeof(unsigned short) : 0)) + (64u << 20);
  if (needed > freeBytes)
    throw lwv::PluginError("cuda renderer: not enough device memory for the volume: needs " +
                           std::to_string(needed >> 20) + " MiB, " + std::to_string(freeBytes >> 20) + " MiB free");
  auto& p = impl_->params;
  if (compact) {
    if (!voxels.table || voxels.codes.type == lwv::ScalarType::Float32 || voxels.codes.dims != v.dims)
      throw lwv::PluginError("cuda renderer: the compact layout needs 8- or 16-bit voxels and their table");
    const CodeSpread codes = spreadOf(voxels.codes);
    uploadCodes(impl_->volume, voxels.codes, codes, "uploading the volume");
    const std::vector<float> table = storedCodeTable(voxels.codes, codes, *voxels.table);
    impl_->valueTable.resize(table.size(), "allocating the value table");
    check(cudaMemcpy(impl_->valueTable.ptr, table.data(), table.size() * sizeof(float), cudaMemcpyHostToDevice),
          "uploading the value table");
    p.valueTable = impl_->valueTable.ptr;
    p.codeBytes = static_cast<int>(scalarBytes);
    mapFilteredCodes(voxels.codes, codes, p.valueScale, p.valueOffset);
  } else {
    upload3d(impl_->volume, voxels.values, v.dims, "uploading the volume");
    p.codeBytes = 0;
    p.valueScale = 1.f;
    p.valueOffset = 0.f;
  }
  p.volume = impl_->volume.texture;
  p.voxels = impl_->volume.pointTexture;
  if (voxels.labels) {
    impl_->labels.resize(n, "allocating labels");
    check(cudaMemcpy(impl_->labels.ptr, voxels.labels, n * sizeof(unsigned short), cudaMemcpyHostToDevice), "uploading labels");
    p.labels = impl_->labels.ptr;
  }
  if (!v.property.empty()) {
    impl_->property.resize(n, "allocating the property");
    check(cudaMemcpy(impl_->property.ptr, v.property.data(), n * sizeof(float), cudaMemcpyHostToDevice), "uploading the property");
    p.property = impl_->property.ptr;
  }
  impl_->scalarBytes = scalarBytes;
  const auto lo = lwv::boxLow(v.dims), hi = lwv::boxHigh(v.dims);
  for (int a = 0; a < 3; ++a) {
    p.dims[a] = static_cast<int>(v.dims[a]);
    p.spacing[a] = v.spacing[a];
    p.boxLo[a] = lo[a];
    p.boxHi[a] = hi[a];
  }
  p.voxel = static_cast<float>(std::min({v.spacing[0], v.spacing[1], v.spacing[2]}));
}

bool DeviceScene::uploadGradients(const std::vector<float>& g) {
  impl_->gradients.release();
  impl_->params.gradients = 0;
  impl_->params.gradientVoxels = 0;
  if (g.empty()) return false;
  std::size_t freeBytes = 0, totalBytes = 0;
  check(cudaMemGetInfo(&freeBytes, &totalBytes), "querying device memory");
  if (g.size() / 3 * sizeof(float4) + (64u << 20) > freeBytes) return false;  // shading takes them on the fly
  std::vector<float4> packed(g.size() / 3);
  for (std::size_t i = 0; i < packed.size(); ++i) packed[i] = make_float4(g[3 * i], g[3 * i + 1], g[3 * i + 2], 0.f);
  const lwv::Dims dims{static_cast<std::uint32_t>(impl_->params.dims[0]), static_cast<std::uint32_t>(impl_->params.dims[1]),
                       static_cast<std::uint32_t>(impl_->params.dims[2])};
  upload3d(impl_->gradients, packed.data(), dims, "uploading gradients");
  impl_->params.gradients = impl_->gradients.texture;
  impl_->params.gradientVoxels = impl_->gradients.pointTexture;
  return true;
}

void DeviceScene::uploadTables(const rendering::TableCopy& t, const std::vector<lwv::BranchId>& rows, bool reshape) {
  auto& p = impl_->params;
  const bool all = reshape || rows.empty() || !impl_->table.array;
  if (all || t.corrected.size() != t.effective.size()) {
    impl_->table.release();
    impl_->corrected.release();
    const cudaChannelFormatDesc rgba = cudaCreateChannelDesc<float4>(), one = cudaCreateChannelDesc<float>();
    check(cudaMallocArray(&impl_->table.array, &rgba, t.bins, t.rows), "allocating the table");
    check(cudaMallocArray(&impl_->corrected.array, &one, t.bins, t.rows), "allocating the table");
    impl_->table.texture = makeTexture(impl_->table.array, true);
    impl_->corrected.texture = makeTexture(impl_->corrected.array, true);
  }
  p.table = impl_->table.texture;
  p.corrected = impl_->corrected.texture;
  p.rows = static_cast<int>(t.rows);
  p.bins = static_cast<int>(t.bins);
  p.transparentBelow = t.transparentBelow;
  // Corrected opacities are prepared by the host table only in interactive mode; else the exact
  // pow is used for every sample (preCorrected = −1 marks that).
  const std::vector<float>& corrected = t.corrected;
  impl_->hostCorrected.assign(t.effective.size(), -1.f);
  if (corrected.size() == t.effective.size()) impl_->hostCorrected = corrected;
  auto uploadRow = [&](std::size_t r) {
    check(cudaMemcpy2DToArray(impl_->table.array, 0, r, t.effective.data() + r * t.bins, t.bins * sizeof(float4),
                              t.bins * sizeof(float4), 1, cudaMemcpyHostToDevice),
          "uploading a table row");
    check(cudaMemcpy2DToArray(impl_->corrected.array, 0, r, impl_->hostCorrected.data() + r * t.bins, t.bins * sizeof(float),
                              t.bins * sizeof(float), 1, cudaMemcpyHostToDevice),
          "uploading a table row");
    ++impl_->rowsUploaded;
  };
  if (all) {
    for (std::size_t r = 0; r < t.rows; ++r) uploadRow(r);
  } else {
    for (lwv::BranchId r : rows)
      if (r < t.rows) uploadRow(r);
  }
  std::vector<float> silhouette(t.rows);
  for (std::size_t r = 0; r < t.rows; ++r) silhouette[r] = std::clamp(t.styles[r].silhouette, 0.f, 1.f);
  impl_->silhouette.resize(t.rows, "allocating silhouettes");
  check(cudaMemcpy(impl_->silhouette.ptr, silhouette.data(), t.rows * sizeof(float), cudaMemcpyHostToDevice), "uploading silhouettes");
  p.silhouette = impl_->silhouette.ptr;
  uploadWidgets(t);
}

void DeviceScene::uploadWidgets(const rendering::TableCopy& t) {
  auto& p = impl_->params;
  p.transparentBelow = t.transparentBelow;  // widgets may make lower values visible
  p.widgetCount = static_cast<int>(t.widgets.size());
  auto put = [](auto& buffer, const auto& host, const char* what) {
    buffer.resize(host.size(), what);
    check(cudaMemcpy(buffer.ptr, host.data(), host.size() * sizeof(host[0]), cudaMemcpyHostToDevice), what);
  };
  if (t.rows) {  // the rows' style factors: widgets and lit-sphere styles take them
    put(impl_->brightness, t.brightness, "uploading styles");
    put(impl_->keep, t.keep, "uploading styles");
    p.brightness = impl_->brightness.ptr;
    p.keep = impl_->keep.ptr;
  }
  if (t.widgets.empty() || t.rows == 0) {
    p.widgetCount = 0;
    return;
  }
  std::vector<float> packed;
  for (const auto& w : t.widgets)
    packed.insert(packed.end(), {w.shape == lwv::TransferWidget2D::Shape::Rectangle ? 0.f : 1.f, w.x0, w.x1, w.topX0, w.topX1,
                                 w.y0, w.y1, w.color[0], w.color[1], w.color[2], w.opacity, 0.f});
  put(impl_->widgets, packed, "uploading 2-D widgets");
  std::vector<unsigned> mask(t.widgetMask.begin(), t.widgetMask.end());
  mask.resize(t.rows, 0u);
  put(impl_->widgetMask, mask, "uploading 2-D widget masks");
  p.widgets = impl_->widgets.ptr;
  p.widgetMask = impl_->widgetMask.ptr;
}

void DeviceScene::uploadLitSpheres(const rendering::TableCopy& t) {
  auto& p = impl_->params;
  p.litSphere = nullptr;
  p.litSphereRows = 0;
  if (t.sphereMaps.empty() || t.litSphere.empty()) return;
  std::vector<float> maps;
  for (const auto& m : t.sphereMaps) maps.insert(maps.end(), m.rgba.begin(), m.rgba.end());
  impl_->sphereMaps.resize(maps.size(), "allocating sphere maps");
  check(cudaMemcpy(impl_->sphereMaps.ptr, maps.data(), maps.size() * sizeof(float), cudaMemcpyHostToDevice), "uploading sphere maps");
  std::vector<int> rows(t.litSphere.begin(), t.litSphere.end());
  impl_->litSphere.resize(rows.size(), "allocating styles");
  check(cudaMemcpy(impl_->litSphere.ptr, rows.data(), rows.size() * sizeof(int), cudaMemcpyHostToDevice), "uploading styles");
  p.sphereMaps = impl_->sphereMaps.ptr;
  p.sphereSize = static_cast<int>(t.sphereMaps.front().width);
  p.litSphere = impl_->litSphere.ptr;
  p.litSphereRows = static_cast<int>(rows.size());
}

void DeviceScene::uploadOccupancy(const rendering::OccupancyGrid& grid) {
  const auto& b = grid.bricks();
  const std::size_t n = static_cast<std::size_t>(b[0] * b[1] * b[2]);
  std::vector<unsigned char> bytes(n);
  for (long long z = 0; z < b[2]; ++z)
    for (long long y = 0; y < b[1]; ++y)
      for (long long x = 0; x < b[0]; ++x) bytes[x + b[0] * (y + b[1] * z)] = grid.occupied(x, y, z) ? 1 : 0;
  impl_->occupancy.resize(n, "allocating the occupancy grid");
  check(cudaMemcpy(impl_->occupancy.ptr, bytes.data(), n, cudaMemcpyHostToDevice), "uploading the occupancy grid");
  impl_->params.occupancy = impl_->occupancy.ptr;
  for (int a = 0; a < 3; ++a) impl_->params.bricks[a] = b[a];
}

lwv::Image DeviceScene::render(const FrameSettings& frame, std::uint64_t& samples, double& milliseconds) {
  Impl& m = *impl_;
  m.setFrame(frame, frame.viewport);
  const std::size_t pixels = std::size_t{frame.viewport.width} * frame.viewport.height;
  m.image.resize(pixels, "allocating the image");
  check(cudaMemset(m.counter.ptr, 0, sizeof(unsigned long long)), "clearing a counter");
  const dim3 block(16, 8), grid((frame.viewport.width + 15) / 16, (frame.viewport.height + 7) / 8);
  check(cudaEventRecord(m.start), "recording an event");
  renderKernel<<<grid, block>>>(m.params, m.image.ptr, m.counter.ptr);
  check(cudaGetLastError(), "launching the render kernel");
  check(cudaEventRecord(m.stop), "recording an event");
  check(cudaEventSynchronize(m.stop), "rendering");
  float ms = 0;
  check(cudaEventElapsedTime(&ms, m.start, m.stop), "timing");
  milliseconds = ms;
  lwv::Image image(frame.viewport.width, frame.viewport.height);
  check(cudaMemcpy(image.rgba.data(), m.image.ptr, pixels * sizeof(float4), cudaMemcpyDeviceToHost), "reading the image");
  unsigned long long count = 0;
  check(cudaMemcpy(&count, m.counter.ptr, sizeof count, cudaMemcpyDeviceToHost), "reading a counter");
  samples = count;
  return image;
}

std::vector<lwv::RayTrace> DeviceScene::trace(const FrameSettings& frame, const std::vector<lwv::PixelPoint>& pixels) {
  Impl& m = *impl_;
  std::vector<lwv::RayTrace> traces(pixels.size());
  if (pixels.empty()) return traces;
  m.setFrame(frame, frame.viewport);
  // Capacity: the longest possible path through the box, in steps.
  double diagonal = 0;
  for (int a = 0; a < 3; ++a) {
    const double e = (m.params.boxHi[a] - m.params.boxLo[a]) * m.params.spacing[a];
    diagonal += e * e;
  }
  const int capacity = static_cast<int>(std::ceil(std::sqrt(diagonal) / (m.params.step * m.params.voxel))) + 2;
  DeviceBuffer<double> coordinates;
  DeviceBuffer<float> out;
  DeviceBuffer<int> lengths;
  std::vector<double> host(2 * pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) host[2 * i] = pixels[i].x, host[2 * i + 1] = pixels[i].y;
  coordinates.resize(host.size(), "allocating trace input");
  out.resize(pixels.size() * capacity * 8, "allocating trace output");
  lengths.resize(pixels.size(), "allocating trace output");
  check(cudaMemcpy(coordinates.ptr, host.data(), host.size() * sizeof(double), cudaMemcpyHostToDevice), "uploading pixels");
  DeviceParams p = m.params;
  p.tracePixels = coordinates.ptr;
  p.traceCount = static_cast<int>(pixels.size());
  p.traceCapacity = capacity;
  p.traceOut = out.ptr;
  p.traceLengths = lengths.ptr;
  traceKernel<<<static_cast<unsigned>((pixels.size() + 63) / 64), 64>>>(p);
  check(cudaGetLastError(), "launching the trace kernel");
  std::vector<float> samples(out.count);
  std::vector<int> counts(pixels.size());
  check(cudaMemcpy(counts.data(), lengths.ptr, counts.size() * sizeof(int), cudaMemcpyDeviceToHost), "reading traces");
  check(cudaMemcpy(samples.data(), out.ptr, samples.size() * sizeof(float), cudaMemcpyDeviceToHost), "reading traces");
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    traces[i].pixel = pixels[i];
    const float* s = samples.data() + i * capacity * 8;
    for (int k = 0; k < counts[i]; ++k, s += 8)
      traces[i].samples.push_back({s[0], s[1], s[2], s[3], static_cast<lwv::BranchId>(s[4]), {s[5], s[6], s[7]}});
  }
  return traces;
}

std::uint64_t DeviceScene::freeMemory() const {
  std::size_t freeBytes = 0, totalBytes = 0;
  check(cudaMemGetInfo(&freeBytes, &totalBytes), "querying device memory");
  return freeBytes;
}

std::uint64_t DeviceScene::voxelBytes() const {
  const std::uint64_t n = std::uint64_t(impl_->params.dims[0]) * impl_->params.dims[1] * impl_->params.dims[2];
  const bool labels = impl_->params.labels != nullptr, property = impl_->params.property != nullptr;
  const bool gradients = impl_->params.gradients != 0;
  return n * (impl_->scalarBytes + (labels ? 2 : 0) + (property ? 4 : 0) + (gradients ? 16 : 0)) +
         impl_->valueTable.count * sizeof(float);
}

std::uint64_t DeviceScene::takeRowsUploaded() {
  const std::uint64_t n = impl_->rowsUploaded;
  impl_->rowsUploaded = 0;
  return n;
}

}  // namespace lwv::cuda
