// The 3-D SUSAN field against its definition, on analytic shapes, and the 2-D histograms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "features/histogram2d.hpp"
#include "features/susan.hpp"
#include "temp_dir.hpp"

using namespace lwv::kernel;

namespace {

Volume noisyBlobs(lwv::ScalarType type, lwv::Dims dims = {14, 13, 12}) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 6.0);
  std::vector<double> v(lwv::voxelCount(dims));
  for (std::uint32_t z = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x) {
        const double r = std::hypot(x - 6.0, y - 6.5, z - 5.0);
        v[lwv::voxelIndex(dims, x, y, z)] = std::clamp((r < 4 ? 180.0 : 40.0) + noise(rng), 0.0, 255.0);
      }
  return makeVolume(dims, type, v);
}

// A solid sphere of radius R (value 200 in, 20 out) in a cube of side n.
Volume sphere(std::uint32_t n, double R) {
  const lwv::Dims dims{n, n, n};
  std::vector<double> v(lwv::voxelCount(dims));
  const double c = (n - 1) / 2.0;
  for (std::uint32_t z = 0; z < n; ++z)
    for (std::uint32_t y = 0; y < n; ++y)
      for (std::uint32_t x = 0; x < n; ++x) v[lwv::voxelIndex(dims, x, y, z)] = std::hypot(x - c, y - c, z - c) < R ? 200.0 : 20.0;
  return makeVolume(dims, lwv::ScalarType::UInt8, v);
}

}  // namespace

TEST(Susan, TheMaskIsTheBallOfRadiusDelta) {
  EXPECT_EQ(susanMask(4.0).size(), 251u) << "the paper's 251-voxel mask";
  EXPECT_EQ(susanMask(2.0).size(), 27u);
  EXPECT_EQ(susanMask(1.0).size(), 1u) << "|d| < 1: the nucleus alone";
}

TEST(Susan, TheFastFieldMatchesTheDefinitionVoxelForVoxel) {
  for (auto type : {lwv::ScalarType::UInt8, lwv::ScalarType::Float32, lwv::ScalarType::UInt16})
    for (double radius : {2.0, 3.0}) {
      const Volume volume = noisyBlobs(type);
      const SusanParams p{radius, 10.0, 0.75};
      const SusanField field = computeSusan(volume, p, 2);
      ASSERT_EQ(field.response.size(), volume.size());
      EXPECT_DOUBLE_EQ(field.maxResponse, 0.75 * static_cast<double>(susanMask(radius).size()));
      int worst = 0;
      for (std::uint32_t z = 0; z < volume.dims[2]; ++z)
        for (std::uint32_t y = 0; y < volume.dims[1]; ++y)
          for (std::uint32_t x = 0; x < volume.dims[0]; ++x) {
            const double direct = susanResponseAt(volume, p, x, y, z);
            const int expected = static_cast<int>(std::lround(direct / field.maxResponse * 255.0));
            worst = std::max(worst, std::abs(expected - field.response[lwv::voxelIndex(volume.dims, x, y, z)]));
          }
      EXPECT_LE(worst, 1) << "type " << lwv::toString(type) << " radius " << radius << ": within one quantization step";
    }
}

TEST(Susan, ASpheresResponsePeaksOnItsSurfaceAndIsZeroInsideAndFarOutside) {
  const double R = 8.0;
  const Volume volume = sphere(32, R);
  const SusanParams p{3.0, 10.0, 0.75};
  const SusanField field = computeSusan(volume, p);
  const double c = 15.5;
  double inside = 0, outside = 0, surface = 0;
  for (std::uint32_t z = 3; z < 29; ++z)
    for (std::uint32_t y = 3; y < 29; ++y)
      for (std::uint32_t x = 3; x < 29; ++x) {
        const double r = std::hypot(x - c, y - c, z - c);
        const double e = field.response[lwv::voxelIndex(volume.dims, x, y, z)];
        if (r < R - 3.5) inside = std::max(inside, e);
        else if (r > R + 3.5) outside = std::max(outside, e);
        else if (std::abs(r - R) < 1.0) surface = std::max(surface, e);
      }
  EXPECT_EQ(inside, 0.0) << "homogeneous inside: the USAN fills the mask";
  EXPECT_EQ(outside, 0.0) << "homogeneous outside";
  EXPECT_GT(surface, 0.2 * 255) << "the edge responds";
  // Along a radius, the largest response lies within a voxel of the surface.
  double bestR = 0, best = -1;
  for (std::uint32_t x = 16; x < 29; ++x) {
    const double e = field.response[lwv::voxelIndex(volume.dims, x, 16, 16)];
    if (e > best) best = e, bestR = std::hypot(x - c, 16 - c, 16 - c);
  }
  EXPECT_NEAR(bestR, R, 1.5);
}

TEST(Susan, BorderVoxelsTakeTheLargestResponseAsThePaperSays) {
  const Volume volume = sphere(16, 4);
  const SusanField field = computeSusan(volume, {4.0, 10.0, 0.75});
  EXPECT_EQ(field.response[lwv::voxelIndex(volume.dims, 0, 8, 8)], 255) << "num = 0 at the border";
  EXPECT_EQ(field.response[lwv::voxelIndex(volume.dims, 2, 8, 8)], 255) << "the mask (reach 3) leaves the grid";
  EXPECT_NE(field.response[lwv::voxelIndex(volume.dims, 3, 8, 8)], 255);
  const SusanField tiny = computeSusan(makeVolume({2, 2, 2}, lwv::ScalarType::UInt8, std::vector<double>(8, 5.0)), {2.0, 10.0, 0.75});
  for (auto r : tiny.response) EXPECT_EQ(r, 255) << "a grid smaller than the mask is all border";
}

TEST(Susan, ConstantAndExtremeVolumesAndBadParameters) {
  const Volume constant = makeVolume({9, 9, 9}, lwv::ScalarType::Float32, std::vector<double>(729, 3.25));
  const SusanField f = computeSusan(constant, {2.0, 10.0, 0.75});
  EXPECT_EQ(f.response[lwv::voxelIndex(constant.dims, 4, 4, 4)], 0) << "no edge anywhere inside";
  std::vector<double> extremes(729, -3.0e38);
  extremes[364] = 3.0e38;
  const SusanField g = computeSusan(makeVolume({9, 9, 9}, lwv::ScalarType::Float32, extremes), {2.0, 10.0, 0.75});
  EXPECT_GT(g.response[364], 0) << "an isolated extreme voxel is an edge";
  EXPECT_THROW(computeSusan(constant, {0.5, 10.0, 0.75}), InputError);
  EXPECT_THROW(computeSusan(constant, {2.0, 0.0, 0.75}), InputError);
  EXPECT_THROW(computeSusan(constant, {2.0, 10.0, 1.5}), InputError);
}

TEST(Histogram2D, CountsEveryVoxelOnceWithZeroResponseInRowZero) {
  const Volume volume = sphere(24, 6);
  const SusanField field = computeSusan(volume, {2.0, 10.0, 0.75});
  const auto h = histogram2d(volume, susanFeature(field), FeatureSpace::IntensitySusan);
  std::uint64_t total = 0, rowZero = 0;
  for (int r = 0; r < 256; ++r)
    for (int c = 0; c < 256; ++c) total += h.at(r, c), rowZero += r == 0 ? h.at(r, c) : 0;
  EXPECT_EQ(total, volume.size());
  std::uint64_t zero = 0;
  for (auto v : field.response) zero += v == 0;
  EXPECT_EQ(rowZero, zero);
  EXPECT_GT(h.at(0, 0), 0u) << "the homogeneous outside: lowest intensity, no response";
  EXPECT_GT(h.at(0, 255), 0u) << "the homogeneous inside: highest intensity, no response";
  const auto g = histogram2d(volume, gradientMagnitude(volume), FeatureSpace::IntensityGradient);
  EXPECT_GT(g.at(0, 0), 0u) << "no gradient away from the surface";
  EXPECT_GT(g.yMax, 0.0);
  const auto image = histogramImage(h);
  EXPECT_EQ(image.width, 256u);
  EXPECT_FLOAT_EQ(image.pixel(255, 255)[0], 1.f) << "row 0 at the bottom; the fullest bin outside the background is white";
  ASSERT_TRUE(h.isBackground(0)) << "the outside fills the grid's border";
  EXPECT_LT(image.pixel(0, 255)[0], image.pixel(0, 255)[2]) << "the background's columns are tinted";
}

TEST(Histogram2D, TheBorderVoxelsLeaveTheIsSpaceAndTheBackgroundDoesNotSetTheScale) {
  const Volume volume = sphere(24, 6);
  const SusanField field = computeSusan(volume, {2.0, 10.0, 0.75});
  const int reach = susanReach(2.0);
  EXPECT_EQ(reach, 1) << "δ = 2: offsets with |d| < 2 reach one voxel";
  EXPECT_EQ(susanReach(4.0), 3);
  const auto all = histogram2d(volume, susanFeature(field), FeatureSpace::IntensitySusan);
  HistogramMask inside;
  inside.borderReach = reach;
  const auto h = histogram2d(volume, susanFeature(field), FeatureSpace::IntensitySusan, inside);
  std::uint64_t topAll = 0, top = 0, total = 0;
  for (int c = 0; c < 256; ++c) topAll += all.at(255, c), top += h.at(255, c);
  for (auto n : h.counts) total += n;
  EXPECT_GE(topAll, 24u * 24 * 24 - 22u * 22 * 22) << "the defect: the border voxels fill the top row";
  EXPECT_EQ(top, 0u) << "no border voxel left, and nothing inside has the largest response";
  EXPECT_EQ(h.excludedBorder, 24u * 24 * 24 - 22u * 22 * 22);
  EXPECT_EQ(total + h.excludedBorder, volume.size());
  const auto plot = histogramPlot(h, "SUSAN response");
  EXPECT_GT(plot.width, 256u);
  EXPECT_GT(plot.height, 256u);
  int dark = 0;  // ticks and numbers under the axis
  for (std::uint32_t y = plot.height - 50; y < plot.height; ++y)
    for (std::uint32_t x = 0; x < plot.width; ++x) dark += plot.pixel(x, y)[0] < 0.5f ? 1 : 0;
  EXPECT_GT(dark, 100);
}

TEST(Histogram2D, ABinOfOneVoxelShowsAndBranchesMask) {
  // A big background and a few voxels of one other value: the few still read on black.
  std::vector<double> values(20 * 20 * 20, 10.0);
  for (int i = 0; i < 5; ++i) values[static_cast<std::size_t>(4000 + i)] = 200.0;
  const Volume volume = makeVolume({20, 20, 20}, lwv::ScalarType::UInt8, values);
  const auto g = gradientMagnitude(volume);
  const auto h = histogram2d(volume, g, FeatureSpace::IntensityGradient);
  const auto image = histogramImage(h);
  float brightest = 0;
  for (std::uint32_t y = 0; y < 256; ++y) brightest = std::max(brightest, image.pixel(255, y)[0]);
  EXPECT_FLOAT_EQ(brightest, 1.f) << "the fullest bin outside the background, not the background, is white";
  std::vector<lwv::BranchId> labels(values.size(), 0);
  for (int i = 0; i < 5; ++i) labels[static_cast<std::size_t>(4000 + i)] = 1;
  HistogramMask one;
  one.labels = &labels, one.branches = {1};
  const auto masked = histogram2d(volume, g, FeatureSpace::IntensityGradient, one);
  std::uint64_t total = 0;
  for (auto n : masked.counts) total += n;
  EXPECT_EQ(total, 5u);
  EXPECT_EQ(masked.excludedBranches, values.size() - 5);
}

TEST(Histogram2D, TheSusanFieldRoundTripsThroughTheBundle) {
  lwv::test::TempDir dir;
  Bundle b = makeBundle(sphere(12, 3), "sphere", {4, 0.0, topology::Measure::Persistence});
  writeBundle(b, dir / "plain.lwv");
  EXPECT_FALSE(readBundle(dir / "plain.lwv").susan) << "computed only when asked for";
  b.susan = computeSusan(b.volume, {2.0, 12.0, 0.5});
  writeBundle(b, dir / "susan.lwv");
  const Bundle back = readBundle(dir / "susan.lwv");
  ASSERT_TRUE(back.susan);
  EXPECT_TRUE(back.susan->params == b.susan->params);
  EXPECT_EQ(back.susan->response, b.susan->response);
  EXPECT_DOUBLE_EQ(back.susan->maxResponse, b.susan->maxResponse);
}
