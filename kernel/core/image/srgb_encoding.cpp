#include "core/image/srgb_encoding.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

namespace lwv::kernel {

std::uint8_t encodeSrgbByRule(float linear) {
  if (std::isnan(linear)) return 0;
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(s * 255.0));
}

namespace {

// Non-negative floats order as their bit patterns do, so bisection on the bits finds the exact
// smallest float whose byte is at least `byte`.
float firstFloatWithByte(int byte) {
  std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);  // rule(lo) < byte ≤ rule(hi)
  while (hi - lo > 1) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (encodeSrgbByRule(std::bit_cast<float>(mid)) >= byte) hi = mid;
    else lo = mid;
  }
  return std::bit_cast<float>(hi);
}

// thresholds[k]: the smallest float encoded as k or more (k = 1…255); [0] unused.
// buckets[i]: the byte of the bucket's lowest value, the search's start (a bucket spans at most
// a few bytes, even where the curve is steepest, near black).
struct Tables {
  static constexpr int kBuckets = 4096;
  std::array<float, 257> thresholds{};
  std::array<std::uint8_t, kBuckets> buckets{};
  Tables() {
    for (int k = 1; k <= 255; ++k) thresholds[static_cast<std::size_t>(k)] = firstFloatWithByte(k);
    thresholds[256] = INFINITY;  // the search's sentinel
    for (int i = 0; i < kBuckets; ++i) buckets[static_cast<std::size_t>(i)] = encodeSrgbByRule(static_cast<float>(i) / kBuckets);
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

}  // namespace

std::uint8_t encodeSrgb(float linear) {
  if (!(linear > 0.f)) return 0;  // zero, negative, NaN
  if (linear >= 1.f) return 255;
  const Tables& t = tables();
  auto byte = static_cast<unsigned>(t.buckets[static_cast<std::size_t>(linear * Tables::kBuckets)]);
  while (linear >= t.thresholds[byte + 1]) ++byte;
  return static_cast<std::uint8_t>(byte);
}

}  // namespace lwv::kernel
