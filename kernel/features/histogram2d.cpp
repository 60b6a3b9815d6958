#include "features/histogram2d.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "features/background.hpp"
#include "core/image/text_raster.hpp"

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

Histogram2D histogram2d(const Volume& volume, const FeatureField& property, FeatureSpace space, const HistogramMask& mask) {
  const lwv::VolumeView v = volume.view();
  Histogram2D h;
  h.space = space;
  h.yMax = property.maxValue;
  h.xMin = v.minValue, h.xMax = v.maxValue;
  h.counts.assign(256 * 256, 0);
  const BackgroundRange background = borderBackground(v);
  if (background.found) {
    h.backgroundLo = std::clamp(static_cast<int>(std::floor(background.lo * 256)), 0, 255);
    h.backgroundHi = std::clamp(static_cast<int>(std::ceil(background.hi * 256)) - 1, h.backgroundLo, 255);
  }
  std::vector<bool> wanted;
  if (!mask.branches.empty() && mask.labels) {
    wanted.assign(65536, false);
    for (lwv::BranchId b : mask.branches) wanted[b] = true;
  }
  const auto reach = static_cast<std::uint32_t>(std::max(0, mask.borderReach));
  const lwv::Dims d = v.dims;
  auto nearFace = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    return x < reach || y < reach || z < reach || x + reach >= d[0] || y + reach >= d[1] || z + reach >= d[2];
  };
  for (std::uint32_t z = 0; z < d[2]; ++z)
    for (std::uint32_t y = 0; y < d[1]; ++y)
      for (std::uint32_t x = 0; x < d[0]; ++x) {
        const std::size_t i = lwv::voxelIndex(d, x, y, z);
        if (i >= property.values.size()) continue;
        if (reach > 0 && nearFace(x, y, z)) {
          ++h.excludedBorder;
          continue;
        }
        if (!wanted.empty() && (i >= mask.labels->size() || !wanted[(*mask.labels)[i]])) {
          ++h.excludedBranches;
          continue;
        }
        const auto column = static_cast<std::size_t>(std::min(255.0, std::floor(256.0 * v.normalizedAt(i))));
        ++h.counts[static_cast<std::size_t>(property.values[i]) * 256 + column];
      }
  return h;
}

lwv::Image histogramImage(const Histogram2D& h) {
  constexpr double kFloor = 0.15;  // the tone of a bin of one voxel: visible on black
  lwv::Image image(256, 256);
  std::uint64_t fullest = 0, fullestAnywhere = 0;
  for (int row = 0; row < 256; ++row)
    for (int column = 0; column < 256; ++column) {
      fullestAnywhere = std::max(fullestAnywhere, h.at(row, column));
      if (!h.isBackground(column)) fullest = std::max(fullest, h.at(row, column));
    }
  if (fullest == 0) fullest = fullestAnywhere;
  const double scale = fullest > 0 ? 1.0 / std::log1p(static_cast<double>(fullest)) : 0.0;
  for (int row = 0; row < 256; ++row)
    for (int column = 0; column < 256; ++column) {
      const std::uint64_t count = h.at(row, column);
      const double t = count == 0 ? 0.0 : std::min(1.0, kFloor + (1 - kFloor) * std::log1p(static_cast<double>(count)) * scale);
      const auto grey = static_cast<float>(t * t);  // sRGB-encoded on output: square for a perceptual ramp
      float* p = image.pixel(static_cast<std::uint32_t>(column), static_cast<std::uint32_t>(255 - row));
      const bool tinted = h.isBackground(column);
      p[0] = tinted ? 0.35f * grey : grey, p[1] = tinted ? 0.6f * grey : grey, p[2] = grey;
      if (tinted && count == 0) p[0] = 0.02f, p[1] = 0.03f, p[2] = 0.08f;  // the band shows where nothing is counted
      p[3] = 1.f;
    }
  return image;
}

namespace {

std::string tickText(double value) {
  std::ostringstream out;
  out << std::setprecision(4) << value;
  return out.str();
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double rough = (hi - lo) / 5, decade = std::pow(10.0, std::floor(std::log10(rough)));
  const double step = decade * (rough / decade < 1.5 ? 1 : rough / decade < 3.5 ? 2 : rough / decade < 7.5 ? 5 : 10);
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

lwv::Image histogramPlot(const Histogram2D& h, const std::string& propertyTitle) {
  constexpr int kLeft = 62, kRight = 14, kTop = 22, kBottom = 52, kSide = 256;
  const lwv::Image body = histogramImage(h);
  lwv::Image plot(kLeft + kSide + kRight, kTop + kSide + kBottom);
  for (std::size_t i = 0; i < plot.rgba.size(); i += 4) plot.rgba[i] = plot.rgba[i + 1] = plot.rgba[i + 2] = plot.rgba[i + 3] = 1.f;
  for (std::uint32_t y = 0; y < 256; ++y)
    for (std::uint32_t x = 0; x < 256; ++x) std::copy_n(body.pixel(x, y), 4, plot.pixel(x + kLeft, y + kTop));
  TextStyle text;
  text.pixelHeight = 11, text.ink = {0.1f, 0.1f, 0.1f}, text.haloRadius = 0;
  TextStyle axis = text;
  const double x0 = kLeft, y0 = kTop + kSide;  // the origin, bottom-left of the body
  drawLine(plot, x0, y0, x0 + kSide, y0, axis, 1.0);
  drawLine(plot, x0, y0, x0, kTop, axis, 1.0);
  for (double t : niceTicks(h.xMin, h.xMax)) {
    const double x = x0 + (h.xMax > h.xMin ? (t - h.xMin) / (h.xMax - h.xMin) * kSide : 0);
    drawLine(plot, x, y0, x, y0 + 4, axis, 1.0);
    const std::string label = tickText(t);
    drawTextRaster(plot, static_cast<int>(x) - measureText(label, text).width / 2, static_cast<int>(y0) + 15, label, text);
  }
  for (double t : niceTicks(0, h.yMax)) {
    const double y = y0 - (h.yMax > 0 ? t / h.yMax * kSide : 0);
    drawLine(plot, x0 - 4, y, x0, y, axis, 1.0);
    const std::string label = tickText(t);
    drawTextRaster(plot, static_cast<int>(x0) - 6 - measureText(label, text).width, static_cast<int>(y) + 4, label, text);
  }
  if (h.backgroundLo >= 0) {  // bracket the background's columns under the axis
    TextStyle blue = text;
    blue.ink = {0.1f, 0.3f, 0.8f};
    const double a = x0 + h.backgroundLo, b = x0 + h.backgroundHi + 1;
    drawLine(plot, a, y0 + 20, b, y0 + 20, blue, 2.0);
    const std::string label = "background";
    drawTextRaster(plot, std::clamp(static_cast<int>((a + b) / 2) - measureText(label, text).width / 2, 2, kLeft + kSide - 40), static_cast<int>(y0) + 32, label, blue);
  }
  const std::string xTitle = "intensity (the volume's units)";
  drawTextRaster(plot, kLeft + (kSide - measureText(xTitle, text).width) / 2, kTop + kSide + 46, xTitle, text);
  drawTextRaster(plot, 2, 14, propertyTitle, text);  // the y title above the axis, left-aligned
  return plot;
}

}  // namespace lwv::kernel
