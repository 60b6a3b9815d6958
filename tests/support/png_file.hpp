// Reads a PNG back as 8-bit RGBA (libpng's simplified API), so that end-to-end tests can check
// what lwv drew, not only that it wrote a file.
#pragma once

#include <png.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace lwv::test {

struct Png {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< straight (not premultiplied) alpha, colours sRGB-encoded
  const std::uint8_t* at(std::uint32_t x, std::uint32_t y) const { return &rgba[4 * (static_cast<std::size_t>(y) * width + x)]; }
  bool empty() const { return rgba.empty(); }
};

/// An empty Png when the file is not a readable PNG.
inline Png readPng(const std::filesystem::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Png out;
  if (!png_image_begin_read_from_file(&image, file.c_str())) return out;
  image.format = PNG_FORMAT_RGBA;
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    png_image_free(&image);
    return {};
  }
  out.width = image.width, out.height = image.height;
  return out;
}

}  // namespace lwv::test
