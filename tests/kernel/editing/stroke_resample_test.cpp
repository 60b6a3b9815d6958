// Strokes reach inference at the image's resolution (editing/stroke_context.hpp resampleStroke):
// the work a stroke costs follows its path's length in pixels, not its point count.
#include <gtest/gtest.h>

#include <cmath>

#include "editing/stroke_context.hpp"

using lwv::PixelPoint;
using lwv::kernel::resampleStroke;

TEST(StrokeResample, AMillionPointsAlongAShortLineCostWhatTheLineDoes) {
  std::vector<PixelPoint> dense;
  for (int i = 0; i <= 1000000; ++i) dense.push_back({10 + 100.0 * i / 1000000, 20 + 50.0 * i / 1000000});
  const auto kept = resampleStroke(dense);
  const double length = std::hypot(100.0, 50.0);  // ≈ 112 pixels
  EXPECT_LE(kept.size(), static_cast<std::size_t>(length) + 2);
  EXPECT_GE(kept.size(), static_cast<std::size_t>(length));
  EXPECT_DOUBLE_EQ(kept.front().x, 10);
  EXPECT_DOUBLE_EQ(kept.back().x, 110) << "the stroke still ends where the pen lifted";
  EXPECT_DOUBLE_EQ(kept.back().y, 70);
}

TEST(StrokeResample, APointScribbledInPlaceIsOnePointAndSparseStrokesStay) {
  const std::vector<PixelPoint> still(100000, PixelPoint{5, 5});
  EXPECT_EQ(resampleStroke(still).size(), 1u);
  const std::vector<PixelPoint> sparse{{0, 0}, {3, 0}, {3, 4}, {10, 10}};
  const auto kept = resampleStroke(sparse);
  ASSERT_EQ(kept.size(), sparse.size());
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_TRUE(kept[i].x == sparse[i].x && kept[i].y == sparse[i].y);
}

TEST(StrokeResample, ResamplingTwiceChangesNothing) {
  std::vector<PixelPoint> wobbly;
  for (int i = 0; i < 5000; ++i) wobbly.push_back({50 + 20 * std::sin(i * 0.003), 50 + 0.01 * i});
  const auto once = resampleStroke(wobbly), twice = resampleStroke(once);
  ASSERT_EQ(once.size(), twice.size());
  for (std::size_t i = 0; i < once.size(); ++i) EXPECT_TRUE(once[i].x == twice[i].x && once[i].y == twice[i].y);
}
