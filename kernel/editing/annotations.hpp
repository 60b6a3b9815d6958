// Annotations (Guo & Yuan §4.3): a text anchored at the 3-D position under a stroke — the
// position of the stroke's most visible sample — and drawn at that point in every view.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <lwv/camera.hpp>
#include <lwv/image.hpp>

namespace lwv::kernel {

struct Annotation {
  lwv::Vec3 position;  ///< index space (voxel units)
  std::string text;
  friend bool operator==(const Annotation&, const Annotation&) = default;
};

/// The index-space position of the sample with the largest visibility on the rays; nullopt when
/// nothing on them is visible.
std::optional<lwv::Vec3> anchorUnder(const std::vector<lwv::RayTrace>& traces);

/// The colour annotations are drawn in (linear RGB): a strong red, readable on bone and on white.
inline constexpr std::array<float, 3> kAnnotationInk{0.85f, 0.05f, 0.05f};

/// Draws each annotation where its position appears in the view (annotations behind a perspective
/// camera are skipped): a small cross at the anchor and its text (any UTF-8, FreeType, 2 % of the
/// image's height and at least 12 px, on a white halo) up and to its right, with a leader line.
void drawAnnotations(lwv::Image& image, const std::vector<Annotation>& annotations, const lwv::Camera& camera,
                     const lwv::Viewport& viewport, const std::array<double, 3>& spacing);

}  // namespace lwv::kernel
