// lwv SDK — small geometry helpers for gesture recognizers (header-only, pure functions).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <lwv/stroke.hpp>

namespace lwv::geometry {

struct Point {
  double x = 0, y = 0;
};

inline double distance(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// Total length of a polyline.
inline double length(const std::vector<Point>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += distance(p[i - 1], p[i]);
  return l;
}

/// The stroke resampled to `n` points evenly spaced along its length (n ≥ 2; a stroke of zero
/// length gives n copies of its first point).
inline std::vector<Point> resample(const Stroke& s, std::size_t n) {
  std::vector<Point> in;
  for (const auto& q : s.points) in.push_back({q.x, q.y});
  std::vector<Point> out;
  if (in.empty() || n < 2) return out;
  const double total = length(in), step = total / static_cast<double>(n - 1);
  out.push_back(in.front());
  double carried = 0;
  for (std::size_t i = 1; i < in.size() && out.size() < n; ++i) {
    Point a = in[i - 1];
    double d = distance(a, in[i]);
    while (d > 0 && carried + d >= step && out.size() < n) {
      const double t = (step - carried) / d;
      a = {a.x + t * (in[i].x - a.x), a.y + t * (in[i].y - a.y)};
      out.push_back(a);
      d = distance(a, in[i]);
      carried = 0;
    }
    carried += d;
  }
  while (out.size() < n) out.push_back(in.back());
  return out;
}

/// Whether segments ab and cd cross (proper intersection).
inline bool segmentsCross(const Point& a, const Point& b, const Point& c, const Point& d) {
  auto side = [](const Point& p, const Point& q, const Point& r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
  const double d1 = side(a, b, c), d2 = side(a, b, d), d3 = side(c, d, a), d4 = side(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/// Largest distance of the points [from, to] from the chord between the ends, over the chord's length.
inline double bend(const std::vector<Point>& p, std::size_t from, std::size_t to) {
  const Point a = p[from], b = p[to];
  const double chord = distance(a, b);
  if (!(chord > 0)) return 1e9;
  double worst = 0;
  for (std::size_t i = from; i <= to; ++i)
    worst = std::max(worst, std::abs((p[i].x - a.x) * (b.y - a.y) - (p[i].y - a.y) * (b.x - a.x)) / chord);
  return worst / chord;
}

}  // namespace lwv::geometry
