// The path the hand drew: every mouse or tablet move of a stroke as it arrived, with the event's
// timestamp (milliseconds, the window system's clock). Recorded on the GUI thread the moment an
// event comes, before any work, so that what the stroke is made of is what the hand did.
#pragma once

#include <cstdint>
#include <vector>

namespace lwv::studio {

struct HandPoint {
  double x = 0, y = 0;
  std::uint64_t timestampMs = 0;
};

class HandPath {
 public:
  void start(const HandPoint& p) { points_.assign(1, p); }
  void add(const HandPoint& p) { points_.push_back(p); }
  void clear() { points_.clear(); }
  const std::vector<HandPoint>& points() const { return points_; }

 private:
  std::vector<HandPoint> points_;
};

}  // namespace lwv::studio
