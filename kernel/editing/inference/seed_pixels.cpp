#include "editing/inference/seed_pixels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

// Boost.Graph 1.74's edge iterators trip GCC 12's -Wmaybe-uninitialized (a known false positive
// in boost/graph/detail/adj_list_edge_iterator.hpp), reported where the max-flow is instantiated.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

namespace lwv::kernel {

namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_index_t, long,
                    boost::property<boost::vertex_color_t, boost::default_color_type,
                                    boost::property<boost::vertex_distance_t, long,
                                                    boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>>,
    boost::property<boost::edge_capacity_t, double,
                    boost::property<boost::edge_residual_capacity_t, double,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

using Colour = std::array<double, 4>;

double distance2(const Colour& a, const Colour& b) {
  double d = 0;
  for (int k = 0; k < 4; ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
  return d;
}

struct Region {
  int x0, y0, x1, y1;  // inclusive
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
  int index(int x, int y) const { return (y - y0) * width() + (x - x0); }
};

class Cut {
 public:
  Cut(const lwv::Image& image, const Region& r) : image_(image), r_(r), n_(r.width() * r.height()) {}

  // One pass: foreground/background colour means → labels (true = foreground).
  std::vector<bool> run(const std::vector<bool>& hardForeground, const Colour& fg, const Colour& bg) const {
    Graph g(static_cast<std::size_t>(n_ + 2));
    const long source = n_, sink = n_ + 1;
    auto capacity = boost::get(boost::edge_capacity, g);
    auto reverse = boost::get(boost::edge_reverse, g);
    auto addEdge = [&](long a, long b, double c, double cr) {
      const auto e = boost::add_edge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), g).first;
      const auto er = boost::add_edge(static_cast<std::size_t>(b), static_cast<std::size_t>(a), g).first;
      capacity[e] = c;
      capacity[er] = cr;
      reverse[e] = er;
      reverse[er] = e;
    };
    const double hard = 1e9;
    const double sigma2 = std::max(edgeVariance(), 1e-6);
    for (int y = r_.y0; y <= r_.y1; ++y)
      for (int x = r_.x0; x <= r_.x1; ++x) {
        const long i = r_.index(x, y);
        const Colour c = colour(x, y);
        const bool border = x == r_.x0 || y == r_.y0 || x == r_.x1 || y == r_.y1;
        const bool transparent = c[3] < 0.01;
        double toSource, toSink;
        if (hardForeground[static_cast<std::size_t>(i)] && !transparent) {
          toSource = hard, toSink = 0;
        } else if (border || transparent) {
          toSource = 0, toSink = hard;
        } else {
          const double dF = distance2(c, fg), dB = distance2(c, bg), sum = dF + dB + 1e-9;
          toSource = 4.0 * dB / sum;
          toSink = 4.0 * dF / sum;
        }
        addEdge(source, i, toSource, 0);
        addEdge(i, sink, toSink, 0);
        if (x < r_.x1) {
          const double w = std::exp(-distance2(c, colour(x + 1, y)) / (2 * sigma2));
          addEdge(i, r_.index(x + 1, y), w, w);
        }
        if (y < r_.y1) {
          const double w = std::exp(-distance2(c, colour(x, y + 1)) / (2 * sigma2));
          addEdge(i, r_.index(x, y + 1), w, w);
        }
      }
    boost::boykov_kolmogorov_max_flow(g, static_cast<std::size_t>(source), static_cast<std::size_t>(sink));
    auto colours = boost::get(boost::vertex_color, g);
    std::vector<bool> foreground(static_cast<std::size_t>(n_));
    const auto sourceColour = boost::get(colours, static_cast<std::size_t>(source));
    for (long i = 0; i < n_; ++i) foreground[static_cast<std::size_t>(i)] = boost::get(colours, static_cast<std::size_t>(i)) == sourceColour;
    return foreground;
  }

  Colour colour(int x, int y) const {
    const float* p = image_.pixel(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
    return {p[0], p[1], p[2], p[3]};
  }

  Colour mean(const std::vector<bool>& mask, bool value) const {
    Colour m{0, 0, 0, 0};
    double n = 0;
    for (int y = r_.y0; y <= r_.y1; ++y)
      for (int x = r_.x0; x <= r_.x1; ++x)
        if (mask[static_cast<std::size_t>(r_.index(x, y))] == value) {
          const Colour c = colour(x, y);
          for (int k = 0; k < 4; ++k) m[k] += c[k];
          ++n;
        }
    if (n > 0)
      for (auto& v : m) v /= n;
    return m;
  }

  Colour borderMean() const {
    std::vector<bool> border(static_cast<std::size_t>(n_), false);
    for (int y = r_.y0; y <= r_.y1; ++y)
      for (int x = r_.x0; x <= r_.x1; ++x)
        border[static_cast<std::size_t>(r_.index(x, y))] = x == r_.x0 || y == r_.y0 || x == r_.x1 || y == r_.y1;
    return mean(border, true);
  }

 private:
  double edgeVariance() const {
    double sum = 0;
    long count = 0;
    for (int y = r_.y0; y <= r_.y1; ++y)
      for (int x = r_.x0; x < r_.x1; ++x, ++count) sum += distance2(colour(x, y), colour(x + 1, y));
    return count ? sum / static_cast<double>(count) : 0.0;
  }

  const lwv::Image& image_;
  Region r_;
  long n_;
};

}  // namespace

std::vector<lwv::PixelPoint> strokePixels(const lwv::Image& image, const std::vector<lwv::PixelPoint>& stroke) {
  std::vector<lwv::PixelPoint> out;
  auto add = [&](double x, double y) {
    if (!(x >= 0 && y >= 0 && x < image.width && y < image.height)) return;
    const lwv::PixelPoint p{std::floor(x) + 0.5, std::floor(y) + 0.5};
    if (out.empty() || out.back().x != p.x || out.back().y != p.y) out.push_back(p);
  };
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    if (i == 0) {
      add(stroke[0].x, stroke[0].y);
      continue;
    }
    const auto& a = stroke[i - 1];
    const auto& b = stroke[i];
    const int steps = static_cast<int>(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)))) + 1;
    for (int s = 1; s <= steps && steps < 100000; ++s)
      add(a.x + (b.x - a.x) * s / steps, a.y + (b.y - a.y) * s / steps);
  }
  return out;
}

std::vector<lwv::PixelPoint> seedPixels(const lwv::Image& image, const std::vector<lwv::PixelPoint>& stroke,
                                        const SeedOptions& options) {
  const auto line = strokePixels(image, stroke);
  if (line.empty()) return {};
  Region r{static_cast<int>(image.width), static_cast<int>(image.height), -1, -1};
  for (const auto& p : line) {
    r.x0 = std::min(r.x0, static_cast<int>(p.x)), r.y0 = std::min(r.y0, static_cast<int>(p.y));
    r.x1 = std::max(r.x1, static_cast<int>(p.x)), r.y1 = std::max(r.y1, static_cast<int>(p.y));
  }
  r.x0 = std::max(0, r.x0 - options.margin), r.y0 = std::max(0, r.y0 - options.margin);
  r.x1 = std::min(static_cast<int>(image.width) - 1, r.x1 + options.margin);
  r.y1 = std::min(static_cast<int>(image.height) - 1, r.y1 + options.margin);
  const Cut cut(image, r);
  std::vector<bool> hard(static_cast<std::size_t>(r.width() * r.height()), false);
  for (const auto& p : line) hard[static_cast<std::size_t>(r.index(static_cast<int>(p.x), static_cast<int>(p.y)))] = true;
  // Pass 1: the stroke's colours against the region's border; pass 2: models from pass 1's cut.
  auto foreground = cut.run(hard, cut.mean(hard, true), cut.borderMean());
  foreground = cut.run(hard, cut.mean(foreground, true), cut.mean(foreground, false));

  std::vector<lwv::PixelPoint> seeds;
  for (int y = r.y0; y <= r.y1; ++y)
    for (int x = r.x0; x <= r.x1; ++x)
      if (foreground[static_cast<std::size_t>(r.index(x, y))] && cut.colour(x, y)[3] >= 0.01) seeds.push_back({x + 0.5, y + 0.5});
  if (seeds.size() > options.maxSeeds) {
    std::vector<lwv::PixelPoint> kept;
    for (const auto& p : line)
      if (cut.colour(static_cast<int>(p.x), static_cast<int>(p.y))[3] >= 0.01 && kept.size() < options.maxSeeds / 2) kept.push_back(p);
    const double stride = static_cast<double>(seeds.size()) / static_cast<double>(options.maxSeeds - kept.size());
    for (double i = 0; i < static_cast<double>(seeds.size()) && kept.size() < options.maxSeeds; i += stride)
      kept.push_back(seeds[static_cast<std::size_t>(i)]);
    seeds = std::move(kept);
  }
  return seeds;
}

}  // namespace lwv::kernel
