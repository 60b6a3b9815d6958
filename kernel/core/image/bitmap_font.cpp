#include "core/image/bitmap_font.hpp"

#include <cctype>
#include <map>

namespace lwv::kernel {

namespace {

// 5×7 glyphs, one byte per row (low 5 bits, bit 4 = leftmost column).
const std::map<char, std::array<std::uint8_t, 7>>& glyphs() {
  static const std::map<char, std::array<std::uint8_t, 7>> glyphs{
      {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},   {'2', {14, 17, 1, 2, 4, 8, 31}},
      {'3', {30, 1, 1, 14, 1, 1, 30}},     {'4', {2, 6, 10, 18, 31, 2, 2}},  {'5', {31, 16, 30, 1, 1, 17, 14}},
      {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},    {'8', {14, 17, 17, 14, 17, 17, 14}},
      {'9', {14, 17, 17, 15, 1, 2, 12}},   {'.', {0, 0, 0, 0, 0, 12, 12}},   {'-', {0, 0, 0, 31, 0, 0, 0}},
      {'e', {0, 0, 14, 17, 31, 16, 14}},   {'(', {2, 4, 8, 8, 8, 4, 2}},     {')', {8, 4, 2, 2, 2, 4, 8}},
      {'/', {1, 1, 2, 4, 8, 16, 16}},      {':', {0, 12, 12, 0, 12, 12, 0}}, {',', {0, 0, 0, 0, 12, 4, 8}},
      {'=', {0, 0, 31, 0, 31, 0, 0}},      {'x', {0, 0, 17, 10, 4, 10, 17}}, {'_', {0, 0, 0, 0, 0, 0, 31}},
      {'a', {0, 0, 14, 1, 15, 17, 15}},    {'b', {16, 16, 30, 17, 17, 17, 30}}, {'c', {0, 0, 14, 16, 16, 17, 14}},
      {'d', {1, 1, 15, 17, 17, 17, 15}},   {'f', {6, 9, 8, 28, 8, 8, 8}},    {'g', {0, 15, 17, 15, 1, 17, 14}},
      {'h', {16, 16, 22, 25, 17, 17, 17}}, {'i', {4, 0, 12, 4, 4, 4, 14}},   {'k', {16, 16, 18, 20, 24, 20, 18}},
      {'l', {12, 4, 4, 4, 4, 4, 14}},      {'m', {0, 0, 26, 21, 21, 17, 17}}, {'n', {0, 0, 22, 25, 17, 17, 17}},
      {'o', {0, 0, 14, 17, 17, 17, 14}},   {'p', {0, 0, 30, 17, 30, 16, 16}}, {'q', {0, 0, 15, 17, 15, 1, 1}},
      {'r', {0, 0, 22, 25, 16, 16, 16}},   {'s', {0, 0, 15, 16, 14, 1, 30}}, {'t', {8, 8, 28, 8, 8, 9, 6}},
      {'u', {0, 0, 17, 17, 17, 19, 13}},   {'v', {0, 0, 17, 17, 17, 10, 4}}, {'w', {0, 0, 17, 17, 21, 21, 10}},
      {'y', {0, 0, 17, 17, 15, 1, 14}},    {'z', {0, 0, 31, 2, 4, 8, 31}},   {'j', {2, 0, 6, 2, 2, 18, 12}}, {' ', {0, 0, 0, 0, 0, 0, 0}}};
  return glyphs;
}

}  // namespace

const std::array<std::uint8_t, 7>* glyphOf(char c) {
  const auto it = glyphs().find(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  return it == glyphs().end() ? nullptr : &it->second;
}

void drawText(lwv::Image& image, int x, int y, const std::string& text, const std::array<float, 3>& color) {
  for (char ch : text) {
    if (const auto* g = glyphOf(ch))
      for (int row = 0; row < 7; ++row)
        for (int col = 0; col < 5; ++col)
          if ((*g)[row] & (16 >> col)) paint(image, x + col, y + row, color);
    x += 6;
  }
}

void paint(lwv::Image& image, int x, int y, const std::array<float, 3>& color) {
  if (x < 0 || y < 0 || x >= static_cast<int>(image.width) || y >= static_cast<int>(image.height)) return;
  float* p = image.pixel(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
  p[0] = color[0], p[1] = color[1], p[2] = color[2], p[3] = 1.f;  // opaque, premultiplied = straight
}

}  // namespace lwv::kernel
