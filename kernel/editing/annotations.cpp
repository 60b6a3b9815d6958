#include "editing/annotations.hpp"

#include <cmath>

#include <algorithm>

#include "core/image/bitmap_font.hpp"
#include "core/image/text_raster.hpp"

namespace lwv::kernel {

std::optional<lwv::Vec3> anchorUnder(const std::vector<lwv::RayTrace>& traces) {
  std::optional<lwv::Vec3> best;
  float visibility = 0.f;
  for (const auto& t : traces)
    for (const auto& s : t.samples)
      if (s.visibility > visibility) {
        visibility = s.visibility;
        best = lwv::Vec3{s.position[0], s.position[1], s.position[2]};
      }
  return best;
}

void drawAnnotations(lwv::Image& image, const std::vector<Annotation>& annotations, const lwv::Camera& camera,
                     const lwv::Viewport& viewport, const std::array<double, 3>& spacing) {
  const std::array<float, 3>& ink = kAnnotationInk;
  for (const auto& a : annotations) {
    const lwv::Vec3 world{a.position[0] * spacing[0], a.position[1] * spacing[1], a.position[2] * spacing[2]};
    double px = 0, py = 0;
    if (!lwv::projectToPixel(camera, viewport, world, px, py)) continue;
    const int x = static_cast<int>(std::floor(px)), y = static_cast<int>(std::floor(py));
    // The label: 2 % of the image's height (at least 12 px), up and to the right of the anchor
    // (to the left where it would leave the image), on a halo, joined to the anchor by a leader.
    TextStyle style;
    style.ink = ink;
    style.pixelHeight = std::max(12.0, 0.02 * image.height);
    const int gap = static_cast<int>(std::lround(1.5 * style.pixelHeight));
    const TextExtent extent = measureText(a.text, style);
    const bool left = x + gap + extent.width >= static_cast<int>(image.width);
    const int labelX = left ? x - gap - extent.width : x + gap, baseline = std::max(extent.ascent + 2, y - gap);
    drawLine(image, x, y, left ? labelX + extent.width : labelX, baseline + extent.descent, style);
    drawTextRaster(image, labelX, baseline, a.text, style);
    for (int d = -3; d <= 3; ++d) {  // the anchor's cross, over the leader
      paint(image, x + d, y, ink);
      paint(image, x, y + d, ink);
    }
  }
}

}  // namespace lwv::kernel
