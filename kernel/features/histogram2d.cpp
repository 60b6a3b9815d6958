#include "features/histogram2d.hpp"

#include <algorithm>
#include <cmath>

namespace lwv::kernel {

const char* toString(FeatureSpace space) { return space == FeatureSpace::IntensitySusan ? "is" : "igm"; }

FeatureField susanFeature(const SusanField& susan) { return {"susan", susan.maxResponse, susan.response}; }

FeatureField gradientMagnitude(const Volume& volume) {
  const lwv::VolumeView v = volume.view();
  const long X = v.dims[0], Y = v.dims[1], Z = v.dims[2];
  std::vector<float> magnitude(v.size());
  auto I = [&](long x, long y, long z) { return 255.0 * v.normalizedAt(lwv::voxelIndex(v.dims, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), static_cast<std::uint32_t>(z))); };
  auto derivative = [&](long x, long y, long z, int axis, long n) {
    long p[3] = {x, y, z}, q[3] = {x, y, z};
    p[axis] = std::max(0L, p[axis] - 1), q[axis] = std::min(n - 1, q[axis] + 1);
    if (p[axis] == q[axis]) return 0.0;
    return (I(q[0], q[1], q[2]) - I(p[0], p[1], p[2])) / (static_cast<double>(q[axis] - p[axis]) * v.spacing[static_cast<std::size_t>(axis)]);
  };
  float largest = 0.f;
  for (long z = 0; z < Z; ++z)
    for (long y = 0; y < Y; ++y)
      for (long x = 0; x < X; ++x) {
        const double gx = derivative(x, y, z, 0, X), gy = derivative(x, y, z, 1, Y), gz = derivative(x, y, z, 2, Z);
        const auto m = static_cast<float>(std::sqrt(gx * gx + gy * gy + gz * gz));
        magnitude[static_cast<std::size_t>(x + X * (y + Y * z))] = m;
        largest = std::max(largest, m);
      }
  FeatureField f{"gradient", largest, std::vector<std::uint8_t>(magnitude.size(), 0)};
  if (largest > 0)
    for (std::size_t i = 0; i < magnitude.size(); ++i)
      f.values[i] = static_cast<std::uint8_t>(std::lround(255.0 * magnitude[i] / largest));
  return f;
}

Histogram2D histogram2d(const Volume& volume, const FeatureField& property, FeatureSpace space) {
  const lwv::VolumeView v = volume.view();
  Histogram2D h;
  h.space = space;
  h.yMax = property.maxValue;
  h.counts.assign(256 * 256, 0);
  for (std::size_t i = 0; i < v.size() && i < property.values.size(); ++i) {
    const auto column = static_cast<std::size_t>(std::min(255.0, std::floor(256.0 * v.normalizedAt(i))));
    ++h.counts[static_cast<std::size_t>(property.values[i]) * 256 + column];
  }
  return h;
}

lwv::Image histogramImage(const Histogram2D& h) {
  lwv::Image image;
  image.width = image.height = 256;
  image.rgba.assign(256 * 256 * 4, 0.f);
  const double fullest = static_cast<double>(*std::max_element(h.counts.begin(), h.counts.end()));
  const double scale = fullest > 0 ? 1.0 / std::log1p(fullest) : 0.0;
  for (int row = 0; row < 256; ++row)
    for (int column = 0; column < 256; ++column) {
      const auto grey = static_cast<float>(std::log1p(static_cast<double>(h.at(row, column))) * scale);
      float* p = &image.rgba[(static_cast<std::size_t>(255 - row) * 256 + static_cast<std::size_t>(column)) * 4];
      p[0] = p[1] = p[2] = grey * grey;  // sRGB-encoded on output: square for a perceptual ramp
      p[3] = 1.f;
    }
  return image;
}

}  // namespace lwv::kernel
