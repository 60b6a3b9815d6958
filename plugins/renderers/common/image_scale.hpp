// Image scale < 1: render fewer rays, then upscale bilinearly to the viewport.
#pragma once

#include <algorithm>
#include <cmath>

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

// Bilinear upscaling of a premultiplied image (image scale < 1).
inline lwv::Image upscale(const lwv::Image& small, const lwv::Viewport& to) {
  lwv::Image out(to.width, to.height);
  const double sx = static_cast<double>(small.width) / to.width, sy = static_cast<double>(small.height) / to.height;
  for (std::uint32_t y = 0; y < to.height; ++y)
    for (std::uint32_t x = 0; x < to.width; ++x) {
      const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, small.width - 1.0);
      const double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, small.height - 1.0);
      const auto x0 = static_cast<std::uint32_t>(fx), y0 = static_cast<std::uint32_t>(fy);
      const std::uint32_t x1 = std::min(x0 + 1, small.width - 1), y1 = std::min(y0 + 1, small.height - 1);
      const double ax = fx - x0, ay = fy - y0;
      float* o = out.pixel(x, y);
      for (int c = 0; c < 4; ++c)
        o[c] = static_cast<float>((1 - ay) * ((1 - ax) * small.pixel(x0, y0)[c] + ax * small.pixel(x1, y0)[c]) +
                                  ay * ((1 - ax) * small.pixel(x0, y1)[c] + ax * small.pixel(x1, y1)[c]));
    }
  return out;
}


}  // namespace lwv::rendering
