#include "editing/sketch/straighten.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <lwv/stroke_geometry.hpp>

namespace lwv::kernel {

namespace {

using lwv::geometry::Point;

// Where segments ab and cd cross (they are known to cross properly).
Point crossing(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double den = (b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x);
  const double t = ((c.x - a.x) * (d.y - c.y) - (c.y - a.y) * (d.x - c.x)) / den;
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

// Walks the polyline and, whenever the next segment crosses the path kept so far, drops the loop
// that the crossing closes: the path jumps from the earlier segment to the crossing point.
std::vector<Point> withoutLoops(const std::vector<Point>& p) {
  std::vector<Point> kept;
  for (const Point& next : p) {
    if (kept.size() >= 3) {
      const Point last = kept.back();
      for (std::size_t i = 0; i + 2 < kept.size(); ++i) {
        if (!lwv::geometry::segmentsCross(kept[i], kept[i + 1], last, next)) continue;
        const Point at = crossing(kept[i], kept[i + 1], last, next);
        kept.resize(i + 1);
        kept.push_back(at);
        break;
      }
    }
    kept.push_back(next);
  }
  return kept;
}

std::vector<Point> movingAverage(const std::vector<Point>& p, std::size_t halfWindow) {
  if (halfWindow == 0 || p.size() < 3) return p;
  std::vector<Point> out(p.size());
  out.front() = p.front();
  out.back() = p.back();
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const std::size_t h = std::min({halfWindow, i, p.size() - 1 - i});  // narrower near the ends, which stay put
    Point sum;
    for (std::size_t k = i - h; k <= i + h; ++k) sum.x += p[k].x, sum.y += p[k].y;
    out[i] = {sum.x / static_cast<double>(2 * h + 1), sum.y / static_cast<double>(2 * h + 1)};
  }
  return out;
}

// Twice the signed area of a closed polygon (shoelace).
double twiceArea(const std::vector<Point>& polygon) {
  double sum = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % polygon.size()];
    sum += a.x * b.y - b.x * a.y;
  }
  return sum;
}

}  // namespace

std::vector<Point> largestLoop(const lwv::Stroke& stroke, std::size_t samples) {
  if (stroke.points.size() < 4) return {};
  const auto p = lwv::geometry::resample(stroke, std::max<std::size_t>(samples, 16));
  std::vector<Point> best;
  double bestArea = 0;
  const auto consider = [&](std::vector<Point> loop) {
    const double area = std::abs(twiceArea(loop));
    if (area > bestArea) bestArea = area, best = std::move(loop);
  };
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    for (std::size_t j = i + 2; j + 1 < p.size(); ++j) {
      if (!lwv::geometry::segmentsCross(p[i], p[i + 1], p[j], p[j + 1])) continue;
      std::vector<Point> loop{crossing(p[i], p[i + 1], p[j], p[j + 1])};
      loop.insert(loop.end(), p.begin() + static_cast<std::ptrdiff_t>(i) + 1, p.begin() + static_cast<std::ptrdiff_t>(j) + 1);
      consider(std::move(loop));
    }
  if (!best.empty()) return best;
  // A loop that closes by touching rather than crossing (the recognizer's resampling saw a crossing
  // that this one misses, or the hand met its path exactly): two points a tenth of the stroke
  // apart along it and within a step and a half of each other.
  const double spacing = lwv::geometry::length(p) / static_cast<double>(p.size() - 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + p.size() / 10; j < p.size(); ++j)
      if (lwv::geometry::distance(p[i], p[j]) <= 1.5 * spacing)
        consider({p.begin() + static_cast<std::ptrdiff_t>(i), p.begin() + static_cast<std::ptrdiff_t>(j) + 1});
  return best;
}

lwv::Stroke straightenStroke(const lwv::Stroke& stroke, std::size_t samples, double smoothing) {
  if (stroke.points.size() < 2 || samples < 2) return stroke;
  const auto even = lwv::geometry::resample(stroke, std::max<std::size_t>(samples, 16) * 2);
  if (!(lwv::geometry::length(even) > 0)) return stroke;
  lwv::Stroke loopFree;
  for (const Point& q : withoutLoops(even)) loopFree.points.push_back({q.x, q.y, 0, 1});
  const auto path = lwv::geometry::resample(loopFree, samples);
  const auto halfWindow = static_cast<std::size_t>(smoothing * static_cast<double>(samples) / 2.0);
  lwv::Stroke out;
  const double t0 = stroke.points.front().time, t1 = stroke.points.back().time;
  const auto smooth = movingAverage(path, halfWindow);
  for (std::size_t i = 0; i < smooth.size(); ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(smooth.size() - 1);
    out.points.push_back({smooth[i].x, smooth[i].y, t0 + f * (t1 - t0), 1});
  }
  return out;
}

}  // namespace lwv::kernel
