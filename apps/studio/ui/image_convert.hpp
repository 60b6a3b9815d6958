// The renderer's image (premultiplied linear RGBA floats) as a QImage of straight sRGB RGBA bytes,
// the same bytes `lwv render` writes to PNG, converted in place in the QImage's lines on up to
// four threads: every frame a view shows passes here (3–5 ms on one core for 700×730).
#pragma once

#include <QImage>

#include <algorithm>

#include <lwv/image.hpp>
#include <lwv/parallel.hpp>

#include "core/image/png_writer.hpp"

namespace lwv::studio {

inline QImage toQImage(const lwv::Image& image) {
  QImage q(static_cast<int>(image.width), static_cast<int>(image.height), QImage::Format_RGBA8888);
  if (q.isNull() || image.width == 0 || image.height == 0) return q;
  constexpr unsigned kMostThreads = 4;  // (beyond, starting the threads costs what they save)
  kernel::toSrgb8(image, q.bits(), static_cast<std::size_t>(q.bytesPerLine()), std::min(kMostThreads, lwv::coreCount()));
  return q;
}

}  // namespace lwv::studio
