#include "ui/selection_outline.hpp"

namespace lwv::studio {

std::vector<QLineF> selectionOutline(const TraceFunction& trace, int width, int height, const std::set<lwv::BranchId>& selection,
                                     int step, const std::function<bool()>& stop) {
  if (selection.empty() || width <= 0 || height <= 0) return {};
  const int columns = (width + step - 1) / step, rows = (height + step - 1) / step;
  std::vector<lwv::PixelPoint> pixels;
  pixels.reserve(static_cast<std::size_t>(columns * rows));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      pixels.push_back({std::min(width - 1, c * step + step / 2) + 0.5, std::min(height - 1, r * step + step / 2) + 0.5});
  std::vector<char> in(pixels.size(), 0);
  for (std::size_t first = 0; first < pixels.size(); first += kOutlineChunk) {
    if (stop && stop()) return {};
    const std::size_t end = std::min(pixels.size(), first + kOutlineChunk);
    const auto traces = trace(std::vector<lwv::PixelPoint>(pixels.begin() + static_cast<std::ptrdiff_t>(first),
                                                           pixels.begin() + static_cast<std::ptrdiff_t>(end)));
    for (std::size_t i = 0; i < traces.size() && first + i < end; ++i) {
      float best = 0.f;
      lwv::BranchId dominant = 0;
      for (const auto& s : traces[i].samples)
        if (s.visibility > best) best = s.visibility, dominant = s.branch;
      in[first + i] = best > 0.f && selection.count(dominant) ? 1 : 0;
    }
  }
  auto at = [&](int c, int r) { return c >= 0 && r >= 0 && c < columns && r < rows && in[static_cast<std::size_t>(r * columns + c)]; };
  std::vector<QLineF> lines;
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c <= columns; ++c) {
      const double x = c * step, y = r * step;
      if (at(c, r) != at(c - 1, r) && r < rows) lines.emplace_back(x, y, x, y + step);  // vertical edge
      if (at(c, r) != at(c, r - 1) && c < columns) lines.emplace_back(x, y, x + step, y);  // horizontal edge
    }
  return lines;
}

std::vector<QLineF> selectionOutline(StudioDocument& document, const std::set<lwv::BranchId>& selection, int step) {
  if (!document.isOpen()) return {};
  return selectionOutline([&document](const std::vector<lwv::PixelPoint>& pixels) { return document.trace(pixels); },
                          static_cast<int>(document.view().width), static_cast<int>(document.view().height), selection, step);
}

}  // namespace lwv::studio
