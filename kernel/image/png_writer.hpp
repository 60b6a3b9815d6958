// Writing rendered images as PNG: premultiplied linear RGBA floats → straight sRGB 8-bit RGBA,
// alpha = accumulated opacity. Atomic (temp + rename).
#pragma once

#include <filesystem>

#include <lwv/image.hpp>

namespace lwv::kernel {

void writePng(const lwv::Image& image, const std::filesystem::path& file);

/// The 8-bit straight sRGB RGBA bytes writePng stores.
std::vector<std::uint8_t> toSrgb8(const lwv::Image& image);

}  // namespace lwv::kernel
