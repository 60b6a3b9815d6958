// A 5×7 bitmap font (digits, lower-case letters, a little punctuation; upper case is drawn as
// lower case) for text on images: plot labels, annotations. Opaque pixels, no anti-aliasing.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <lwv/image.hpp>

namespace lwv::kernel {

/// The glyph's 7 rows (low 5 bits, bit 4 = leftmost column), or nullptr for an unknown character.
const std::array<std::uint8_t, 7>* glyphOf(char c);

/// One opaque pixel (ignored outside the image).
void paint(lwv::Image& image, int x, int y, const std::array<float, 3>& color);

/// Text with its top-left corner at (x, y), 6 pixels per character.
void drawText(lwv::Image& image, int x, int y, const std::string& text, const std::array<float, 3>& color);

}  // namespace lwv::kernel
