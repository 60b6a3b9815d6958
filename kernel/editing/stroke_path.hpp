// A stroke as a path, not as the points it happened to be sampled at: the points a tool receives
// lie at equal steps of arc length along the polyline of the input (the first input point, then
// every `spacing` pixels along it, then the point where the pen lifted). The same path given by 2
// points or by 200 gives the same points, so a tool's effect cannot depend on the sampling, and
// what a stroke costs follows its length. Fed point by point, as a user paints.
#pragma once

#include <optional>
#include <vector>

#include <lwv/image.hpp>

namespace lwv::kernel {

class StrokePath {
 public:
  explicit StrokePath(double spacing = 1.0) : spacing_(spacing) {}

  /// The points along the path up to `next` that are due (the first call: `next` itself).
  /// Non-finite points are ignored.
  std::vector<lwv::PixelPoint> advance(const lwv::PixelPoint& next);
  /// The end of the path, if the last point given is not the last one emitted.
  std::optional<lwv::PixelPoint> finish() const;

 private:
  double spacing_;
  std::optional<lwv::PixelPoint> last_;     ///< the last input point
  std::optional<lwv::PixelPoint> emitted_;  ///< the last point emitted
  double untilNext_ = 0;                    ///< arc length from last_ to the next emission
};

/// The whole stroke through StrokePath (the points a tool receives for these input points).
std::vector<lwv::PixelPoint> pointsAlong(const std::vector<lwv::PixelPoint>& stroke, double spacing = 1.0);

}  // namespace lwv::kernel
