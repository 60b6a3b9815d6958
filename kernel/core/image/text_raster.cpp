#include "core/image/text_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "core/image/bitmap_font.hpp"

namespace lwv::kernel {

namespace {

/// The process's one FreeType face (FreeType objects are not thread-safe: every use holds `mutex`).
struct Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::mutex mutex;

  Face() {
    if (FT_Init_FreeType(&library) != 0) return;
    std::vector<std::string> candidates;
    if (const char* chosen = std::getenv("LWV_FONT"); chosen && *chosen) candidates.emplace_back(chosen);
    candidates.emplace_back("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
    candidates.emplace_back("/usr/share/fonts/TTF/DejaVuSans.ttf");
    for (const auto& path : candidates)
      if (FT_New_Face(library, path.c_str(), 0, &face) == 0) break;
      else face = nullptr;
  }
  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  static Face& instance() {
    static Face f;
    return f;
  }
};

/// UTF-8 to code points; a malformed sequence becomes U+FFFD.
std::vector<char32_t> codePoints(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    bool valid = true;
    for (int k = 1; k <= extra; ++k) {
      const auto n = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      valid = valid && (n >> 6) == 0x2;
      cp = (cp << 6) | (n & 0x3F);
    }
    out.push_back(valid ? cp : 0xFFFD);
    i += valid ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

/// A coverage mask of the text, its origin (the baseline's left end) at (originX, originY) in it.
struct Mask {
  int width = 0, height = 0, originX = 0, originY = 0;
  std::vector<float> coverage;
  float& at(int x, int y) { return coverage[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
  float get(int x, int y) const {
    return x < 0 || y < 0 || x >= width || y >= height ? 0.f : coverage[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  }
};

Mask rasterizeBitmapFont(const std::string& text, const TextStyle& style) {
  const int scale = std::max(1, static_cast<int>(std::lround(style.pixelHeight / 8.0)));
  Mask m;
  m.width = static_cast<int>(text.size()) * 6 * scale + 1, m.height = 8 * scale, m.originY = 7 * scale;
  m.coverage.assign(static_cast<std::size_t>(m.width * m.height), 0.f);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto* glyph = glyphOf(text[i]);
    if (!glyph) continue;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if ((*glyph)[static_cast<std::size_t>(row)] & (1u << (4 - col)))
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx) m.at(static_cast<int>(i) * 6 * scale + col * scale + dx, row * scale + dy) = 1.f;
  }
  return m;
}

Mask rasterize(const std::string& text, const TextStyle& style) {
  Face& f = Face::instance();
  if (!f.face) return rasterizeBitmapFont(text, style);
  const std::lock_guard<std::mutex> lock(f.mutex);
  const auto pixels = static_cast<FT_UInt>(std::clamp(std::lround(style.pixelHeight), 4L, 512L));
  FT_Set_Pixel_Sizes(f.face, 0, pixels);
  const int ascent = static_cast<int>(f.face->size->metrics.ascender >> 6), descent = static_cast<int>(-(f.face->size->metrics.descender >> 6));
  const auto cps = codePoints(text);
  int advance = 0;
  for (char32_t cp : cps)
    if (FT_Load_Char(f.face, cp, FT_LOAD_DEFAULT) == 0) advance += static_cast<int>(f.face->glyph->advance.x >> 6);
  Mask m;
  m.width = advance + static_cast<int>(pixels) / 2 + 2, m.height = ascent + descent + 2, m.originX = 1, m.originY = ascent + 1;
  m.coverage.assign(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height), 0.f);
  int pen = m.originX;
  for (char32_t cp : cps) {
    if (FT_Load_Char(f.face, cp, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = f.face->glyph;
    const FT_Bitmap& b = g->bitmap;
    for (unsigned row = 0; row < b.rows; ++row)
      for (unsigned col = 0; col < b.width; ++col) {
        const int x = pen + g->bitmap_left + static_cast<int>(col), y = m.originY - g->bitmap_top + static_cast<int>(row);
        if (x < 0 || y < 0 || x >= m.width || y >= m.height) continue;
        const float c = b.buffer[row * static_cast<unsigned>(std::abs(b.pitch)) + col] / 255.f;
        m.at(x, y) = std::max(m.at(x, y), c);
      }
    pen += static_cast<int>(g->advance.x >> 6);
  }
  return m;
}

/// Premultiplied "over" of an opaque colour at coverage c.
void composite(lwv::Image& image, int x, int y, const std::array<float, 3>& color, float c) {
  if (c <= 0.f || x < 0 || y < 0 || x >= static_cast<int>(image.width) || y >= static_cast<int>(image.height)) return;
  float* p = image.pixel(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
  c = std::min(c, 1.f);
  for (int k = 0; k < 3; ++k) p[k] = color[static_cast<std::size_t>(k)] * c + p[k] * (1.f - c);
  p[3] = c + p[3] * (1.f - c);
}

}  // namespace

bool haveFontFace() { return Face::instance().face != nullptr; }

TextExtent measureText(const std::string& utf8, const TextStyle& style) {
  const Mask m = rasterize(utf8, style);
  return {m.width - m.originX, m.originY, m.height - m.originY};
}

void drawTextRaster(lwv::Image& image, int x, int y, const std::string& utf8, const TextStyle& style) {
  const Mask m = rasterize(utf8, style);
  const int r = std::max(0, style.haloRadius);
  const int left = x - m.originX, top = y - m.originY;
  if (r > 0)  // the halo: the glyphs' coverage dilated by a disc
    for (int my = -r; my < m.height + r; ++my)
      for (int mx = -r; mx < m.width + r; ++mx) {
        float c = 0.f;
        for (int dy = -r; dy <= r && c < 1.f; ++dy)
          for (int dx = -r; dx <= r; ++dx)
            if (dx * dx + dy * dy <= r * r) c = std::max(c, m.get(mx + dx, my + dy));
        composite(image, left + mx, top + my, style.halo, c);
      }
  for (int my = 0; my < m.height; ++my)
    for (int mx = 0; mx < m.width; ++mx) composite(image, left + mx, top + my, style.ink, m.get(mx, my));
}

void drawLine(lwv::Image& image, double x0, double y0, double x1, double y1, const TextStyle& style, double width) {
  const double halo = std::max(0, style.haloRadius), reach = 0.5 * width + halo + 1.0;
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  const int xa = static_cast<int>(std::floor(std::min(x0, x1) - reach)), xb = static_cast<int>(std::ceil(std::max(x0, x1) + reach));
  const int ya = static_cast<int>(std::floor(std::min(y0, y1) - reach)), yb = static_cast<int>(std::ceil(std::max(y0, y1) + reach));
  auto distance = [&](int x, int y) {
    const double px = x + 0.5, py = y + 0.5;
    const double t = len2 > 0 ? std::clamp(((px - x0) * dx + (py - y0) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
  };
  for (const bool haloPass : {true, false}) {
    if (haloPass && halo <= 0) continue;
    const double radius = 0.5 * width + (haloPass ? halo : 0.0);
    for (int y = std::max(ya, 0); y <= std::min(yb, static_cast<int>(image.height) - 1); ++y)
      for (int x = std::max(xa, 0); x <= std::min(xb, static_cast<int>(image.width) - 1); ++x)
        composite(image, x, y, haloPass ? style.halo : style.ink, static_cast<float>(std::clamp(radius + 0.5 - distance(x, y), 0.0, 1.0)));
  }
}

}  // namespace lwv::kernel
