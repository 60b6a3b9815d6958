// What the benchmarks that time one stroke's stages share: milliseconds since a start, and the
// median of repeated runs (the upper of the middle two for an even count).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace lwv::cli {

inline double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

inline double upperMedian(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace lwv::cli
