// lwv SDK — images, pixels and the samples along a ray.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv {

/// A rendered image: width × height pixels, row-major from the top-left, 4 floats per pixel.
/// Colour is linear RGB premultiplied by alpha (as front-to-back compositing accumulates it);
/// alpha is the accumulated opacity. Every component is finite and in [0,1].
struct Image {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<float> rgba;  ///< 4·width·height floats

  Image() = default;
  Image(std::uint32_t w, std::uint32_t h) : width(w), height(h), rgba(std::size_t{4} * w * h, 0.f) {}
  float* pixel(std::uint32_t x, std::uint32_t y) { return rgba.data() + 4 * (std::size_t{y} * width + x); }
  const float* pixel(std::uint32_t x, std::uint32_t y) const {
    return rgba.data() + 4 * (std::size_t{y} * width + x);
  }
};

/// A pixel position in image coordinates (origin top-left; the centre of pixel (i, j) is at
/// (i + 0.5, j + 0.5)).
struct PixelPoint {
  double x = 0.0;
  double y = 0.0;
};

/// One sample along a primary ray, exactly as the image's compositing used it.
struct RaySample {
  float scalar = 0.f;      ///< interpolated value, normalized to [0,1]
  float opacity = 0.f;     ///< opacity of this step after opacity correction, [0,1]
  float visibility = 0.f;  ///< contribution to the pixel: opacity · (1 − accumulated alpha before it)
  float depth = 0.f;       ///< distance from the ray origin, world units
  BranchId branch = 0;     ///< branch label at the sample (nearest voxel)
  std::array<float, 3> position{0.f, 0.f, 0.f};  ///< index-space position (voxel units)
};

/// The samples of one ray, front to back.
struct RayTrace {
  PixelPoint pixel;
  std::vector<RaySample> samples;
};

}  // namespace lwv
