// pigtail: a stroke that crosses itself in a loop with stroke on both sides of it (Guo & Yuan,
// Table 1): removes the features under it. Tolerates scale, rotation, speed and jitter: only the loop's existence and
// proportions count. The positional stroke is the whole stroke (empty positional): the kernel
// straightens it, cutting the loop out, so the loop's far side does not reach other features.
#include <cmath>

#include <lwv/plugin.hpp>
#include <lwv/stroke_geometry.hpp>

namespace {

using lwv::geometry::Point;

class Pigtail : public lwv::GestureRecognizer {
 public:
  lwv::GestureInfo info() const override {
    return {"Pigtail", "Draw a stroke with a small loop in it: the features under it are removed", {}};
  }

  lwv::GestureResult recognize(const lwv::Stroke& stroke) const override {
    lwv::GestureResult r;
    const auto p = lwv::geometry::resample(stroke, 96);
    const double total = lwv::geometry::length(p);
    if (p.size() < 4 || !(total > 0)) {
      r.reason = "too short";
      return r;
    }
    // The first crossing of two non-adjacent segments closes the loop p[i+1..j].
    for (std::size_t j = 3; j < p.size(); ++j)
      for (std::size_t i = 0; i + 2 < j; ++i) {
        if (!lwv::geometry::segmentsCross(p[i], p[i + 1], p[j - 1], p[j])) continue;
        const double loop = total * static_cast<double>(j - i) / static_cast<double>(p.size() - 1);
        const double share = loop / total;
        if (share < 0.1) continue;  // a jitter knot, not a loop
        // A pigtail's loop has stroke on both sides, each at least a tenth of the stroke: an
        // arrow's closed head, or a circle drawn a little past its start, closes a loop at an end.
        if (i < p.size() / 10 || j + p.size() / 10 >= p.size()) continue;
        // And it encloses area: a circle has area/perimeter² = 1/4π ≈ 0.08; a stroke retraced over
        // itself (an arrow's barb drawn out and back) crosses itself but encloses almost nothing.
        double area = 0;
        for (std::size_t k = i + 1; k <= j; ++k) {
          const Point& a = p[k];
          const Point& b = k == j ? p[i + 1] : p[k + 1];
          area += a.x * b.y - b.x * a.y;
        }
        if (std::abs(area) / 2 < 0.02 * loop * loop) continue;
        r.confidence = 0.95;  // (an all-loop stroke, a circle, has no tails: refused above)
        return r;
      }
    r.reason = "the stroke does not cross itself";
    return r;
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Gesture, Pigtail, "pigtail", "1.0.0", "A looped stroke: remove the features under it")
