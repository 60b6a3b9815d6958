#include "core/image/plot.hpp"

#include "core/image/bitmap_font.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace lwv::kernel {

namespace {

class Canvas {
 public:
  explicit Canvas(std::uint32_t w, std::uint32_t h) : image(w, h) {
    for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = 1.f;  // opaque white
  }
  void dot(int x, int y, const std::array<float, 3>& c) {
    if (x < 0 || y < 0 || x >= static_cast<int>(image.width) || y >= static_cast<int>(image.height)) return;
    float* p = image.pixel(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
  void line(double x0, double y0, double x1, double y1, const std::array<float, 3>& c) {
    const int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      dot(static_cast<int>(std::lround(x0 + t * (x1 - x0))), static_cast<int>(std::lround(y0 + t * (y1 - y0))), c);
    }
  }
  void marker(double x, double y, const std::array<float, 3>& c) {
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) dot(static_cast<int>(x) + dx, static_cast<int>(y) + dy, c);
  }
  void text(int x, int y, const std::string& s, bool vertical = false) {
    const std::array<float, 3> black{0, 0, 0};
    for (char ch : s) {
      if (const auto* g = glyphOf(ch))
        for (int row = 0; row < 7; ++row)
          for (int col = 0; col < 5; ++col)
            if ((*g)[row] & (16 >> col)) vertical ? dot(x + row, y - col, black) : dot(x + col, y + row, black);
      vertical ? y -= 6 : x += 6;
    }
  }
  lwv::Image image;
};

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

lwv::Image plotLogLog(const PlotSpec& spec) {
  Canvas c(spec.width, spec.height);
  double xlo = 1e300, xhi = 0, ylo = 1e300, yhi = 0;
  for (const auto& s : spec.series)
    for (auto [x, y] : s.points)
      if (x > 0 && y > 0) {
        xlo = std::min(xlo, x), xhi = std::max(xhi, x), ylo = std::min(ylo, y), yhi = std::max(yhi, y);
      }
  if (xhi <= 0) xlo = ylo = 1, xhi = yhi = 10;
  const double lx0 = std::floor(std::log10(xlo)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(xhi)));
  const double ly0 = std::floor(std::log10(ylo)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(yhi)));
  const double left = 70, right = spec.width - 20.0, top = 40, bottom = spec.height - 50.0;
  auto px = [&](double x) { return left + (std::log10(x) - lx0) / (lx1 - lx0) * (right - left); };
  auto py = [&](double y) { return bottom - (std::log10(y) - ly0) / (ly1 - ly0) * (bottom - top); };
  const std::array<float, 3> grid{0.85f, 0.85f, 0.85f}, axis{0, 0, 0};
  for (double e = lx0; e <= lx1; ++e) {
    c.line(px(std::pow(10, e)), top, px(std::pow(10, e)), bottom, grid);
    c.text(static_cast<int>(px(std::pow(10, e))) - 10, static_cast<int>(bottom) + 8, label(std::pow(10, e)));
  }
  for (double e = ly0; e <= ly1; ++e) {
    c.line(left, py(std::pow(10, e)), right, py(std::pow(10, e)), grid);
    c.text(8, static_cast<int>(py(std::pow(10, e))) - 3, label(std::pow(10, e)));
  }
  c.line(left, bottom, right, bottom, axis);
  c.line(left, top, left, bottom, axis);
  c.text(static_cast<int>(left), 15, spec.title);
  c.text(static_cast<int>((left + right) / 2 - 3 * spec.xLabel.size()), static_cast<int>(bottom) + 28, spec.xLabel);
  c.text(30, static_cast<int>((top + bottom) / 2 + 3 * spec.yLabel.size()), spec.yLabel, true);
  for (const auto& s : spec.series) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const auto [x, y] = s.points[i];
      if (!(x > 0 && y > 0)) continue;
      if (s.line && i > 0 && s.points[i - 1].first > 0 && s.points[i - 1].second > 0)
        c.line(px(s.points[i - 1].first), py(s.points[i - 1].second), px(x), py(y), s.color);
      if (!s.line) c.marker(px(x), py(y), s.color);
    }
  }
  return c.image;
}

}  // namespace lwv::kernel
