#include "editing/annotations.hpp"

#include <cmath>

#include "image/bitmap_font.hpp"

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
    for (int d = -3; d <= 3; ++d) {
      paint(image, x + d, y, ink);
      paint(image, x, y + d, ink);
    }
    drawText(image, x + 5, y - 3, a.text, ink);
  }
}

}  // namespace lwv::kernel
