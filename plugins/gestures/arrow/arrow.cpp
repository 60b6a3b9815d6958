// arrow: a straight shaft ending in a head — after the tip the stroke turns back in one or two
// short barbs (Guo & Yuan, Table 1). Creates a ghost view of the selection. Any orientation,
// scale, speed. The head may be one barb, two barbs drawn out and back through the tip, or a
// closed triangle (barb, across, back to the tip); its barbs may be as short as a tenth of the
// shaft.
#include <cmath>
#include <string>
#include <vector>

#include <lwv/plugin.hpp>
#include <lwv/stroke_geometry.hpp>

namespace {

using lwv::geometry::distance;
using lwv::geometry::Point;

/// The tip: where the stroke is first as far from its start as it gets. A head drawn barb, back to
/// the tip, second barb visits the tip twice; the first visit ends the shaft. Climbing looks a few
/// points ahead so that jitter on the shaft does not stop it short of the tip.
std::size_t findTip(const std::vector<Point>& p) {
  double farthest = 0;
  for (const auto& q : p) farthest = std::max(farthest, distance(p[0], q));
  std::size_t tip = 0;
  while (tip + 1 < p.size() && distance(p[0], p[tip]) < 0.9 * farthest) ++tip;
  for (bool climbed = true; climbed;) {
    climbed = false;
    for (std::size_t ahead = tip + 1; ahead < std::min(p.size(), tip + 4); ++ahead)
      if (distance(p[0], p[ahead]) > distance(p[0], p[tip])) {
        tip = ahead, climbed = true;
        break;
      }
  }
  return tip;
}

/// Why the stroke after the tip is no arrow head (empty when it is one). A head stays near the
/// tip (its reach 6–60 % of the shaft: a pen-up hook is shorter, a second stroke longer) and
/// behind it: every point far enough from the tip to have a direction lies within 65° of the
/// reversed shaft (barbs are drawn at 20–50°; an L's foot turns 90°), and some point leaves the
/// shaft's line by 12° or more (a barb, not the shaft drawn back over itself). Points within half
/// the reach are left out: a hand rounds the tip, which moves the tip point by a good part of a
/// short barb and turns the directions measured from it.
std::string headProblem(const std::vector<Point>& p, std::size_t tip, double shaft) {
  const double ux = (p[tip].x - p[0].x) / shaft, uy = (p[tip].y - p[0].y) / shaft;
  double reach = 0;
  for (std::size_t i = tip + 1; i < p.size(); ++i) reach = std::max(reach, distance(p[tip], p[i]));
  if (reach < 0.06 * shaft || reach > 0.6 * shaft) return "the head is out of proportion";
  const double kWithinCone = std::cos(65.0 * 3.14159265358979 / 180), kOffTheLine = std::cos(12.0 * 3.14159265358979 / 180);
  bool barb = false;
  for (std::size_t i = tip + 1; i < p.size(); ++i) {
    const double dx = p[i].x - p[tip].x, dy = p[i].y - p[tip].y, d = std::hypot(dx, dy);
    if (d < reach / 2) continue;
    const double back = -(dx * ux + dy * uy) / d;  // cos of the angle to the reversed shaft
    if (back < kWithinCone) return "the end is no arrow head";
    barb = barb || back < kOffTheLine;
  }
  return barb ? "" : "the end runs back along the shaft";
}

class Arrow : public lwv::GestureRecognizer {
 public:
  lwv::GestureInfo info() const override {
    return {"Arrow", "Draw an arrow (shaft, then a head): a ghost view of the selection", {}};
  }

  lwv::GestureResult recognize(const lwv::Stroke& stroke) const override {
    lwv::GestureResult r;
    // 128 points: a single barb a tenth of the shaft still gets a dozen of them.
    const auto p = lwv::geometry::resample(stroke, 128);
    if (p.size() < 8 || !(lwv::geometry::length(p) > 0)) {
      r.reason = "too short";
      return r;
    }
    const std::size_t tip = findTip(p);
    if (tip + 3 >= p.size()) {
      r.reason = "no head after the tip";
      return r;
    }
    const double shaft = distance(p[0], p[tip]);
    if (lwv::geometry::bend(p, 0, tip) > 0.08 || !(shaft > 0)) {
      r.reason = "the shaft is not straight";
      return r;
    }
    r.reason = headProblem(p, tip, shaft);
    if (!r.reason.empty()) return r;
    // Above a pigtail's 0.95: a jittered head, retraced to its tip, can tie a small knot.
    r.confidence = 0.97;
    r.positional.points = {stroke.points.front(), {p[tip].x, p[tip].y, 0, 1}};
    return r;
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Gesture, Arrow, "arrow", "1.0.0", "An arrow: a ghost view of the selection")
