// Text on images through FreeType (annotations, the branch map's legend): any UTF-8 text, anti-
// aliased, at a pixel height of the caller's choice, with a halo that reads on any background.
// The face is DejaVu Sans (Debian's fonts-dejavu-core), or the file $LWV_FONT names; where neither
// can be opened, the 5×7 bitmap font stands in (scaled), so that text is never lost.
#pragma once

#include <array>
#include <string>

#include <lwv/image.hpp>

namespace lwv::kernel {

struct TextStyle {
  double pixelHeight = 14;                         ///< the font's em height in pixels
  std::array<float, 3> ink{0.85f, 0.05f, 0.05f};   ///< linear RGB
  std::array<float, 3> halo{1.f, 1.f, 1.f};        ///< drawn around the glyphs first
  int haloRadius = 2;                              ///< pixels; 0 for none
};

/// The text's advance width and its height above the baseline, in pixels.
struct TextExtent {
  int width = 0, ascent = 0, descent = 0;
};
TextExtent measureText(const std::string& utf8, const TextStyle& style);

/// Draws `utf8` with the left end of its baseline at (x, y), composited over the image's
/// premultiplied RGBA (opaque where the glyphs are).
void drawTextRaster(lwv::Image& image, int x, int y, const std::string& utf8, const TextStyle& style);

/// A line from (x0, y0) to (x1, y1), `width` pixels wide, with the style's halo around it.
void drawLine(lwv::Image& image, double x0, double y0, double x1, double y1, const TextStyle& style, double width = 1.5);

/// Whether a FreeType face could be opened (false: the bitmap font stands in).
bool haveFontFace();

}  // namespace lwv::kernel
