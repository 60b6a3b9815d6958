#include "editing/stroke_context.hpp"

#include <algorithm>
#include <cmath>

#include "editing/color_lab.hpp"
#include "editing/inference/feature_inference.hpp"
#include "editing/inference/relative_visibility.hpp"
#include "editing/inference/seed_pixels.hpp"

namespace lwv::kernel {

std::vector<lwv::PixelPoint> smoothStroke(const std::vector<lwv::PixelPoint>& points) {
  // A centred moving average over 5 points (fewer at the ends): hand jitter off, shape kept.
  constexpr long kHalf = 2;
  std::vector<lwv::PixelPoint> out(points.size());
  const long n = static_cast<long>(points.size());
  for (long i = 0; i < n; ++i) {
    const long a = std::max(0L, i - kHalf), b = std::min(n - 1, i + kHalf);
    double x = 0, y = 0;
    for (long k = a; k <= b; ++k) x += points[static_cast<std::size_t>(k)].x, y += points[static_cast<std::size_t>(k)].y;
    out[static_cast<std::size_t>(i)] = {x / static_cast<double>(b - a + 1), y / static_cast<double>(b - a + 1)};
  }
  return out;
}

bool farEnough(const lwv::PixelPoint& last, const lwv::PixelPoint& next, double spacing) {
  return std::hypot(next.x - last.x, next.y - last.y) >= spacing;
}

std::vector<lwv::PixelPoint> resampleStroke(const std::vector<lwv::PixelPoint>& points, double spacing) {
  std::vector<lwv::PixelPoint> out;
  for (const auto& p : points)
    if (out.empty() || farEnough(out.back(), p, spacing)) out.push_back(p);
  if (points.size() > 1 && !(out.back().x == points.back().x && out.back().y == points.back().y))
    out.push_back(points.back());  // the stroke ends where the user lifted the pen
  return out;
}

StrokeContext::StrokeContext(EditDocument& document, const lwv::BranchList& branches, RendererSession& renderer,
                             lwv::Image image, InferenceMode mode, SeedOptions seeds)
    : document_(document), branches_(branches), renderer_(renderer), image_(std::move(image)), mode_(mode), seeds_(seeds) {}

const std::vector<double>& StrokeContext::globalHistogram() {
  if (global_.empty()) {
    // The whole view's visibility distribution from a grid of rays (every 4th pixel each way).
    std::vector<lwv::PixelPoint> grid;
    for (std::uint32_t y = 2; y < image_.height; y += 4)
      for (std::uint32_t x = 2; x < image_.width; x += 4) grid.push_back({x + 0.5, y + 0.5});
    global_ = visibilityHistogram(renderer_.trace(grid), document_.table().bins());
  }
  return global_;
}

lwv::Inference StrokeContext::infer(const lwv::Stroke& stroke, lwv::Scope scope) {
  std::vector<lwv::PixelPoint> points;
  for (const auto& p : stroke.points)
    if (std::isfinite(p.x) && std::isfinite(p.y)) points.push_back({p.x, p.y});
  const auto seeds = seedPixels(image_, smoothStroke(points), seeds_);
  if (seeds.empty()) return {};
  const auto traces = renderer_.trace(seeds);
  lwv::Inference inference = inferFeatures(traces, {document_.sets().locks, document_.sets().groups}, scope, document_.table().rows());
  if (mode_ == InferenceMode::RelativeVisibility && !inference.empty())
    inference.binWeights = relativeVisibility(visibilityHistogram(traces, document_.table().bins()), globalHistogram());
  return inference;
}

StrokeContext::Painted& StrokeContext::painted(lwv::BranchId b) {
  auto it = painted_.find(b);
  if (it == painted_.end()) {
    const lwv::Rgba* row = document_.table().row(b);
    it = painted_.emplace(b, Painted{{row, row + document_.table().bins()}, std::vector<double>(document_.table().bins(), 0.0)}).first;
  }
  return it->second;
}

void StrokeContext::blendByRelativeVisibility(const lwv::Inference& where, const std::array<float, 3>& color,
                                              double opacity, double rate) {
  const bool recolour = color[0] >= 0 && color[1] >= 0 && color[2] >= 0;
  for (lwv::BranchId b : where.branches) {
    if (locked(b) || b >= document_.table().rows()) continue;
    Painted& p = painted(b);
    for (std::size_t i = 0; i < where.binWeights.size(); ++i) {  // the strongest of the stroke, either sign
      const double w = rate * where.binWeights[i];
      if (std::abs(w) > std::abs(p.weight[i])) p.weight[i] = w;
    }
    const std::vector<float> weights(p.weight.begin(), p.weight.end());
    lwv::Rgba* row = document_.row(b);
    std::copy(p.start.begin(), p.start.end(), row);
    if (recolour) blendColorByRelativeVisibility(row, weights, color, 1.0);
    if (opacity >= 1.0) {
      blendAlphaByRelativeVisibility(row, weights, 1.0);  // §4: emphasize what the region shows
    } else if (opacity >= 0.0) {
      for (std::size_t i = 0; i < weights.size(); ++i)  // fade what the region shows toward `opacity`
        if (weights[i] > 0) row[i].a = static_cast<float>(std::clamp(row[i].a + weights[i] * (opacity - row[i].a), 0.0, 1.0));
    }
  }
  syncRenderer();
}

void StrokeContext::blend(const lwv::Inference& where, const std::array<float, 3>& color, double opacity, double rate) {
  rate = std::clamp(std::isfinite(rate) ? rate : 0.0, 0.0, 1.0);
  if (where.binWeights.size() == document_.table().bins()) return blendByRelativeVisibility(where, color, opacity, rate);
  const bool recolour = color[0] >= 0 && color[1] >= 0 && color[2] >= 0;
  const bool reopacity = opacity >= 0;
  const Rgb target{std::min(1.f, color[0]), std::min(1.f, color[1]), std::min(1.f, color[2])};
  const auto bins = static_cast<long>(document_.table().bins());
  constexpr long kFade = 3;  // bins over which the change fades out beyond a range's edges
  for (std::size_t k = 0; k < where.branches.size(); ++k) {
    const lwv::BranchId b = where.branches[k];
    if (locked(b) || b >= document_.table().rows()) continue;
    Painted& p = painted(b);
    bool grew = false;
    for (const auto& r : where.ranges[k]) {
      const long lo = static_cast<long>(std::floor(r.low * bins)), hi = static_cast<long>(std::ceil(r.high * bins)) - 1;
      for (long i = std::max(0L, lo - kFade); i <= std::min(bins - 1, hi + kFade); ++i) {
        const double w = rate * (i < lo ? 1.0 - static_cast<double>(lo - i) / (kFade + 1)
                                        : (i > hi ? 1.0 - static_cast<double>(i - hi) / (kFade + 1) : 1.0));
        double& strongest = p.weight[static_cast<std::size_t>(i)];
        if (w > strongest) strongest = w, grew = true;
      }
    }
    if (!grew) continue;  // nothing this stroke had not given already
    lwv::Rgba* row = document_.row(b);
    for (long i = 0; i < bins; ++i) {
      const double t = p.weight[static_cast<std::size_t>(i)];
      if (t <= 0) continue;
      const lwv::Rgba& s = p.start[static_cast<std::size_t>(i)];
      lwv::Rgba& e = row[i];
      if (recolour) {
        const Rgb c = blendInLab({s.r, s.g, s.b}, target, t);
        e.r = static_cast<float>(c[0]), e.g = static_cast<float>(c[1]), e.b = static_cast<float>(c[2]);
      }
      if (reopacity) e.a = static_cast<float>(std::clamp(s.a + t * (std::min(opacity, 1.0) - s.a), 0.0, 1.0));
    }
  }
  syncRenderer();
}

void StrokeContext::setStyle(lwv::BranchId branch, const lwv::BranchStyle& style) {
  if (locked(branch) || branch >= document_.table().rows()) return;
  lwv::BranchStyle s = style;
  s.brightness = std::max(0.f, std::isfinite(s.brightness) ? s.brightness : 1.f);
  s.silhouette = std::clamp(std::isfinite(s.silhouette) ? s.silhouette : 0.f, 0.f, 1.f);
  s.ghost = std::clamp(std::isfinite(s.ghost) ? s.ghost : 0.f, 0.f, 1.f);
  document_.style(branch) = s;
  syncRenderer();
}

void StrokeContext::select(const std::vector<lwv::BranchId>& branches, lwv::SelectionMode mode) {
  auto& selection = document_.mutableSets().selection;
  if (mode == lwv::SelectionMode::Replace) selection.clear();
  for (auto b : branches) {
    if (b >= document_.table().rows()) continue;
    if (mode == lwv::SelectionMode::Remove) selection.erase(b);
    else selection.insert(b);
  }
}

std::vector<lwv::BranchId> StrokeContext::selection() const {
  return {document_.sets().selection.begin(), document_.sets().selection.end()};
}

bool StrokeContext::locked(lwv::BranchId branch) const { return document_.sets().locks.count(branch) > 0; }

void StrokeContext::syncRenderer() {
  const auto rows = document_.takeChangedRows();
  if (!rows.empty()) renderer_.setTables(document_.table(), rows);
}

}  // namespace lwv::kernel
