// The host-and-device sampling functions (plugins/renderers/common/march/) that the CPU ray
// marcher and the CUDA kernels both call, on cases with known answers. (The CUDA kernels' use of
// them is checked by the parity tests on a GPU.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "march/box_and_bricks.hpp"
#include "march/cell_interpolation.hpp"
#include "march/classification.hpp"
#include "march/ray_segments.hpp"
#include "march/shading.hpp"
#include "image_scale.hpp"

namespace r = lwv::rendering;

TEST(March, SegmentsCoverThePathExactlyWithTheLastOneShortened) {
  const r::RaySegments<double> path{2.0, 4.3, 0.5};
  ASSERT_EQ(path.count(), 5);
  double total = 0, t = 0, length = 0;
  for (std::int64_t k = 0; k < path.count(); ++k) {
    ASSERT_TRUE(path.at(k, t, length));
    EXPECT_DOUBLE_EQ(t, 2.0 + 0.5 * static_cast<double>(k) + 0.5 * length) << "midpoint of segment " << k;
    total += length;
  }
  EXPECT_NEAR(length, 0.3, 1e-12) << "the last segment ends at the exit";
  EXPECT_NEAR(total, 2.3, 1e-12);
  EXPECT_FALSE(path.at(5, t, length)) << "nothing is left after the exit";
  // Resuming after an empty brick left at t = 3.1: segment 2's midpoint is 3.25, the first beyond.
  EXPECT_EQ(path.firstBeyond(3.1), 2);
  EXPECT_EQ(path.firstBeyond(3.25), 2) << "a midpoint on the brick's face is taken";
}

TEST(March, OpacityIsCorrectedForTheSegmentLength) {
  // α' = 1 − (1 − α)^(ℓ / voxel): half a voxel of α = 0.75 is 0.5.
  EXPECT_DOUBLE_EQ(r::correctedOpacity(0.75, -1.0, 0.5, 0.5, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(r::correctedOpacity(0.75, 0.42, 0.5, 0.5, 1.0), 0.42) << "a whole step takes the table's value";
  EXPECT_DOUBLE_EQ(r::correctedOpacity(0.75, 0.42, 0.25, 0.5, 1.0), 1 - std::pow(0.25, 0.25)) << "a short last step does not";
  EXPECT_DOUBLE_EQ(r::correctedOpacity(1.0, 0.42, 0.25, 0.5, 1.0), 1.0) << "opaque stays opaque";
}

TEST(March, CompositingFrontToBackAddsWhatIsStillTransparent) {
  r::Rgba4<double> acc;
  acc.a = 0;
  r::Rgba4<double> red;
  red.r = 0.5, red.a = 0.5;  // premultiplied: full red at half opacity
  EXPECT_DOUBLE_EQ(r::compositeUnder(acc, red), 0.5);
  r::Rgba4<double> green;
  green.g = 0.5, green.a = 0.5;
  EXPECT_DOUBLE_EQ(r::compositeUnder(acc, green), 0.25) << "visibility: behind half of the red";
  EXPECT_DOUBLE_EQ(acc.r, 0.5);
  EXPECT_DOUBLE_EQ(acc.g, 0.25);
  EXPECT_DOUBLE_EQ(acc.a, 0.75);
  r::Rgba4<double> p;
  p.r = 0.2, p.a = 0.4;
  r::rescalePremultiplied(p, 0.4, 0.2);
  EXPECT_DOUBLE_EQ(p.r, 0.1);
  EXPECT_DOUBLE_EQ(p.a, 0.2);
}

TEST(March, ABoxIsClippedOnEveryAxisAndAParallelRayOutsideMissesIt) {
  const double lo[3] = {-0.5, -0.5, -0.5}, hi[3] = {9.5, 4.5, 2.5};
  const double o[3] = {-10.5, 1, 1}, d[3] = {1, 0, 0};
  double t0 = 0, t1 = 0;
  ASSERT_TRUE(r::clipToBox(o, d, lo, hi, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 10.0);
  EXPECT_DOUBLE_EQ(t1, 20.0);
  const double outside[3] = {-10.5, 7, 1};
  EXPECT_FALSE(r::clipToBox(outside, d, lo, hi, t0, t1));
  const double diagonal[3] = {1, 1, 0};
  const double corner[3] = {-2.5, -2.5, 1};
  ASSERT_TRUE(r::clipToBox(corner, diagonal, lo, hi, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 2.0);
  EXPECT_DOUBLE_EQ(t1, 7.0) << "leaves through y = 4.5 first";
}

TEST(March, ARayLeavesItsBrickThroughTheNearestFace) {
  const std::int64_t bricks[3] = {4, 4, 4};
  const double p[3] = {9.0, 3.0, 17.5};
  std::int64_t b[3];
  r::brickOf(p, bricks, 8, b);
  EXPECT_EQ(b[0], 1);
  EXPECT_EQ(b[1], 0);
  EXPECT_EQ(b[2], 2);
  const double o[3] = {9.0, 3.0, 17.5}, d[3] = {0.5, -1, 0};
  EXPECT_DOUBLE_EQ(r::leaveBrick(b, 8, o, d), 3.0) << "y reaches 0 at t = 3 before x reaches 16 at t = 14";
  const double beyond[3] = {100, -3, 1e9};
  r::brickOf(beyond, bricks, 8, b);
  EXPECT_EQ(b[0], 3) << "clamped into the grid";
  EXPECT_EQ(b[1], 0);
  EXPECT_EQ(b[2], 3);
}

TEST(March, TheCellKeepsItsCornerInsideAndInterpolatesLinearFieldsExactly) {
  std::int64_t i0 = 0;
  double f = 0;
  r::cellAxis(4.0, 5u, i0, f);
  EXPECT_EQ(i0, 3) << "on the upper border the cell is one voxel in";
  EXPECT_DOUBLE_EQ(f, 1.0);
  r::cellAxis(-2.0, 5u, i0, f);
  EXPECT_EQ(i0, 0);
  EXPECT_DOUBLE_EQ(f, 0.0);
  r::cellAxis(7.0, 1u, i0, f);
  EXPECT_EQ(i0, 0) << "a single-voxel axis";
  EXPECT_DOUBLE_EQ(f, 0.0);
  EXPECT_TRUE(r::nearestIsUpper(0.5)) << "ties go up";
  EXPECT_FALSE(r::nearestIsUpper(0.4999));
  // f(x, y, z) = 1 + 2x + 3y + 4z over the unit cell.
  double field[8];
  for (int c = 0; c < 8; ++c) field[c] = 1.0 + 2.0 * (c & 1) + 3.0 * ((c >> 1) & 1) + 4.0 * ((c >> 2) & 1);
  EXPECT_DOUBLE_EQ(r::trilinearLerps(field, 0.25, 0.5, 0.75), 1 + 0.5 + 1.5 + 3);
  double total = 0;
  for (int c = 0; c < 8; ++c) total += r::cornerWeight(c, 0.25, 0.5, 0.75);
  EXPECT_DOUBLE_EQ(total, 1.0);
  EXPECT_DOUBLE_EQ(r::cornerWeight(7, 0.25, 0.5, 0.75), 0.25 * 0.5 * 0.75);
}

TEST(March, PhongFacingTheLightIsAmbientPlusDiffusePlusSpecular) {
  using M = lwv::ShadingModel;
  const double n[3] = {0, 0, 2}, toEye[3] = {0, 0, 1};
  r::Rgba4<double> c;
  c.r = 0.5, c.g = 0.2, c.b = 0.1, c.a = 0.6;
  r::phongShade(n, 2.0, toEye, 0.0, 1.0, c);
  EXPECT_DOUBLE_EQ(c.r, 0.5 * (M::ambient + M::diffuse) + M::specular);
  EXPECT_DOUBLE_EQ(c.g, 0.2 * (M::ambient + M::diffuse) + M::specular);
  EXPECT_DOUBLE_EQ(c.a, 0.6) << "no silhouette: the opacity stays";
  // Seen edge-on with a strong silhouette and a steep gradient: darkened and thickened.
  const double side[3] = {1, 0, 0};
  r::Rgba4<double> e;
  e.r = 0.5, e.a = 0.3;
  r::phongShade(n, 2.0, side, 1.0, 1.0, e);
  EXPECT_DOUBLE_EQ(e.r, 0.0) << "n·v = 0 and |∇f| per voxel 2: the edge term is 1, the colour black";
  EXPECT_DOUBLE_EQ(e.a, 0.3 * (1 + M::silhouetteOpacityGain));
  double g[3] = {0, 0, 0}, normal[3], length = 0;
  const double inv[3] = {1, 1, 1};
  EXPECT_FALSE(r::worldNormal(g, inv, normal, length)) << "no gradient, no normal";
  const double h[3] = {3, 0, 4}, half[3] = {0.5, 1, 1};
  ASSERT_TRUE(r::worldNormal(h, half, normal, length));
  EXPECT_DOUBLE_EQ(length, std::sqrt(1.5 * 1.5 + 16));
}

TEST(March, ASphereMapIsReadAtTheEyeSpaceNormalFacingTheViewer) {
  // A 4×4 map: red on the left half, blue on the right, opaque.
  float map[4 * 4 * 4];
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      float* t = map + (y * 4 + x) * 4;
      t[0] = x < 2 ? 1.f : 0.f, t[1] = 0.f, t[2] = x < 2 ? 0.f : 1.f, t[3] = 1.f;
    }
  const double right[3] = {1, 0, 0}, up[3] = {0, 1, 0}, forward[3] = {0, 0, -1};
  const double towardsRight[3] = {0.9, 0, 0.1};  // a normal turned to the right of the view
  double ex = 0, ey = 0;
  r::eyeSpaceNormal(towardsRight, std::sqrt(0.82), right, up, forward, ex, ey);
  EXPECT_GT(ex, 0.9);
  const double away[3] = {-0.9, 0, -0.1};  // the same surface seen from behind: turned to face the viewer
  r::eyeSpaceNormal(away, std::sqrt(0.82), right, up, forward, ex, ey);
  EXPECT_GT(ex, 0.9) << "two-sided";
  r::Rgba4<double> c;
  c.a = 0.5, c.brightness = 0.5;
  r::litSphereShade(towardsRight, std::sqrt(0.82), right, up, forward, map, 4, c);
  EXPECT_DOUBLE_EQ(c.b, 0.5) << "the right half's blue, times the brightness";
  EXPECT_DOUBLE_EQ(c.r, 0.0);
  EXPECT_DOUBLE_EQ(c.a, 0.5);
}

TEST(March, WidgetsBlendOverTheTableEntryAndClassifiedCornersInterpolatePremultiplied) {
  r::Rgba4<double> c;
  c.r = 1, c.a = 0.5, c.corrected = 0.3;
  r::WidgetBlend<double> blend(c);
  const float green[3] = {0, 1, 0};
  EXPECT_FALSE(r::WidgetBlend<double>(c).finish(c)) << "no widget: the entry stays";
  EXPECT_DOUBLE_EQ(c.corrected, 0.3);
  blend.add(1.f, 0.5f, 1.f, green, 1.0);
  ASSERT_TRUE(blend.finish(c));
  EXPECT_DOUBLE_EQ(c.a, 0.75) << "1 − (1 − 0.5)(1 − 0.5)";
  EXPECT_DOUBLE_EQ(c.r, 0.5);
  EXPECT_DOUBLE_EQ(c.g, 0.5);
  EXPECT_LT(c.corrected, 0) << "the table's pre-corrected opacity no longer applies";

  r::Rgba4<double> sum;
  sum.corrected = 0;
  r::Rgba4<double> opaqueRed, clear;
  opaqueRed.r = 1, opaqueRed.a = 1, opaqueRed.corrected = 1;
  clear.g = 1, clear.a = 0, clear.corrected = 0;
  r::addCorner(sum, opaqueRed, 0.25);
  r::addCorner(sum, clear, 0.75);
  r::finishCorners(sum);
  EXPECT_DOUBLE_EQ(sum.a, 0.25);
  EXPECT_DOUBLE_EQ(sum.r, 1.0) << "a transparent corner adds no colour";
  EXPECT_DOUBLE_EQ(sum.g, 0.0);
  EXPECT_DOUBLE_EQ(sum.corrected, 0.25);
  r::Rgba4<double> unknown;
  unknown.a = 0.5, unknown.corrected = -1;
  r::addCorner(sum, unknown, 0.5);
  EXPECT_LT(sum.corrected, 0) << "known only if every corner's is";
}

TEST(March, UpscalingIsBilinearOnTheSmallImagesPixelCentres) {
  // 3×2 → 7×5 (ratios that are not whole): each output pixel the bilinear blend of the four small
  // pixels around its centre mapped back, clamped at the borders — written out per pixel here.
  lwv::Image small(3, 2);
  for (std::size_t i = 0; i < small.rgba.size(); ++i) small.rgba[i] = static_cast<float>((i * 37) % 11) / 10.f;
  const lwv::Viewport to{7, 5};
  const lwv::Image big = r::upscale(small, to);
  ASSERT_EQ(big.width, 7u);
  ASSERT_EQ(big.height, 5u);
  for (std::uint32_t y = 0; y < 5; ++y)
    for (std::uint32_t x = 0; x < 7; ++x) {
      const double fx = std::clamp((x + 0.5) * 3.0 / 7.0 - 0.5, 0.0, 2.0), fy = std::clamp((y + 0.5) * 2.0 / 5.0 - 0.5, 0.0, 1.0);
      const auto x0 = static_cast<std::uint32_t>(fx), y0 = static_cast<std::uint32_t>(fy);
      const std::uint32_t x1 = std::min(x0 + 1, 2u), y1 = std::min(y0 + 1, 1u);
      const double ax = fx - x0, ay = fy - y0;
      for (int c = 0; c < 4; ++c) {
        const double want = (1 - ay) * ((1 - ax) * small.pixel(x0, y0)[c] + ax * small.pixel(x1, y0)[c]) +
                            ay * ((1 - ax) * small.pixel(x0, y1)[c] + ax * small.pixel(x1, y1)[c]);
        ASSERT_EQ(big.pixel(x, y)[c], static_cast<float>(want)) << x << "," << y << " channel " << c;
      }
    }
  EXPECT_EQ(big.pixel(0, 0)[0], small.pixel(0, 0)[0]) << "the corner's centre maps inside the first pixel: clamped";
}
