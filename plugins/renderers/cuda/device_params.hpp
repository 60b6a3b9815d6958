// What a kernel launch receives: the scene's device resources and the frame, by value. Compiled
// only by nvcc (render_kernels.cu reads it, device_resources.cu fills it).
#pragma once

#include <cuda_runtime.h>

#include <cstdint>

namespace lwv::cuda {

struct DeviceParams {
  cudaTextureObject_t volume = 0, table = 0, corrected = 0, gradients = 0;
  cudaTextureObject_t voxels = 0;  // the volume's array again, point-sampled: exact voxel values
  cudaTextureObject_t gradientVoxels = 0;  // the gradients' array, point-sampled
  // The compact layout: the array holds the volume's codes — 8-bit ones as they are, 16-bit ones
  // spread over the full 16 bits (the texture unit filters 16-bit texels to 16-bit precision: a
  // volume spanning a few thousand codes would have its interpolated values rounded to whole
  // codes). Point reads look a code's normalized value up in valueTable (from the host's
  // rendering::normalizedTableOf, so that they equal the float layout's values); filtered reads
  // map the texture's [0,1] through valueScale and valueOffset. valueTable null: the float layout.
  const float* valueTable = nullptr;
  int codeBytes = 0;
  float valueScale = 1, valueOffset = 0;
  const unsigned short* labels = nullptr;
  const unsigned char* occupancy = nullptr;
  const float* silhouette = nullptr;  // per row
  // 2-D transfer functions: the property per voxel on [0,1], the widgets, per row the widgets'
  // bits and the style's brightness and opacity factor (as TableCopy::blendWidgets).
  const float* property = nullptr;
  const float* widgets = nullptr;  // kWidgetFloats per widget: see packWidget (device_resources.cu)
  int widgetCount = 0;
  const unsigned* widgetMask = nullptr;
  const float* brightness = nullptr;
  const float* keep = nullptr;
  // Lit-sphere styles: the maps (RGBA, sphereSize² each, one after the other) and per row the map or −1.
  const float* sphereMaps = nullptr;
  int sphereSize = 0;
  const int* litSphere = nullptr;
  int litSphereRows = 0;
  std::uint32_t dims[3] = {0, 0, 0};
  std::int64_t bricks[3] = {0, 0, 0};
  double spacing[3] = {1, 1, 1};
  float invSpacing[3] = {1, 1, 1};
  float boxLo[3] = {0, 0, 0}, boxHi[3] = {0, 0, 0};  // index space
  float voxel = 1;
  int rows = 0, bins = 0;
  float transparentBelow = 0;
  // Frame:
  double eye[3], forward[3], right[3], up[3];
  double halfX = 1, halfY = 1;
  int width = 0, height = 0;
  bool ortho = false;
  float earlyTermination = 2.f;
  float delta = 0.5f, invVoxel = 1;  // the step in world units and 1 / the voxel length, rounded from double as the CPU's
  bool skipping = true, shading = true, classified = false, precomputed = false;
  float background[4] = {0, 0, 0, 0};
  // Trace output:
  const double* tracePixels = nullptr;
  int traceCount = 0, traceCapacity = 0;
  float* traceOut = nullptr;  // kTraceFloats per sample
  int* traceLengths = nullptr;
};

/// A packed 2-D widget: shape (0 rectangle, 1 trapezoid), x0, x1, topX0, topX1, y0, y1, r, g, b, opacity, padding.
constexpr int kWidgetFloats = 12;
/// A traced sample: scalar, corrected opacity, visibility, depth, branch, x, y, z (index space).
constexpr int kTraceFloats = 8;

/// The kernels' launches (render_kernels.cu): one thread per pixel or traced ray.
void launchRender(const DeviceParams& p, float4* image, unsigned long long* sampleCount);
void launchTrace(const DeviceParams& p);

}  // namespace lwv::cuda
