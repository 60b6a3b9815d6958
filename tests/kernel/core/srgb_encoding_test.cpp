// The table encoder gives the rule's byte for every float (the PNGs and the studio's frames stay
// byte for byte what pow() gave): around every threshold, on a dense sweep, and at the extremes;
// and a whole image, into strided lines on threads (the studio's frames), as the PNG has it.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/image/png_writer.hpp"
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

TEST(SrgbEncoding, AnImageConvertedIntoStridedLinesOnThreadsHasThePngsBytes) {
  // 37×23, premultiplied (colour ≤ alpha, some pixels transparent, some values out of range),
  // written into lines 12 bytes longer than a row, on 1 to 5 threads.
  lwv::Image image(37, 23);
  for (std::size_t p = 0; p < std::size_t{37} * 23; ++p) {
    const float a = static_cast<float>((p * 7919) % 101) / 100.f;
    for (int c = 0; c < 3; ++c) image.rgba[4 * p + c] = a * static_cast<float>((p * (c + 3) * 104729) % 1000) / 990.f;
    image.rgba[4 * p + 3] = p % 17 == 0 ? 1.5f : a;
  }
  // The bytes by the rule itself (not by the conversion under test): straight colour, alpha rounded.
  std::vector<std::uint8_t> png(image.rgba.size());
  for (std::size_t i = 0; i < png.size(); i += 4) {
    const float a = image.rgba[i + 3];
    for (int c = 0; c < 3; ++c) png[i + c] = a > 0.f ? encodeSrgbByRule(image.rgba[i + c] / a) : 0;
    png[i + 3] = static_cast<std::uint8_t>(std::lround(std::clamp(a, 0.f, 1.f) * 255.f));
  }
  EXPECT_EQ(toSrgb8(image), png) << "the PNG's bytes";
  const std::size_t row = 37 * 4, stride = row + 12;
  for (unsigned threads = 1; threads <= 5; ++threads) {
    std::vector<std::uint8_t> lines(stride * 23, 0xAB);
    toSrgb8(image, lines.data(), stride, threads);
    for (std::size_t y = 0; y < 23; ++y) {
      ASSERT_TRUE(std::equal(png.begin() + static_cast<std::ptrdiff_t>(y * row), png.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                             lines.begin() + static_cast<std::ptrdiff_t>(y * stride)))
          << "row " << y << " on " << threads << " threads";
      EXPECT_EQ(lines[y * stride + row], 0xAB) << "nothing written past a row";
    }
  }
}

TEST(SrgbEncoding, AlphaIsRoundedAsLroundRoundsItForEveryFloat) {
  // Every 97th float from 0 to 1, the values whose 255-fold lies on a half, and the extremes.
  std::vector<float> alphas;
  for (std::uint32_t bits = 0; bits <= std::bit_cast<std::uint32_t>(1.0f); bits += 97) alphas.push_back(std::bit_cast<float>(bits));
  for (int k = 0; k < 255; ++k)
    for (float f = (k + 0.5f) / 255.f, i = 0; i < 3; ++i, f = std::nextafter(f, 2.f)) alphas.push_back(std::nextafter(f, 0.f)), alphas.push_back(f);
  for (float f : {-1.f, 1.5f, 1e30f, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                  std::numeric_limits<float>::quiet_NaN()})
    alphas.push_back(f);
  std::size_t mismatches = 0;
  for (float a : alphas) {
    const float pixel[4] = {0.f, 0.f, 0.f, a};
    std::uint8_t out[4];
    encodeSrgbPixels(pixel, 1, out);
    const std::uint8_t want = static_cast<std::uint8_t>(std::lround(std::clamp(a, 0.f, 1.f) * 255.f));
    if (out[3] != want) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0u) << "of " << alphas.size();
}
