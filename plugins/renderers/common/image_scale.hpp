// Image scale < 1: render fewer rays, then upscale bilinearly to the viewport.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/renderer.hpp>

namespace lwv::rendering {

/// The viewport actually rendered for the settings' image scale (reference quality: full size).
inline lwv::Viewport scaledViewport(const lwv::Viewport& viewport, const lwv::RenderSettings& settings) {
  const double scale = settings.referenceQuality ? 1.0 : std::clamp(settings.imageScale, 1e-3, 1.0);
  if (scale >= 1.0) return viewport;
  return {std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(viewport.width * scale))),
          std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(viewport.height * scale)))};
}

// Bilinear upscaling of a premultiplied image (image scale < 1). Each column's taps and weight
// are found once, not per pixel: a coarse 700×730 frame spent 10 ms here (the studio shows one
// after every change), for the same arithmetic per pixel, hence the same image.
inline lwv::Image upscale(const lwv::Image& small, const lwv::Viewport& to) {
  struct Taps {
    std::uint32_t first, second;
    double weight;  // of the second
  };
  auto tapsOf = [](std::uint32_t i, double ratio, std::uint32_t size) {
    const double f = std::clamp((i + 0.5) * ratio - 0.5, 0.0, size - 1.0);
    const auto first = static_cast<std::uint32_t>(f);
    return Taps{first, std::min(first + 1, size - 1), f - first};
  };
  lwv::Image out(to.width, to.height);
  const double sx = static_cast<double>(small.width) / to.width, sy = static_cast<double>(small.height) / to.height;
  std::vector<Taps> columns(to.width);
  for (std::uint32_t x = 0; x < to.width; ++x) columns[x] = tapsOf(x, sx, small.width);
  for (std::uint32_t y = 0; y < to.height; ++y) {
    const Taps row = tapsOf(y, sy, small.height);
    const double ay = row.weight;
    const float* top = small.pixel(0, row.first);
    const float* bottom = small.pixel(0, row.second);
    float* o = out.pixel(0, y);
    for (std::uint32_t x = 0; x < to.width; ++x, o += 4) {
      const Taps& t = columns[x];
      const double ax = t.weight;
      const float *p00 = top + 4 * t.first, *p10 = top + 4 * t.second;
      const float *p01 = bottom + 4 * t.first, *p11 = bottom + 4 * t.second;
      for (int c = 0; c < 4; ++c)
        o[c] = static_cast<float>((1 - ay) * ((1 - ax) * p00[c] + ax * p10[c]) + ay * ((1 - ax) * p01[c] + ax * p11[c]));
    }
  }
  return out;
}

}  // namespace lwv::rendering
