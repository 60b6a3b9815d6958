#include "editing/stroke_path.hpp"

#include <cmath>

namespace lwv::kernel {

std::vector<lwv::PixelPoint> StrokePath::advance(const lwv::PixelPoint& next) {
  std::vector<lwv::PixelPoint> out;
  if (!std::isfinite(next.x) || !std::isfinite(next.y)) return out;
  if (!last_) {
    last_ = emitted_ = next;
    untilNext_ = spacing_;
    out.push_back(next);
    return out;
  }
  const lwv::PixelPoint from = *last_;
  const double dx = next.x - from.x, dy = next.y - from.y, length = std::hypot(dx, dy);
  double at = untilNext_;  // arc length along this segment of the next emission
  for (; at <= length; at += spacing_) {
    const double t = at / length;
    out.push_back({from.x + t * dx, from.y + t * dy});
  }
  untilNext_ = at - length;
  last_ = next;
  if (!out.empty()) emitted_ = out.back();
  return out;
}

std::optional<lwv::PixelPoint> StrokePath::finish() const {
  if (!last_ || (emitted_->x == last_->x && emitted_->y == last_->y)) return std::nullopt;
  return last_;
}

std::vector<lwv::PixelPoint> pointsAlong(const std::vector<lwv::PixelPoint>& stroke, double spacing) {
  StrokePath path(spacing);
  std::vector<lwv::PixelPoint> out;
  for (const auto& p : stroke) {
    const auto due = path.advance(p);
    out.insert(out.end(), due.begin(), due.end());
  }
  if (const auto end = path.finish()) out.push_back(*end);
  return out;
}

}  // namespace lwv::kernel
