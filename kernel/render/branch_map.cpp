#include "render/branch_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/image/text_raster.hpp"

namespace lwv::kernel {

std::array<float, 3> branchColor(lwv::BranchId branch) {
  const double h = std::fmod(0.12 + 0.6180339887 * branch, 1.0) * 6.0;  // hue in sextants
  const double f = h - std::floor(h);
  const float v = 0.95f, p = 0.25f, q = static_cast<float>(v - (v - p) * f), t = static_cast<float>(p + (v - p) * f);
  switch (static_cast<int>(h)) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

std::uint16_t dominantBranch(const lwv::RayTrace& trace) {
  std::map<lwv::BranchId, float> visibility;
  float alpha = 0.f;
  for (const auto& s : trace.samples) visibility[s.branch] += s.visibility, alpha += s.visibility;
  if (visibility.empty() || !(alpha > 0.f)) return 0xFFFF;
  auto best = visibility.begin();
  for (auto it = visibility.begin(); it != visibility.end(); ++it)
    if (it->second > best->second) best = it;
  return static_cast<std::uint16_t>(best->first);
}

lwv::Image branchMap(RendererSession& renderer, std::vector<std::uint16_t>* dominant) {
  const lwv::Viewport vp = renderer.viewport();
  lwv::Image image;
  image.width = vp.width, image.height = vp.height;
  image.rgba.assign(static_cast<std::size_t>(vp.width) * vp.height * 4, 0.f);
  if (dominant) dominant->assign(static_cast<std::size_t>(vp.width) * vp.height, 0xFFFF);
  std::vector<lwv::PixelPoint> row(vp.width);
  for (std::uint32_t y = 0; y < vp.height; ++y) {
    for (std::uint32_t x = 0; x < vp.width; ++x) row[x] = {x + 0.5, y + 0.5};
    const auto traces = renderer.trace(row);
    for (std::uint32_t x = 0; x < vp.width && x < traces.size(); ++x) {
      const std::uint16_t branch = dominantBranch(traces[x]);
      if (branch == 0xFFFF) continue;
      float alpha = 0.f;
      for (const auto& s : traces[x].samples) alpha += s.visibility;
      const auto c = branchColor(branch);
      float* px = &image.rgba[(static_cast<std::size_t>(y) * vp.width + x) * 4];
      alpha = std::min(alpha, 1.f);
      px[0] = c[0] * alpha, px[1] = c[1] * alpha, px[2] = c[2] * alpha, px[3] = alpha;  // premultiplied
      if (dominant) (*dominant)[static_cast<std::size_t>(y) * vp.width + x] = branch;
    }
  }
  return image;
}

void drawBranchMapLegend(lwv::Image& map, const std::vector<std::uint16_t>& dominant, std::size_t rows) {
  std::map<std::uint16_t, std::size_t> pixels;
  std::size_t shown = 0;
  for (auto b : dominant)
    if (b != 0xFFFF) ++pixels[b], ++shown;
  if (shown == 0) return;
  std::vector<std::pair<std::uint16_t, std::size_t>> order(pixels.begin(), pixels.end());
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  TextStyle style;
  style.pixelHeight = std::max(12.0, 0.02 * map.height);
  style.ink = {0.05f, 0.05f, 0.05f};
  const int line = static_cast<int>(std::lround(1.4 * style.pixelHeight)), swatch = static_cast<int>(std::lround(style.pixelHeight));
  int y = line;
  auto row = [&](const std::string& text, const std::array<float, 3>* colour) {
    if (colour)
      for (int dy = -swatch + 2; dy <= 2; ++dy)
        for (int dx = 0; dx < swatch; ++dx)
          if (dx + 6 < static_cast<int>(map.width) && y + dy >= 0 && y + dy < static_cast<int>(map.height)) {
            float* p = map.pixel(static_cast<std::uint32_t>(dx + 6), static_cast<std::uint32_t>(y + dy));
            p[0] = (*colour)[0], p[1] = (*colour)[1], p[2] = (*colour)[2], p[3] = 1.f;
          }
    drawTextRaster(map, 6 + swatch + 6, y, text, style);
    y += line;
  };
  for (std::size_t i = 0; i < order.size() && i < rows; ++i) {
    char text[64];
    std::snprintf(text, sizeof text, "branch %u · %.1f %%", static_cast<unsigned>(order[i].first),
                  100.0 * static_cast<double>(order[i].second) / static_cast<double>(shown));
    const auto colour = branchColor(order[i].first);
    row(text, &colour);
  }
  if (order.size() > rows) row("+ " + std::to_string(order.size() - rows) + " more", nullptr);
}

}  // namespace lwv::kernel
