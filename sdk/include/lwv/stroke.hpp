// lwv SDK — strokes: what the user paints or sketches on the image.
#pragma once

#include <vector>

#include <lwv/image.hpp>

namespace lwv {

/// One input point. x, y are image pixels of the view the stroke was drawn in (origin top-left);
/// time is seconds since the stroke began (non-decreasing); pressure in [0,1] (1 for a mouse).
struct StrokePoint {
  double x = 0.0;
  double y = 0.0;
  double time = 0.0;
  double pressure = 1.0;
};

struct Stroke {
  std::vector<StrokePoint> points;
};

}  // namespace lwv
