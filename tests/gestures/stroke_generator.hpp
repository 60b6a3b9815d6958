// Generated strokes for the gesture tests and the recognition benchmark: each shape at a given
// scale, rotation, speed (point density) and jitter, deterministic for a seed.
#pragma once

#include <cmath>
#include <random>
#include <string>

#include <lwv/stroke.hpp>

namespace lwv::test {

struct StrokeStyle {
  double scale = 1.0, rotation = 0.0 /*radians*/, jitter = 0.0 /*pixels*/, density = 1.0 /*points per pixel*/;
  double cx = 200, cy = 150;
  unsigned seed = 1;
};

/// Shapes: "pigtail" (a line with a loop in its middle), "v" (drill-down), "caret" (Λ, roll-up),
/// "arrow" (shaft and a two-barbed head),
/// "line" (straight), "arc" (a gentle curve), "wave" (a sine wave) — the last three are no gestures.
inline lwv::Stroke makeStroke(const std::string& shape, const StrokeStyle& s) {
  std::vector<std::pair<double, double>> path;  // unit-size shape, y down
  const double pi = 3.14159265358979323846;
  if (shape == "pigtail") {
    for (int i = 0; i <= 40; ++i) path.emplace_back(-60 + i, 0);
    for (int i = 0; i <= 60; ++i) {
      const double a = -pi / 2 + 2 * pi * i / 60.0;  // a loop of radius 12 above the line, crossing it
      path.emplace_back(-20 + 12 * std::cos(a) + 6.0 * i / 60.0, -12 - 12 * std::sin(a));
    }
    for (int i = 0; i <= 40; ++i) path.emplace_back(-14 + i, 0);
  } else if (shape == "v" || shape == "caret") {
    const double dir = shape == "v" ? 1 : -1;
    for (int i = 0; i <= 40; ++i) path.emplace_back(-40 + i, dir * (-30 + 1.5 * i));
    for (int i = 1; i <= 40; ++i) path.emplace_back(i, dir * (30 - 1.5 * i));
  } else if (shape == "arrow") {
    for (int i = 0; i <= 80; ++i) path.emplace_back(-40 + i, 0);          // the shaft, to the tip at (40, 0)
    for (int i = 1; i <= 14; ++i) path.emplace_back(40 - i, -0.8 * i);     // one barb back
    for (int i = 13; i >= 0; --i) path.emplace_back(40 - i, -0.8 * i);     // back to the tip
    for (int i = 1; i <= 14; ++i) path.emplace_back(40 - i, 0.8 * i);      // the other barb
  } else if (shape == "line") {
    for (int i = 0; i <= 80; ++i) path.emplace_back(-40 + i, 0.2 * i);
  } else if (shape == "arc") {
    for (int i = 0; i <= 80; ++i) path.emplace_back(-40 + i, 0.006 * (i - 40) * (i - 40));
  } else if (shape == "wave") {
    for (int i = 0; i <= 120; ++i) path.emplace_back(-60 + i, 8 * std::sin(i / 10.0));
  }
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, s.jitter);
  lwv::Stroke stroke;
  const double c = std::cos(s.rotation), sn = std::sin(s.rotation);
  for (std::size_t i = 0; i < path.size(); ++i) {
    // Density: points per unit of the shape's own parametrisation (1 px apart at scale 1).
    const int repeat = std::max(1, static_cast<int>(std::round(s.density * s.scale)));
    const auto [x0, y0] = path[i];
    const auto [x1, y1] = i + 1 < path.size() ? path[i + 1] : path[i];
    for (int k = 0; k < repeat; ++k) {
      const double t = static_cast<double>(k) / repeat;
      const double x = (x0 + t * (x1 - x0)) * s.scale, y = (y0 + t * (y1 - y0)) * s.scale;
      stroke.points.push_back({s.cx + c * x - sn * y + (s.jitter > 0 ? noise(rng) : 0.0),
                               s.cy + sn * x + c * y + (s.jitter > 0 ? noise(rng) : 0.0), 0.0, 1.0});
      if (i + 1 == path.size()) break;
    }
  }
  return stroke;
}

}  // namespace lwv::test
