#include "core/image/png_writer.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>

#include <lwv/parallel.hpp>

#include "core/common/input_error.hpp"
#include "core/image/srgb_encoding.hpp"
#include "core/io/atomic_file.hpp"

namespace lwv::kernel {

void toSrgb8(const lwv::Image& image, std::uint8_t* out, std::size_t rowBytes, unsigned threads) {
  // Rows in slabs: a 700×730 frame is 1.5 M channels, 3–5 ms on one core of the machines measured.
  lwv::forEachSlab(image.height, std::max(1u, threads), [&](unsigned, std::uint64_t y0, std::uint64_t y1) {
    for (std::uint64_t y = y0; y < y1; ++y) encodeSrgbPixels(image.rgba.data() + y * image.width * 4, image.width, out + y * rowBytes);
  });
}

std::vector<std::uint8_t> toSrgb8(const lwv::Image& image) {
  std::vector<std::uint8_t> out(image.rgba.size());
  toSrgb8(image, out.data(), std::size_t{image.width} * 4, 1);
  return out;
}

std::string encodePng(const lwv::Image& image, const std::string& what) {
  if (image.width == 0 || image.height == 0) throw InputError(what, "empty image");
  const std::vector<std::uint8_t> bytes = toSrgb8(image);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = image.width;
  png.height = image.height;
  png.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;  // first call: the size the encoding needs
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, bytes.data(), 0, nullptr))
    throw InputError(what, std::string("cannot encode PNG: ") + png.message);
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&png, out.data(), &size, 0, bytes.data(), 0, nullptr))
    throw InputError(what, std::string("cannot encode PNG: ") + png.message);
  out.resize(size);
  return out;
}

void writePng(const lwv::Image& image, const std::filesystem::path& file) {
  writeOutputFile(file, encodePng(image, file.string()));
}

}  // namespace lwv::kernel
