// The CUDA renderer's kernels: one thread per pixel (render) or traced ray (trace), marching as
// the CPU reference does — the ray, its segments, compositing, classification and shading are
// the host-and-device functions of renderers/common/march/, called here as the CPU ray marcher
// calls them. What is the GPU's own is how it reads (device_reads.cuh): the sample's scalar and
// the table rows through the texture unit's filtering (8-bit weights), the rest exactly.
#include <lwv/camera.hpp>
#include <lwv/transfer_function_2d.hpp>

#include "device_params.hpp"
#include "device_reads.cuh"
#include "march/box_and_bricks.hpp"
#include "march/classification.hpp"
#include "march/ray_segments.hpp"
#include "march/shading.hpp"
#include "occupancy_grid.hpp"

namespace lwv::cuda {

namespace {

using rendering::Rgba4;

constexpr int kBrick = rendering::OccupancyGrid::kBrick;

struct Sample {
  float scalar, opacity, preCorrected;
  Rgba4<float> colour;  // straight
  unsigned short branch;
};

__device__ int rowOf(const DeviceParams& p, int branch) { return min(branch, p.rows - 1); }

__device__ int litSphereOf(const DeviceParams& p, int row) { return p.litSphere && row < p.litSphereRows ? p.litSphere[row] : -1; }

// The row's 2-D widgets containing (value, property), blended over entry c.
__device__ void blendWidgets(const DeviceParams& p, int branch, float value, float property, Rgba4<float>& c) {
  const int row = rowOf(p, branch);
  unsigned mask = p.widgetMask[row];
  if (!mask) return;
  rendering::WidgetBlend<float> blend(c);
  for (int k = 0; mask; ++k, mask >>= 1) {
    if (!(mask & 1u)) continue;
    const float* w = p.widgets + kWidgetFloats * k;
    const float weight = lwv::widgetShapeWeight(w[0] != 0.f, w[1], w[2], w[3], w[4], w[5], w[6], value, property);
    if (weight > 0.f) blend.add(weight, w[10], p.keep[row], w + 7, p.brightness[row]);
  }
  blend.finish(c);
}

// A branch's entry with its widgets, and its silhouette strength.
__device__ Rgba4<float> styledEntry(const DeviceParams& p, int branch, float scalar, float exact, float property, bool widgets,
                                    float& silhouette) {
  Rgba4<float> e = tableEntry(p, branch, scalar);
  if (widgets) blendWidgets(p, branch, exact, property, e);
  silhouette = p.silhouette[rowOf(p, branch)];
  return e;
}

// The index-space gradient at q: precomputed, or central differences of the exactly
// interpolated field half a voxel each way.
__device__ void gradientAt(const DeviceParams& p, const float* q, const DeviceCell& cell, float* g) {
  if (p.precomputed) return precomputedGradient(p, cell, g);
  const auto at = [&](float dx, float dy, float dz) {
    const float shifted[3] = {q[0] + dx, q[1] + dy, q[2] + dz};
    return exactScalar(p, DeviceCell(p, shifted));
  };
  g[0] = at(0.5f, 0, 0) - at(-0.5f, 0, 0);
  g[1] = at(0, 0.5f, 0) - at(0, -0.5f, 0);
  g[2] = at(0, 0, 0.5f) - at(0, 0, -0.5f);
}

__device__ void shade(const DeviceParams& p, const float* q, const DeviceCell& cell, const float* toEye, float silhouette, int style,
                      Rgba4<float>& c) {
  float g[3], n[3], length;
  gradientAt(p, q, cell, g);
  if (!rendering::worldNormal(g, p.invSpacing, n, length)) return;
  if (style >= 0) {
    const float* map = p.sphereMaps + static_cast<std::int64_t>(style) * p.sphereSize * p.sphereSize * 4;
    return rendering::litSphereShade(n, length, p.right, p.up, p.forward, map, p.sphereSize, c);
  }
  rendering::phongShade(n, length, toEye, silhouette, p.voxel, c);
}

__device__ Sample classify(const DeviceParams& p, const float* q, const float* toEye) {
  Sample s{};
  const DeviceCell cell(p, q);
  const float clamped[3] = {static_cast<float>(cell.i0[0]) + cell.f[0], static_cast<float>(cell.i0[1]) + cell.f[1],
                            static_cast<float>(cell.i0[2]) + cell.f[2]};
  s.scalar = filteredScalar(p, clamped);
  s.branch = nearestLabel(p, cell);
  if (s.scalar < p.transparentBelow && !p.classified) {
    s.opacity = 0;  // transparent in every branch: no lookup, no shading
    s.preCorrected = 0;
    return s;
  }
  const bool widgets = p.widgetCount > 0 && p.property;
  const float exact = widgets ? exactScalar(p, cell) : s.scalar;
  const float property = widgets ? propertyAt(p, cell) : 0.f;
  float silhouette = 0;
  Rgba4<float> c;
  if (!p.classified || !p.labels) {
    c = styledEntry(p, s.branch, s.scalar, exact, property, widgets, silhouette);
  } else {
    c.corrected = 0;
    for (int k = 0; k < 8; ++k) {
      std::int64_t v[3];
      cornerOf(p, cell, k, v);
      float sil = 0;
      const Rgba4<float> e = styledEntry(p, labelOf(p, v[0], v[1], v[2]), s.scalar, exact, property, widgets, sil);
      const float w = rendering::cornerWeight(k, cell.f[0], cell.f[1], cell.f[2]);
      rendering::addCorner(c, e, w);
      silhouette += w * sil;
    }
    rendering::finishCorners(c);
    c.brightness = p.brightness ? p.brightness[rowOf(p, s.branch)] : 1.f;
  }
  const int style = p.shading ? litSphereOf(p, rowOf(p, s.branch)) : -1;
  if (c.a > 0 && p.shading) shade(p, q, cell, toEye, silhouette, style, c);
  s.opacity = fminf(fmaxf(c.a, 0.f), 1.f);
  // Silhouettes, lit-sphere maps and widgets change the opacity after the lookup: correct it afresh.
  s.preCorrected = silhouette > 0 || style >= 0 ? -1.f : c.corrected;
  s.colour = c;
  return s;
}

// The march of the CPU's RayMarcher; `record` receives (sample, corrected opacity, visibility, depth, position).
template <typename Record>
__device__ Rgba4<float> march(const DeviceParams& p, double px, double py, unsigned long long& samples, Record&& record) {
  double od[3], dd[3];
  lwv::rayThroughPixel(p.eye, p.forward, p.right, p.up, p.halfX, p.halfY, p.ortho, p.width, p.height, px, py, od, dd);
  float o[3], d[3], toEye[3];
  for (int a = 0; a < 3; ++a) {
    o[a] = static_cast<float>(od[a] / p.spacing[a]);
    d[a] = static_cast<float>(dd[a] / p.spacing[a]);
    toEye[a] = static_cast<float>(-dd[a]);
  }
  Rgba4<float> acc;
  acc.corrected = 0;
  rendering::RaySegments<float> path;
  if (!rendering::clipToBox(o, d, p.boxLo, p.boxHi, path.tEnter, path.tExit)) return acc;
  path.delta = p.delta;
  const std::int64_t segments = path.count();
  for (std::int64_t k = 0; k < segments; ++k) {
    float t, length;
    if (!path.at(k, t, length)) break;
    const float q[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
    if (p.skipping) {
      std::int64_t b[3];
      rendering::brickOf(q, p.bricks, kBrick, b);
      if (!p.occupancy[b[0] + p.bricks[0] * (b[1] + p.bricks[1] * b[2])]) {
        const float leave = rendering::leaveBrick(b, kBrick, o, d);
        if (leave > t) {  // an empty brick: on at the first segment beyond it
          k = max(k, path.firstBeyond(leave) - 1);
          continue;
        }
      }
    }
    ++samples;
    Sample s = classify(p, q, toEye);
    if (!(s.opacity > 0)) {
      record(s, 0.f, 0.f, t, q);
      continue;
    }
    const float corrected = rendering::correctedOpacity(s.opacity, s.preCorrected, length, path.delta, p.invVoxel);
    Rgba4<float> premultiplied;
    premultiplied.r = s.colour.r * s.opacity, premultiplied.g = s.colour.g * s.opacity, premultiplied.b = s.colour.b * s.opacity;
    premultiplied.a = s.opacity;
    rendering::rescalePremultiplied(premultiplied, s.opacity, corrected);
    const float visibility = rendering::compositeUnder(acc, premultiplied);
    record(s, corrected, visibility, t, q);
    if (!(acc.a < p.earlyTermination)) break;
  }
  return acc;
}

__global__ void renderKernel(DeviceParams p, float4* out, unsigned long long* sampleCount) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x >= p.width || y >= p.height) return;
  unsigned long long samples = 0;
  const Rgba4<float> c = march(p, x + 0.5, y + 0.5, samples, [](const Sample&, float, float, float, const float*) {});
  const float rest = (1 - c.a) * p.background[3];
  out[static_cast<long long>(y) * p.width + x] =
      make_float4(fminf(fmaxf(c.r + rest * p.background[0], 0.f), 1.f), fminf(fmaxf(c.g + rest * p.background[1], 0.f), 1.f),
                  fminf(fmaxf(c.b + rest * p.background[2], 0.f), 1.f), fminf(fmaxf(c.a + rest, 0.f), 1.f));
  atomicAdd(sampleCount, samples);
}

__global__ void traceKernel(DeviceParams p) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= p.traceCount) return;
  unsigned long long samples = 0;
  int n = 0;
  float* out = p.traceOut + static_cast<long long>(i) * p.traceCapacity * kTraceFloats;
  march(p, p.tracePixels[2 * i], p.tracePixels[2 * i + 1], samples,
        [&](const Sample& s, float opacity, float visibility, float depth, const float* q) {
          if (n >= p.traceCapacity) return;
          float* o = out + kTraceFloats * n++;
          o[0] = s.scalar, o[1] = opacity, o[2] = visibility, o[3] = depth, o[4] = static_cast<float>(s.branch);
          o[5] = q[0], o[6] = q[1], o[7] = q[2];
        });
  p.traceLengths[i] = n;
}

}  // namespace

void launchRender(const DeviceParams& p, float4* image, unsigned long long* sampleCount) {
  const dim3 block(16, 8), grid((p.width + 15) / 16, (p.height + 7) / 8);
  renderKernel<<<grid, block>>>(p, image, sampleCount);
}

void launchTrace(const DeviceParams& p) {
  traceKernel<<<static_cast<unsigned>((p.traceCount + 63) / 64), 64>>>(p);
}

}  // namespace lwv::cuda
