// A picture of the topology under the current view: each pixel in the colour of its dominant
// branch (the branch whose samples contribute most to the pixel), with the pixel's opacity as
// alpha. For finding and documenting the regions that local transfer functions act on.
#pragma once

#include <lwv/image.hpp>

#include "render/renderer_session.hpp"

namespace lwv::kernel {

/// A distinct, stable colour per branch id (golden-ratio hues), straight RGB in [0,1].
std::array<float, 3> branchColor(lwv::BranchId branch);

/// The branch whose samples contribute most to a traced pixel; 0xFFFF where nothing shows.
std::uint16_t dominantBranch(const lwv::RayTrace& trace);

/// The dominant branch of every pixel of the renderer's current view (traced row by row).
/// `dominant`, when given, receives the branch per pixel (row-major; 0xFFFF where nothing shows).
lwv::Image branchMap(RendererSession& renderer, std::vector<std::uint16_t>* dominant = nullptr);

/// The map's legend, in its top-left corner: a swatch of each branch's colour with its id and its
/// share of the shown pixels, the `rows` branches that show most, largest first (then "+ K more").
void drawBranchMapLegend(lwv::Image& map, const std::vector<std::uint16_t>& dominant, std::size_t rows = 12);

}  // namespace lwv::kernel
