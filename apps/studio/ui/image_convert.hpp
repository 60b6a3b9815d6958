// The renderer's image (premultiplied linear RGBA floats) as a QImage of straight sRGB RGBA bytes,
// the same bytes `lwv render` writes to PNG.
#pragma once

#include <QImage>

#include <algorithm>

#include <lwv/image.hpp>

#include "core/image/png_writer.hpp"

namespace lwv::studio {

inline QImage toQImage(const lwv::Image& image) {
  const std::vector<std::uint8_t> bytes = kernel::toSrgb8(image);
  QImage q(static_cast<int>(image.width), static_cast<int>(image.height), QImage::Format_RGBA8888);
  for (int y = 0; y < q.height(); ++y)
    std::copy_n(bytes.data() + static_cast<std::size_t>(y) * image.width * 4, image.width * 4, q.scanLine(y));
  return q;
}

}  // namespace lwv::studio
