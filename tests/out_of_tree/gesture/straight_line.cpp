// An out-of-tree gesture recognizer: a stroke whose points all lie near the chord from its first
// to its last point is a straight line. Confidence falls with the largest deviation relative to
// the chord's length.
#include <algorithm>
#include <cmath>

#include <lwv/plugin.hpp>

namespace {

class StraightLine : public lwv::GestureRecognizer {
 public:
  lwv::GestureInfo info() const override {
    return {"Straight line", "A straight stroke; its position is the segment itself", {}};
  }

  lwv::GestureResult recognize(const lwv::Stroke& stroke) const override {
    lwv::GestureResult result;
    if (stroke.points.size() < 2) {
      result.reason = "fewer than two points";
      return result;
    }
    const auto& a = stroke.points.front();
    const auto& b = stroke.points.back();
    const double dx = b.x - a.x, dy = b.y - a.y, length = std::hypot(dx, dy);
    if (!(length > 0.0)) {
      result.reason = "the stroke ends where it starts";
      return result;
    }
    double deviation = 0.0;
    for (const auto& p : stroke.points)
      deviation = std::max(deviation, std::abs((p.x - a.x) * dy - (p.y - a.y) * dx) / length);
    result.confidence = std::clamp(1.0 - deviation / (0.1 * length), 0.0, 1.0);
    if (result.confidence == 0.0) result.reason = "too far from straight";
    result.positional.points = {a, b};
    return result;
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Gesture, StraightLine, "straight-line", "0.1.0", "Recognises straight strokes")
