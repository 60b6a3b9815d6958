// arrow: a straight shaft ending in a head — after the tip the stroke turns back in one or two
// short barbs (Guo & Yuan, Table 1). Creates a ghost view of the selection. Any orientation,
// scale, speed; the shaft must be straight and at least half the stroke.
#include <cmath>

#include <lwv/plugin.hpp>
#include <lwv/stroke_geometry.hpp>

namespace {

using lwv::geometry::Point;

class Arrow : public lwv::GestureRecognizer {
 public:
  lwv::GestureInfo info() const override {
    return {"Arrow", "Draw an arrow (shaft, then a head): a ghost view of the selection", {}};
  }

  lwv::GestureResult recognize(const lwv::Stroke& stroke) const override {
    lwv::GestureResult r;
    const auto p = lwv::geometry::resample(stroke, 64);
    if (p.size() < 8 || !(lwv::geometry::length(p) > 0)) {
      r.reason = "too short";
      return r;
    }
    // The tip: the first point (after 40 % of the stroke) as far from the start as any — a head
    // drawn as barb, back to the tip, second barb visits the tip twice.
    double farthest = 0;
    for (const auto& q : p) farthest = std::max(farthest, lwv::geometry::distance(p[0], q));
    // (Within 10 % of the farthest, then up to the first local maximum: jitter makes either visit
    // the farthest.)
    std::size_t tip = p.size() * 4 / 10;
    while (tip + 1 < p.size() && lwv::geometry::distance(p[0], p[tip]) < 0.9 * farthest) ++tip;
    while (tip + 1 < p.size() && lwv::geometry::distance(p[0], p[tip + 1]) > lwv::geometry::distance(p[0], p[tip])) ++tip;
    if (tip + 3 >= p.size()) {
      r.reason = "no head after the tip";
      return r;
    }
    const double shaft = lwv::geometry::distance(p[0], p[tip]);
    if (lwv::geometry::bend(p, 0, tip) > 0.08 || !(shaft > 0)) {
      r.reason = "the shaft is not straight";
      return r;
    }
    // The head: every point after the tip lies behind it, within a cone around the reversed shaft.
    const double ux = (p[tip].x - p[0].x) / shaft, uy = (p[tip].y - p[0].y) / shaft;
    double reach = 0;
    for (std::size_t i = tip + 1; i < p.size(); ++i) {
      const double dx = p[i].x - p[tip].x, dy = p[i].y - p[tip].y, d = std::hypot(dx, dy);
      if (d < 0.12 * shaft) continue;  // near the tip, the direction is mostly jitter
      const double back = -(dx * ux + dy * uy) / d;  // cos of the angle to the reversed shaft
      if (back < 0.2 || back > 0.995) {
        r.reason = "the end is no arrow head";
        return r;
      }
      reach = std::max(reach, d);
    }
    if (reach < 0.1 * shaft || reach > 0.6 * shaft) {
      r.reason = "the head is out of proportion";
      return r;
    }
    // Above a pigtail's 0.95: a jittered head, retraced to its tip, can tie a small knot.
    r.confidence = 0.97;
    r.positional.points = {stroke.points.front(), {p[tip].x, p[tip].y, 0, 1}};
    return r;
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Gesture, Arrow, "arrow", "1.0.0", "An arrow: a ghost view of the selection")
