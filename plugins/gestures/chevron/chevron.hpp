// Chevrons: two straight strokes of similar length meeting at a sharp turn. "V" (down, then up)
// is drill-down, "Λ" (up, then down) is roll-up. Scale, speed and jitter do not matter; the
// opening must point up (V) or down (Λ) within ±45°, and both arms rise (V) or fall (Λ).
#pragma once

#include <cmath>
#include <string>

#include <lwv/gesture.hpp>
#include <lwv/stroke_geometry.hpp>

namespace lwv::gestures {

/// Confidence that the stroke is a chevron whose tip points down (+1: "V") or up (−1: "Λ").
inline GestureResult recognizeChevron(const Stroke& stroke, int tipDirection) {
  GestureResult r;
  const auto p = geometry::resample(stroke, 48);
  if (p.size() < 4 || !(geometry::length(p) > 0)) {
    r.reason = "too short";
    return r;
  }
  // The tip: the point farthest in the tip's direction (screen y grows downward).
  std::size_t tip = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    if (tipDirection * p[i].y > tipDirection * p[tip].y) tip = i;
  if (tip < p.size() / 5 || tip > p.size() * 4 / 5) {
    r.reason = "no turn in the middle";
    return r;
  }
  const double a = geometry::distance(p.front(), p[tip]), b = geometry::distance(p[tip], p.back());
  // Arms of similar length: the shorter at least half the longer. A checkmark's first stroke is
  // well under half its second.
  if (!(a > 0 && b > 0) || std::min(a, b) / std::max(a, b) < 0.5) {
    r.reason = "the two strokes differ too much in length";
    return r;
  }
  // Both arms rise from the tip (V; both fall for Λ): each within 65° of vertical. An L's foot
  // runs across, 80–100° from its upright.
  const double kArmFromVertical = std::cos(65.0 * 3.14159265358979 / 180);
  if (-tipDirection * (p.front().y - p[tip].y) / a < kArmFromVertical || -tipDirection * (p.back().y - p[tip].y) / b < kArmFromVertical) {
    r.reason = "an arm runs across, not up";
    return r;
  }
  const double straight = std::max(geometry::bend(p, 0, tip), geometry::bend(p, tip, p.size() - 1));
  // Opening: the bisector of the two arms must point against the tip, within 45° of vertical.
  const double ux = (p.front().x - p[tip].x) / a + (p.back().x - p[tip].x) / b;
  const double uy = (p.front().y - p[tip].y) / a + (p.back().y - p[tip].y) / b;
  const double opening = std::atan2(std::abs(ux), -tipDirection * uy);  // 0 = straight up (V) / down (Λ)
  const double angle = std::acos(std::clamp(((p.front().x - p[tip].x) * (p.back().x - p[tip].x) +
                                             (p.front().y - p[tip].y) * (p.back().y - p[tip].y)) / (a * b),
                                            -1.0, 1.0));
  if (straight > 0.25 || opening > 0.785 || angle > 1.75) {
    r.reason = straight > 0.25 ? "the arms are not straight" : (opening > 0.785 ? "the chevron is not upright" : "the turn is not sharp");
    return r;
  }
  r.confidence = std::clamp(1.0 - straight - 0.2 * opening, 0.0, 1.0);
  r.positional.points = {stroke.points.front(), stroke.points.back()};
  return r;
}

}  // namespace lwv::gestures
