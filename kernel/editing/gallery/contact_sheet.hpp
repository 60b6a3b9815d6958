// A contact sheet of a gallery: the thumbnails in a grid over black, each numbered, with a caption
// of what it shows, so that a gallery can be judged (and documented) at a glance.
#pragma once

#include <string>
#include <vector>

#include <lwv/image.hpp>

namespace lwv::kernel {

/// The images (all of one size) in rows of `columns`, opaque over black, 4 pixels apart, each with
/// its caption drawn at its top-left corner; an empty list gives an empty image.
lwv::Image contactSheet(const std::vector<lwv::Image>& images, const std::vector<std::string>& captions, std::uint32_t columns = 3);

}  // namespace lwv::kernel
