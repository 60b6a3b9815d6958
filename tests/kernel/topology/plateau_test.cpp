// Plateaus ordered by geometry (plateau_order.hpp), their blobs as branches (plateau_blobs.hpp),
// and the measures that rank features above specks (simplification.hpp): on synthetic volumes
// whose features are known voxel by voxel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "bundle/bundle.hpp"
#include "feature_scenes.hpp"
#include "topology/neighbourhood_scan.hpp"
#include "topology/parallel.hpp"
#include "topology/plateau_order.hpp"
#include "topology/topology.hpp"

using namespace lwv::kernel;
using namespace lwv::kernel::topology;

namespace {

// Of the voxels of feature `f`: how many carry each label.
std::map<lwv::BranchId, std::size_t> labelsOf(const Bundle& b, const std::vector<std::uint8_t>& feature, std::uint8_t f) {
  std::map<lwv::BranchId, std::size_t> count;
  for (std::size_t i = 0; i < feature.size(); ++i)
    if (feature[i] == f) ++count[b.labels[i]];
  return count;
}

std::size_t voxelsOf(const std::vector<std::uint8_t>& feature, std::uint8_t f) {
  return static_cast<std::size_t>(std::count(feature.begin(), feature.end(), f));
}

// The label that holds most of feature f.
lwv::BranchId mainLabel(const Bundle& b, const std::vector<std::uint8_t>& feature, std::uint8_t f) {
  const auto count = labelsOf(b, feature, f);
  return std::max_element(count.begin(), count.end(), [](auto& x, auto& y) { return x.second < y.second; })->first;
}

double shareOf(const Bundle& b, const std::vector<std::uint8_t>& feature, std::uint8_t f, lwv::BranchId label) {
  const auto count = labelsOf(b, feature, f);
  const auto it = count.find(label);
  return it == count.end() ? 0.0 : static_cast<double>(it->second) / static_cast<double>(voxelsOf(feature, f));
}

Bundle bundleOf(const lwv::test::FeatureScene& scene, SimplifyParams params = {}, Ties ties = Ties::Geometry) {
  return makeBundle(scene.volume, "scene", params, {}, nullptr, ties);
}

}  // namespace

TEST(PlateauOrder, ABallsCentreIsItsHighestVoxelAndDepthGrowsInwards) {
  const lwv::Dims dims{21, 21, 21};
  std::vector<double> values(lwv::voxelCount(dims), 10.0);
  for (std::uint32_t z = 0; z < 21; ++z)
    for (std::uint32_t y = 0; y < 21; ++y)
      for (std::uint32_t x = 0; x < 21; ++x)
        if (std::hypot(x - 10.0, y - 10.0, z - 10.0) <= 8.0) values[lwv::voxelIndex(dims, x, y, z)] = 200.0;
  const Volume v = makeVolume(dims, lwv::ScalarType::UInt8, values);
  const PlateauOrder order = orderPlateaus(Grid(dims), v.view(), v.spacing);
  ASSERT_TRUE(order.refined());
  const std::size_t centre = lwv::voxelIndex(dims, 10, 10, 10);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (i != centre && values[i] == 200.0) {
      ASSERT_LT(order.key(i), order.key(centre)) << "voxel " << i;
    }
  // The centre lies about 8 voxels deep (the nearest lower voxel is 9 away: depth to its centre − 1).
  EXPECT_NEAR(order.depthOf(order.key(centre)), 8.0, 1.01);
  // A voxel halfway out lies half as deep; the background (a plateau with nothing below it)
  // keeps the index order.
  EXPECT_NEAR(order.depthOf(order.key(lwv::voxelIndex(dims, 14, 10, 10))), 4.0, 1.01);
  EXPECT_EQ(order.key(0), order.key(lwv::voxelIndex(dims, 10, 10, 1)));
  EXPECT_EQ(order.depthOf(order.key(0)), 0.0);
}

TEST(PlateauOrder, LeavesVolumesWithoutTiesAlone) {
  std::vector<double> values(5 * 4 * 3);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<double>(i);
  const Volume v = makeVolume({5, 4, 3}, lwv::ScalarType::UInt8, values);
  EXPECT_FALSE(orderPlateaus(Grid(v.dims), v.view(), v.spacing).refined());
}

// The scan's lanes over refined keys (16-bit for bytes, 32-bit for wider values) agree with the
// scan one voxel at a time.
TEST(PlateauOrder, RefinedKeysScanInLanesAsOneAtATime) {
  const auto scene = lwv::test::saturatedTubeTreeWithBall(4, {40, 36, 30}, 2.5, 6.0, 10);
  std::vector<double> wide(scene.volume.size());
  for (std::size_t i = 0; i < wide.size(); ++i) wide[i] = scene.volume.view().valueAt(i) * 200.0;
  for (const Volume& v : {scene.volume, makeVolume(scene.volume.dims, lwv::ScalarType::UInt16, wide)}) {
    const Grid grid(v.dims);
    const PlateauOrder order = orderPlateaus(grid, v.view(), v.spacing);
    ASSERT_TRUE(order.refined());
    EXPECT_EQ(order.keys16.empty(), v.type != lwv::ScalarType::UInt8) << "bytes take 16-bit keys";
    const OrderKeys keys(v.view(), order.keys.empty() ? nullptr : order.keys.data(),
                         order.keys16.empty() ? nullptr : order.keys16.data());
    const NeighbourhoodScan many = scanNeighbourhoods(grid, keys, true), one = scanNeighbourhoods(grid, keys, false);
    EXPECT_EQ(many.step, one.step);
    EXPECT_EQ(many.candidates, one.candidates);
    EXPECT_EQ(many.links, one.links);
  }
}

// The depth passes run as a wavefront over the cores: every thread count must give the keys one
// raster pass gives, on bytes and on 16-bit values, and on grids one or two voxels wide.
TEST(PlateauOrder, TheKeysAreTheSameOnOneThreadAndOnMany) {
  const auto scene = lwv::test::saturatedTubeTreeWithBall(4, {40, 36, 30}, 2.5, 6.0, 10);
  std::vector<double> wide(scene.volume.size());
  for (std::size_t i = 0; i < wide.size(); ++i) wide[i] = scene.volume.view().valueAt(i) * 200.0;
  std::vector<Volume> volumes{scene.volume, makeVolume(scene.volume.dims, lwv::ScalarType::UInt16, wide)};
  for (const lwv::Dims thin : {lwv::Dims{1, 20, 20}, lwv::Dims{2, 20, 20}, lwv::Dims{20, 2, 20}}) {
    std::vector<double> v(lwv::voxelCount(thin));  // a plateau of 200 in the middle, ramps around it along the long axes
    for (std::uint32_t z = 0; z < thin[2]; ++z)
      for (std::uint32_t y = 0; y < thin[1]; ++y)
        for (std::uint32_t x = 0; x < thin[0]; ++x) {
          const std::array<std::uint32_t, 3> c{x, y, z};
          double fromBorder = 1e9;
          for (int a = 0; a < 3; ++a)
            if (thin[a] > 2) fromBorder = std::min({fromBorder, c[a] + 1.0, thin[a] - c[a] * 1.0});
          v[lwv::voxelIndex(thin, x, y, z)] = std::min(200.0, 40.0 * fromBorder);
        }
    volumes.push_back(makeVolume(thin, lwv::ScalarType::UInt8, v));
  }
  const unsigned before = topologyThreadLimit();
  for (const Volume& v : volumes) {
    const Grid grid(v.dims);
    topologyThreadLimit() = 1;
    const PlateauOrder one = orderPlateaus(grid, v.view(), v.spacing);
    topologyThreadLimit() = 16;
    const PlateauOrder many = orderPlateaus(grid, v.view(), v.spacing);
    ASSERT_TRUE(one.refined()) << v.dims[0] << "×" << v.dims[1] << "×" << v.dims[2];
    EXPECT_TRUE(std::equal(one.keys.begin(), one.keys.end(), many.keys.begin(), many.keys.end()));
    EXPECT_TRUE(std::equal(one.keys16.begin(), one.keys16.end(), many.keys16.begin(), many.keys16.end()));
    // And the plateau's middle lies deeper than its rim: the passes reached it.
    double deepest = 0;
    for (Vertex i = 0; i < v.size(); ++i) deepest = std::max(deepest, one.depthOf(one.key(i)));
    EXPECT_GT(deepest, 0.0);
  }
  topologyThreadLimit() = before;
}

// The angiography's failure: vessels and aneurism both saturated, one plateau. By index the ball
// has no branch of its own; by depth it has, and it holds the ball and little of the tree.
TEST(PlateauBlobs, ASaturatedBallOnASaturatedTubeIsABranchOfItsOwn) {
  const auto scene = lwv::test::saturatedTubeTreeWithBall();
  const Bundle byIndex = bundleOf(scene, {}, Ties::Index);
  EXPECT_EQ(mainLabel(byIndex, scene.feature, 1), mainLabel(byIndex, scene.feature, 2))
      << "ties by index cannot tell the ball from its tube (the defect this order fixes)";

  const Bundle b = bundleOf(scene);
  const lwv::BranchId ball = mainLabel(b, scene.feature, 1), tree = mainLabel(b, scene.feature, 2);
  EXPECT_NE(ball, tree);
  EXPECT_GE(shareOf(b, scene.feature, 1, ball), 0.9) << "of the ball's voxels";
  EXPECT_LE(shareOf(b, scene.feature, 2, ball), 0.1) << "of the tree's voxels";
  EXPECT_GT(b.measures[ball].depth, 2.0);
  EXPECT_EQ(b.branches[ball].persistence, 0.0) << "a blob of the plateau: its neck is saturated too";
}

TEST(PlateauBlobs, BlobsTouchingAtANeckAreTwoBranches) {
  const auto scene = lwv::test::blobsTouchingAtANeck();
  const Bundle b = bundleOf(scene);
  const lwv::BranchId one = mainLabel(b, scene.feature, 1), two = mainLabel(b, scene.feature, 2);
  EXPECT_NE(one, two);
  EXPECT_GE(shareOf(b, scene.feature, 1, one), 0.9);
  EXPECT_GE(shareOf(b, scene.feature, 2, two), 0.9);
  EXPECT_LE(shareOf(b, scene.feature, 2, one), 0.1);
}

// Specks merge only at the background: their persistence is the whole range. By hypervolume
// (the default) and by volume they rank below the ball (the first branch after the root: ids go
// by importance); by persistence they outrank it. Noise never counts on its own, nor a plateau
// piece cut by the tie-break alone.
TEST(Simplification, SpecksNeverOutrankFeaturesAndZeroPersistencePiecesAreNotKept) {
  const auto scene = lwv::test::saturatedTubeTreeWithBall(5, {72, 72, 48}, 2.5, 7.0, 60);
  EXPECT_EQ(mainLabel(bundleOf(scene, {8, 0.0, Measure::Volume}), scene.feature, 1), 1u) << "by volume";
  const Bundle b = bundleOf(scene, {8, 0.0, Measure::Hypervolume});
  EXPECT_EQ(mainLabel(b, scene.feature, 1), 1u) << "by hypervolume";
  for (const auto& branch : b.branches) EXPECT_TRUE(b.measures[branch.id].significant) << "branch " << branch.id;
  EXPECT_NEAR(b.noiseFloor, 3 * 6.0, 3.0) << "three noise levels of the scene's σ = 6";
  const Bundle byPersistence = bundleOf(scene, {8, 0.0, Measure::Persistence});
  EXPECT_EQ(shareOf(byPersistence, scene.feature, 1, 1), 0.0) << "by persistence a speck comes first";
}

// Each full branch's hypervolume against one summed voxel by voxel here.
TEST(Simplification, HypervolumeIsTheIntegralAboveTheSaddleOverTheRegion) {
  const auto scene = lwv::test::saturatedTubeTreeWithBall(6, {30, 28, 24}, 2.0, 5.0, 10);
  const Topology t = computeTopology(scene.volume);
  const auto view = scene.volume.view();
  std::vector<double> sum(t.decomposition.branches.size(), 0.0);
  for (std::uint32_t v = 0; v < view.size(); ++v) {
    const std::uint32_t b = t.decomposition.segmentBranch[t.voxelSegment[v]];
    sum[b] += std::abs(view.valueAt(v) - view.valueAt(t.decomposition.branches[b].saddle));
  }
  for (std::size_t b = 0; b < sum.size(); ++b) EXPECT_NEAR(t.decomposition.branches[b].hypervolume, sum[b], 1e-6) << b;
}
