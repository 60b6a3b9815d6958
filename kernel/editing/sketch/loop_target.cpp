#include "editing/sketch/loop_target.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "render/branch_map.hpp"

namespace lwv::kernel {

namespace {

using lwv::geometry::Point;

// Even–odd rule: a loop drawn by hand may cross itself once more; its inside is still where the
// hand went around.
bool inside(const std::vector<Point>& polygon, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point &a = polygon[i], &b = polygon[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

// Rays traced on a grid of `step` pixels: the dominant branch's count of each, and how many show.
struct Footprint {
  std::map<lwv::BranchId, double> pixels;  // in pixels (count × step²)
  double shown = 0;
};

template <typename Keep>
Footprint footprintOn(RendererSession& renderer, double x0, double y0, double x1, double y1, double step, Keep&& keep) {
  std::vector<lwv::PixelPoint> points;
  for (double y = y0 + step / 2; y < y1; y += step)
    for (double x = x0 + step / 2; x < x1; x += step)
      if (keep(x, y)) points.push_back({x, y});
  Footprint f;
  for (const auto& trace : renderer.trace(points)) {
    const std::uint16_t b = dominantBranch(trace);
    if (b == 0xFFFF) continue;
    f.pixels[b] += step * step;
    f.shown += step * step;
  }
  return f;
}

// A grid step that keeps a pass to about `budget` rays over an area.
double stepFor(double area, double budget) { return std::max(1.0, std::sqrt(area / budget)); }

}  // namespace

std::optional<LoopTarget> branchMarkedByLoop(RendererSession& renderer, const std::vector<Point>& loop,
                                             const std::set<lwv::BranchId>& excluded) {
  if (loop.size() < 3) return std::nullopt;
  const lwv::Viewport vp = renderer.viewport();
  double x0 = vp.width, y0 = vp.height, x1 = 0, y1 = 0;
  for (const Point& p : loop) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  x0 = std::max(0.0, x0), y0 = std::max(0.0, y0), x1 = std::min<double>(vp.width, x1), y1 = std::min<double>(vp.height, y1);
  if (!(x1 > x0 && y1 > y0)) return std::nullopt;
  Footprint in = footprintOn(renderer, x0, y0, x1, y1, stepFor((x1 - x0) * (y1 - y0), 4096),
                             [&](double x, double y) { return inside(loop, x, y); });
  // What the loop shows that it could mark: a locked branch filling the loop must not push the
  // others under the speck floor (the shaft would decide again).
  for (lwv::BranchId b : excluded)
    if (const auto it = in.pixels.find(b); it != in.pixels.end()) in.shown -= it->second, in.pixels.erase(it);
  if (in.pixels.empty()) return std::nullopt;
  const double viewArea = static_cast<double>(vp.width) * vp.height;
  const Footprint view = footprintOn(renderer, 0, 0, vp.width, vp.height, stepFor(viewArea, 16384), [](double, double) { return true; });
  // The score: how much of what the loop shows the branch fills, times how much of the branch
  // lies in the loop. A small vessel circled whole (all of it inside) beats the tree the loop
  // overlaps (a sliver of it); a loop around a whole volume marks the volume, not a lobe in it.
  std::optional<LoopTarget> best;
  double bestScore = 0, bestFootprint = 0;
  for (const auto& [branch, pixels] : in.pixels) {
    // A speck the loop grazes (a tenth of what shows inside) is not what it marks.
    if (pixels < 0.1 * in.shown) continue;
    const auto total = view.pixels.find(branch);
    const double footprint = std::max(pixels, total == view.pixels.end() ? 0.0 : total->second);
    const double enclosed = std::min(1.0, pixels / footprint), score = pixels * enclosed;
    if (!best || score > bestScore) {
      best = LoopTarget{branch, enclosed, {}};
      bestScore = score, bestFootprint = footprint;
    }
  }
  if (best) {
    for (const auto& [branch, pixels] : view.pixels) best->viewShares[branch] = view.shown > 0 ? pixels / view.shown : 0.0;
    best->viewShares[best->branch] = view.shown > 0 ? bestFootprint / view.shown : 1.0;
  }
  return best;
}

}  // namespace lwv::kernel
