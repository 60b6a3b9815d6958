#include "model/tf_control_points.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lwv::studio {

namespace {

float channelError(const lwv::Rgba& a, const lwv::Rgba& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}

lwv::Rgba lerp(const lwv::Rgba& a, const lwv::Rgba& b, float f) {
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), a.a + f * (b.a - a.a)};
}

// Marks the bins between `first` and `last` that the fit keeps (iterative: no deep recursion).
void simplify(const lwv::Rgba* row, std::size_t first, std::size_t last, float tolerance, std::vector<bool>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> spans{{first, last}};
  while (!spans.empty()) {
    const auto [lo, hi] = spans.back();
    spans.pop_back();
    float worst = 0.f;
    std::size_t at = lo;
    for (std::size_t i = lo + 1; i < hi; ++i) {
      const float f = static_cast<float>(i - lo) / static_cast<float>(hi - lo);
      const float e = channelError(row[i], lerp(row[lo], row[hi], f));
      if (e > worst) worst = e, at = i;
    }
    if (worst <= tolerance) continue;
    keep[at] = true;
    spans.push_back({lo, at});
    spans.push_back({at, hi});
  }
}

}  // namespace

kernel::TransferFunctionSpec controlPointsOf(const lwv::Rgba* row, std::size_t bins, float tolerance, std::size_t maxPoints) {
  kernel::TransferFunctionSpec spec;
  if (bins == 0) return spec;
  std::vector<bool> keep;
  for (;; tolerance *= 2.f) {
    keep.assign(bins, false);
    keep.front() = keep.back() = true;
    if (bins > 1) simplify(row, 0, bins - 1, tolerance, keep);
    if (static_cast<std::size_t>(std::count(keep.begin(), keep.end(), true)) <= std::max<std::size_t>(maxPoints, 2)) break;
  }
  for (std::size_t i = 0; i < bins; ++i) {
    if (!keep[i]) continue;
    const float v = (static_cast<float>(i) + 0.5f) / static_cast<float>(bins);
    const auto unit = [](float x) { return std::clamp(x, 0.f, 1.f); };  // (a session's points are in [0,1])
    spec.points.push_back({v, unit(row[i].r), unit(row[i].g), unit(row[i].b), unit(row[i].a)});
  }
  return spec;
}

}  // namespace lwv::studio
