// Writing rendered images as PNG: premultiplied linear RGBA floats → straight sRGB 8-bit RGBA,
// alpha = accumulated opacity. Written through OutputFile (io/atomic_file.hpp): a file is replaced
// atomically, a device or FIFO written in place.
#pragma once

#include <filesystem>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <lwv/image.hpp>

namespace lwv::kernel {

void writePng(const lwv::Image& image, const std::filesystem::path& file);

/// The PNG file's bytes, for outputs written together (OutputBatch). `what` names it in errors.
std::string encodePng(const lwv::Image& image, const std::string& what);

/// The 8-bit straight sRGB RGBA bytes writePng stores.
std::vector<std::uint8_t> toSrgb8(const lwv::Image& image);
/// The same bytes written into `out`, `rowBytes` apart per row (a QImage's lines), the rows
/// shared out over `threads` threads (the caller's among them).
void toSrgb8(const lwv::Image& image, std::uint8_t* out, std::size_t rowBytes, unsigned threads);

}  // namespace lwv::kernel
