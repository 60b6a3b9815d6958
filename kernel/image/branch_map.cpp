#include "image/branch_map.hpp"

#include <cmath>
#include <map>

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
      std::map<lwv::BranchId, float> visibility;
      float alpha = 0.f;
      for (const auto& s : traces[x].samples) visibility[s.branch] += s.visibility, alpha += s.visibility;
      if (visibility.empty() || !(alpha > 0.f)) continue;
      auto best = visibility.begin();
      for (auto it = visibility.begin(); it != visibility.end(); ++it)
        if (it->second > best->second) best = it;
      const auto c = branchColor(best->first);
      float* px = &image.rgba[(static_cast<std::size_t>(y) * vp.width + x) * 4];
      alpha = std::min(alpha, 1.f);
      px[0] = c[0] * alpha, px[1] = c[1] * alpha, px[2] = c[2] * alpha, px[3] = alpha;  // premultiplied
      if (dominant) (*dominant)[static_cast<std::size_t>(y) * vp.width + x] = static_cast<std::uint16_t>(best->first);
    }
  }
  return image;
}

}  // namespace lwv::kernel
