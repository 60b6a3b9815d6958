// The table encoder gives the rule's byte for every float (the PNGs and the studio's frames stay
// byte for byte what pow() gave): around every threshold, on a dense sweep, and at the extremes.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/image/srgb_encoding.hpp"

using namespace lwv::kernel;

TEST(SrgbEncoding, EveryFloatOfADenseSweepGivesTheRulesByte) {
  // Every 97th bit pattern from 0 to 1 (11 million floats), every magnitude represented.
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  std::size_t mismatches = 0;
  for (std::uint32_t bits = 0; bits <= one; bits += 97) {
    const float f = std::bit_cast<float>(bits);
    if (encodeSrgb(f) != encodeSrgbByRule(f)) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(SrgbEncoding, TheFloatsAroundEachStepGiveTheRulesByte) {
  // Where the byte steps up, found from the rule: the encoder must step at the same float.
  std::size_t steps = 0;
  float previous = 0.f;
  for (int k = 1; k <= 255; ++k) {
    float lo = previous, hi = 1.f;  // rule(lo) < k ≤ rule(hi)
    while (std::nextafter(lo, 2.f) < hi) {
      const float mid = std::bit_cast<float>((std::bit_cast<std::uint32_t>(lo) + std::bit_cast<std::uint32_t>(hi)) / 2);
      (encodeSrgbByRule(mid) >= k ? hi : lo) = mid;
    }
    float f = hi;
    for (int i = 0; i < 4; ++i) f = std::nextafter(f, 0.f);
    for (int i = 0; i < 9; ++i, f = std::nextafter(f, 2.f)) {
      ASSERT_EQ(encodeSrgb(f), encodeSrgbByRule(f)) << "byte " << k << " at " << f;
      ++steps;
    }
    previous = hi;
  }
  EXPECT_EQ(steps, 255u * 9);
}

TEST(SrgbEncoding, TheExtremesAreClampedAsTheRuleClampsThem) {
  const float inf = std::numeric_limits<float>::infinity();
  for (float f : {0.f, -0.f, -1e-30f, -1.f, -inf, std::numeric_limits<float>::denorm_min(), 1.f, 1.0000001f, 2.f, 1e30f, inf})
    EXPECT_EQ(encodeSrgb(f), encodeSrgbByRule(f)) << f;
  EXPECT_EQ(encodeSrgb(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(encodeSrgb(1.f), 255);
  EXPECT_EQ(encodeSrgb(0.5f), 188);  // 1.055·0.5^(1/2.4) − 0.055 = 0.7354 → 187.5 → 188
}
