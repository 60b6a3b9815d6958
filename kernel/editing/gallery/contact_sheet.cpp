#include "editing/gallery/contact_sheet.hpp"

#include <algorithm>

#include "core/image/text_raster.hpp"

namespace lwv::kernel {

lwv::Image contactSheet(const std::vector<lwv::Image>& images, const std::vector<std::string>& captions, std::uint32_t columns) {
  constexpr std::uint32_t kGap = 4;
  if (images.empty() || columns == 0) return {};
  const std::uint32_t w = images.front().width, h = images.front().height;
  const auto n = static_cast<std::uint32_t>(images.size());
  const std::uint32_t cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  lwv::Image sheet(cols * w + (cols + 1) * kGap, rows * h + (rows + 1) * kGap);
  for (std::size_t i = 3; i < sheet.rgba.size(); i += 4) sheet.rgba[i] = 1.f;
  TextStyle style;
  style.pixelHeight = std::clamp(h / 10.0, 9.0, 16.0);
  style.ink = {1.f, 1.f, 1.f}, style.halo = {0.f, 0.f, 0.f}, style.haloRadius = 1;
  for (std::uint32_t k = 0; k < n; ++k) {
    const lwv::Image& image = images[k];
    const std::uint32_t ox = kGap + (k % cols) * (w + kGap), oy = kGap + (k / cols) * (h + kGap);
    for (std::uint32_t y = 0; y < std::min(h, image.height); ++y)
      for (std::uint32_t x = 0; x < std::min(w, image.width); ++x) {
        const float* p = image.pixel(x, y);
        float* q = sheet.pixel(ox + x, oy + y);
        q[0] = p[0], q[1] = p[1], q[2] = p[2];  // premultiplied: over black as it is
      }
    if (k < captions.size() && !captions[k].empty())
      drawTextRaster(sheet, static_cast<int>(ox) + 3, static_cast<int>(oy + style.pixelHeight) + 2, captions[k], style);
  }
  return sheet;
}

}  // namespace lwv::kernel
