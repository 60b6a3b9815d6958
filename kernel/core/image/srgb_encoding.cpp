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
// A bucket per value of a float's top 16 bits (sign, exponent, 7 bits of mantissa: a bucket spans
// under 1 % of its values) in (0, 1): the byte at its lowest value and the next step's threshold.
// The curve is never steep enough to step twice within one bucket (checked as the tables are
// made; where it would, the bucket falls back to the search), so a value's byte is its bucket's,
// or one more at or past the threshold: no loop, no branch to mispredict.
struct Tables {
  static constexpr std::uint32_t kBuckets = 0x3f80;  // the top halves below 1.0f's
  std::array<float, 257> thresholds{};
  std::array<std::uint8_t, kBuckets> base{};
  std::array<float, kBuckets> next{};
  std::array<bool, kBuckets> search{};
  Tables() {
    for (int k = 1; k <= 255; ++k) thresholds[static_cast<std::size_t>(k)] = firstFloatWithByte(k);
    thresholds[256] = INFINITY;  // the search's sentinel
    for (std::uint32_t b = 0; b < kBuckets; ++b) {
      const float low = std::bit_cast<float>(b << 16), high = std::bit_cast<float>((b << 16) | 0xffffu);
      base[b] = encodeSrgbByRule(low);
      next[b] = thresholds[std::size_t{base[b]} + 1];
      search[b] = base[b] < 254 && thresholds[std::size_t{base[b]} + 2] <= high;  // two steps inside
    }
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

}  // namespace

namespace {

[[gnu::always_inline]] inline std::uint8_t encodeWith(const Tables& t, float linear) {
  if (!(linear > 0.f)) return 0;  // zero, negative, NaN
  if (linear >= 1.f) return 255;
  const std::uint32_t b = std::bit_cast<std::uint32_t>(linear) >> 16;
  auto byte = static_cast<unsigned>(t.base[b]) + (linear >= t.next[b] ? 1u : 0u);
  if (t.search[b]) [[unlikely]]
    while (linear >= t.thresholds[byte + 1]) ++byte;
  return static_cast<std::uint8_t>(byte);
}

// round(s) for s in [0, 255], as std::lround does (half away from zero), without its call: a
// float plus one half is exact in double. NaN gives 0, as lround's cast of LONG_MIN does.
inline std::uint8_t roundedByte(float s) {
  return s >= 0.f ? static_cast<std::uint8_t>(static_cast<int>(static_cast<double>(s) + 0.5)) : 0;
}

}  // namespace

std::uint8_t encodeSrgb(float linear) { return encodeWith(tables(), linear); }

void encodeSrgbPixels(const float* rgba, std::size_t pixels, std::uint8_t* out) {
  const Tables& t = tables();
  for (std::size_t i = 0; i < 4 * pixels; i += 4) {
    const float a = rgba[i + 3];
    for (int c = 0; c < 3; ++c) out[i + c] = a > 0.f ? encodeWith(t, rgba[i + c] / a) : 0;
    out[i + 3] = roundedByte(std::clamp(a, 0.f, 1.f) * 255.f);
  }
}

}  // namespace lwv::kernel
