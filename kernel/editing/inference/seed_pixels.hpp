// Seed pixels for feature inference (Guo & Yuan §6.1): the pixels "like those under the stroke",
// found by a two-pass graph cut on the rendered image around the stroke. Pass one separates the
// stroke's colour model from the region's border; pass two re-estimates both models from the
// first cut and cuts again. Boykov–Kolmogorov max-flow (Boost.Graph).
#pragma once

#include <vector>

#include <lwv/image.hpp>

namespace lwv::kernel {

struct SeedOptions {
  int margin = 12;          ///< pixels around the stroke's bounding box that the cut may claim
  std::size_t maxSeeds = 256;  ///< more seeds are subsampled evenly (the stroke's own pixels kept)
};

/// The stroke rasterised to the pixels it crosses (inside the image), in order, without repeats.
std::vector<lwv::PixelPoint> strokePixels(const lwv::Image& image, const std::vector<lwv::PixelPoint>& stroke);

/// Seed pixel centres; empty when the stroke lies outside the image or on transparent pixels only.
std::vector<lwv::PixelPoint> seedPixels(const lwv::Image& image, const std::vector<lwv::PixelPoint>& stroke,
                                        const SeedOptions& options = {});

}  // namespace lwv::kernel
