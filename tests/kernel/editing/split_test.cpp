// Splits without a renderer: the 3-D cut of a branch's voxels along a knife (analytic cases), the
// scene that applies and unapplies splits exactly, and the document's undo of a split (rows,
// sets, styles).
#include <gtest/gtest.h>

#include <algorithm>

#include "bundle/bundle.hpp"
#include "editing/edit_document.hpp"
#include "render/split_scene.hpp"
#include "editing/splits/branch_cut.hpp"
#include "core/volume/volume.hpp"

using namespace lwv::kernel;

namespace {

struct Grid {
  lwv::Dims dims;
  std::vector<lwv::BranchId> labels;
  lwv::LabelView view() const { return {dims, labels.data()}; }
  std::uint64_t at(std::uint64_t x, std::uint64_t y, std::uint64_t z) const { return lwv::voxelIndex(dims, x, y, z); }
  std::array<std::uint64_t, 3> xyz(std::uint64_t v) const { return {v % dims[0], (v / dims[0]) % dims[1], v / (std::uint64_t{dims[0]} * dims[1])}; }
};

/// A bar of branch 1 along x (x 2..29, y and z 2..5) in a grid of branch 0.
Grid bar() {
  Grid g{{32, 8, 8}, {}};
  g.labels.assign(lwv::voxelCount(g.dims), 0);
  for (std::uint32_t z = 2; z <= 5; ++z)
    for (std::uint32_t y = 2; y <= 5; ++y)
      for (std::uint32_t x = 2; x <= 29; ++x) g.labels[g.at(x, y, z)] = 1;
  return g;
}

std::vector<std::uint64_t> planeOf(const Grid& g, std::uint32_t x, lwv::BranchId branch) {
  std::vector<std::uint64_t> knife;
  for (std::uint64_t v = 0; v < g.labels.size(); ++v)
    if (g.labels[v] == branch && g.xyz(v)[0] == x) knife.push_back(v);
  return knife;
}

/// Values equal to the labels: the cut's value ranges have something to read.
Volume valuesOf(const Grid& g) { return makeVolume(g.dims, lwv::ScalarType::UInt8, std::vector<double>(g.labels.begin(), g.labels.end())); }

std::size_t countAt(const Grid& g, const std::vector<std::uint64_t>& voxels, std::uint32_t x0, std::uint32_t x1) {
  return static_cast<std::size_t>(std::count_if(voxels.begin(), voxels.end(), [&](auto v) { return g.xyz(v)[0] >= x0 && g.xyz(v)[0] <= x1; }));
}

TEST(BranchCut, APlaneAcrossABarCutsItWhereTheKnifeIs) {
  const Grid g = bar();
  const auto knife = planeOf(g, 12, 1);
  auto side = [&](std::uint64_t v) { return g.xyz(v)[0] >= 12 ? 1 : -1; };
  // x 2..11 on one side, 12..29 (the knife on its own side) on the other: 10 and 18 columns of 16.
  // The shorter side is closed off first and moves.
  const auto values = valuesOf(g);
  const auto cut = cutBranch({g.view(), 1, values.view(), {}}, knife, side);
  EXPECT_EQ(cut.movingSide, -1);
  EXPECT_TRUE(cut.through);
  ASSERT_EQ(cut.moving.size(), 10u * 16u);
  EXPECT_EQ(countAt(g, cut.moving, 2, 11), 10u * 16u);
  EXPECT_TRUE(std::is_sorted(cut.moving.begin(), cut.moving.end()));
  EXPECT_EQ(cut.kept, 18u * 16u);
  // The voxel to keep (the branch's extremum) on the short side: the long side moves instead.
  const auto kept = cutBranch({g.view(), 1, values.view(), {}}, knife, side, g.at(5, 3, 3));
  EXPECT_EQ(kept.movingSide, 1);
  ASSERT_EQ(kept.moving.size(), 18u * 16u);
  EXPECT_EQ(countAt(g, kept.moving, 12, 29), 18u * 16u);
  EXPECT_EQ(kept.kept, 10u * 16u);
}

TEST(BranchCut, AKnifeThatDoesNotCutThroughLetsTheSidesMeetHalfway) {
  // A ring (the outline of a rectangle) cut at one point of its upper side: the two sides grow
  // around it in opposite directions and meet opposite the knife, at equal path length.
  Grid g{{32, 16, 3}, {}};
  g.labels.assign(lwv::voxelCount(g.dims), 0);
  for (std::uint32_t x = 1; x <= 29; ++x) g.labels[g.at(x, 2, 1)] = g.labels[g.at(x, 12, 1)] = 1;
  for (std::uint32_t y = 2; y <= 12; ++y) g.labels[g.at(1, y, 1)] = g.labels[g.at(29, y, 1)] = 1;
  const std::vector<std::uint64_t> knife{g.at(15, 12, 1)};
  const auto values = valuesOf(g);
  const auto cut = cutBranch({g.view(), 1, values.view(), {}}, knife, [&](std::uint64_t v) { return g.xyz(v)[0] >= 15 ? 1 : -1; });
  const std::size_t ring = 29u * 2 + 9u * 2;
  EXPECT_FALSE(cut.through);
  EXPECT_EQ(cut.moving.size() + cut.kept, ring);
  EXPECT_GE(cut.moving.size(), ring / 2 - 1);
  EXPECT_LE(cut.moving.size(), ring / 2 + 1);
  const bool left = cut.movingSide < 0;  // the moving half holds the side of the ring it started on
  EXPECT_EQ(std::binary_search(cut.moving.begin(), cut.moving.end(), g.at(1, 7, 1)), left);
  EXPECT_EQ(std::binary_search(cut.moving.begin(), cut.moving.end(), g.at(29, 7, 1)), !left);
}

TEST(BranchCut, PartsConnectedToNeitherSideStay) {
  Grid g = bar();
  g.labels[g.at(30, 7, 7)] = 1;  // a stray voxel of the branch, away from the bar
  const auto values = valuesOf(g);
  const auto cut = cutBranch({g.view(), 1, values.view(), {}}, planeOf(g, 12, 1), [&](std::uint64_t v) { return g.xyz(v)[0] >= 12 ? 1 : -1; });
  EXPECT_EQ(cut.moving.size(), 10u * 16u);
  EXPECT_EQ(cut.kept, 18u * 16u + 1u);
  EXPECT_FALSE(std::binary_search(cut.moving.begin(), cut.moving.end(), g.at(30, 7, 7)));
}

TEST(BranchCut, OnlyTheRegionsValuesAreCut) {
  // Values rise along x; the region is the branch's voxels of normalized value ≥ 0.5 (its visible
  // part): the bar's half with x ≥ 16. The rest of the branch never moves, and its values count in
  // the range of what stays.
  const Grid g = bar();
  std::vector<double> values(g.labels.size());
  for (std::uint64_t v = 0; v < values.size(); ++v) values[v] = static_cast<double>(g.xyz(v)[0]);
  const auto volume = makeVolume(g.dims, lwv::ScalarType::UInt8, values);
  CutRegion region{g.view(), 1, volume.view(), std::vector<bool>(256, false)};
  for (std::size_t b = 128; b < 256; ++b) region.bins[b] = true;
  const auto cut = cutBranch(region, planeOf(g, 20, 1), [&](std::uint64_t v) { return g.xyz(v)[0] >= 20 ? 1 : -1; });
  ASSERT_EQ(cut.moving.size(), 4u * 16u);  // x 16..19, closed off first
  EXPECT_EQ(countAt(g, cut.moving, 16, 19), 4u * 16u);
  EXPECT_EQ(cut.kept, 24u * 16u);  // x 2..15 outside the region, 20..29 the other side
  EXPECT_EQ(cut.keptMin, 2.0);
  EXPECT_EQ(cut.keptMax, 29.0);
}

TEST(BranchCut, AnEmptyKnifeOrAnEmptySideCutsNothing) {
  const Grid g = bar();
  const auto values = valuesOf(g);
  const auto none = cutBranch({g.view(), 1, values.view(), {}}, {}, [](std::uint64_t) { return 1; });
  EXPECT_TRUE(none.moving.empty());
  EXPECT_EQ(none.movingSide, 0);
  EXPECT_EQ(none.kept, 28u * 16u);
  // A knife at the bar's end with everything on one side of it: no second side, nothing moves.
  const auto oneSided = cutBranch({g.view(), 1, values.view(), {}}, planeOf(g, 2, 1), [](std::uint64_t) { return 1; });
  EXPECT_TRUE(oneSided.moving.empty());
}

/// A bundle of the bar grid: labels and two branches, enough for a scene.
Bundle barBundle() {
  const Grid g = bar();
  Bundle b;
  b.volume = makeVolume(g.dims, lwv::ScalarType::UInt8, std::vector<double>(g.labels.begin(), g.labels.end()));
  b.labels = g.labels;
  b.branches.resize(2);
  b.branches[0].id = 0;
  b.branches[1].id = 1;
  b.branches[1].voxels = 28 * 16;
  return b;
}

std::shared_ptr<BranchSplit> splitOf(const Bundle& b, lwv::BranchId from, lwv::BranchId to, std::vector<std::uint64_t> voxels) {
  auto s = std::make_shared<BranchSplit>();
  s->from = from, s->to = to, s->voxels = std::move(voxels);
  s->fromBefore = b.branches[from];
  s->fromAfter = s->fromBefore;
  s->fromAfter.voxels -= s->voxels.size();
  s->created.id = to, s->created.parent = from, s->created.voxels = s->voxels.size();
  return s;
}

TEST(SplitScene, AppliesAndUnappliesSplitsExactly) {
  const Bundle bundle = barBundle();
  const Grid g = bar();
  SplitScene scene(bundle);
  EXPECT_EQ(scene.labels().data, bundle.labels.data());  // no copy until a split arrives
  const auto values = valuesOf(g);
  const auto cut = cutBranch({g.view(), 1, values.view(), {}}, planeOf(g, 12, 1), [&](std::uint64_t v) { return g.xyz(v)[0] >= 12 ? 1 : -1; });
  const SplitLog one{splitOf(bundle, 1, 2, cut.moving)};
  EXPECT_TRUE(scene.sync(one));
  EXPECT_FALSE(scene.sync(one));
  ASSERT_EQ(scene.branches().size(), 3u);
  EXPECT_EQ(scene.branches()[1].voxels, 18u * 16u);
  EXPECT_EQ(scene.labels().data[g.at(5, 3, 3)], 2);
  EXPECT_EQ(scene.labels().data[g.at(20, 3, 3)], 1);
  // A second split of the new branch, then back to one split, then none: the bundle's labels.
  std::vector<std::uint64_t> x2to4;
  for (auto v : cut.moving)
    if (g.xyz(v)[0] <= 4) x2to4.push_back(v);
  auto second = splitOf(bundle, 1, 3, x2to4);
  second->from = 2;
  second->fromBefore = second->fromAfter = scene.branches()[2];
  SplitLog two = one;
  two.push_back(second);
  EXPECT_TRUE(scene.sync(two));
  EXPECT_EQ(scene.labels().data[g.at(3, 3, 3)], 3);
  EXPECT_TRUE(scene.sync(one));
  EXPECT_EQ(scene.labels().data[g.at(3, 3, 3)], 2);
  EXPECT_EQ(scene.branches().size(), 3u);
  EXPECT_TRUE(scene.sync({}));
  EXPECT_EQ(scene.labels().data, bundle.labels.data());
  EXPECT_EQ(scene.branches().size(), 2u);
  EXPECT_EQ(scene.branches()[1].voxels, 28u * 16u);
}

TEST(SplitScene, RefusesASplitThatDoesNotFitAndKeepsItsRegions) {
  const Bundle bundle = barBundle();
  const Grid g = bar();
  SplitScene scene(bundle);
  const SplitLog good{splitOf(bundle, 1, 2, {g.at(5, 3, 3)})};
  ASSERT_TRUE(scene.sync(good));
  SplitLog bad = good;
  bad.push_back(splitOf(bundle, 1, 3, {g.at(0, 0, 0)}));  // a voxel of branch 0, not 1
  EXPECT_THROW(scene.sync(bad), std::invalid_argument);
  EXPECT_EQ(scene.applied(), good);
  EXPECT_EQ(scene.labels().data[g.at(5, 3, 3)], 2);
  EXPECT_EQ(scene.labels().data[g.at(0, 0, 0)], 0);
  EXPECT_THROW(scene.sync({splitOf(bundle, 1, 5, {g.at(6, 3, 3)})}), std::invalid_argument);  // not the next id
  EXPECT_EQ(scene.applied(), good);
  EXPECT_EQ(scene.branches().size(), 3u);
}

TEST(SplitDocument, ASplitCopiesItsRowAndSetsAndUndoesExactly) {
  const Bundle bundle = barBundle();
  lwv::TransferFunctionTable table(2, 256);
  table.at(1, 7) = {0.5f, 0.25f, 0.125f, 0.75f};
  table.style(1).brightness = 1.5f;
  EditDocument doc(table);
  doc.beginEdit("sets");
  doc.mutableSets().selection = {1};
  doc.mutableSets().locks = {1};
  doc.mutableSets().groups = {{0, 1}};
  LitSphereStyle style;
  doc.mutableLitSpheres().styles[1] = style;
  doc.endEdit();
  const EditDocument before = doc;

  doc.beginEdit("split");
  doc.addSplit(splitOf(bundle, 1, 2, {5}));
  doc.endEdit();
  ASSERT_EQ(doc.table().rows(), 3u);
  EXPECT_EQ(doc.table().at(2, 7), table.at(1, 7));
  EXPECT_EQ(doc.table().style(2), table.style(1));
  EXPECT_EQ(doc.sets().selection, (std::set<lwv::BranchId>{1, 2}));
  EXPECT_EQ(doc.sets().locks, (std::set<lwv::BranchId>{1, 2}));
  EXPECT_EQ(doc.sets().groups[0], (std::set<lwv::BranchId>{0, 1, 2}));
  EXPECT_EQ(doc.litSpheres().styles.count(2), 1u);
  EXPECT_EQ(doc.splits().size(), 1u);
  const auto afterTable = doc.table();

  doc.undo();
  EXPECT_EQ(doc.table(), before.table());
  EXPECT_EQ(doc.sets(), before.sets());
  EXPECT_EQ(doc.litSpheres(), before.litSpheres());
  EXPECT_TRUE(doc.splits().empty());
  for (auto r : doc.takeChangedRows()) EXPECT_LT(r, doc.table().rows());
  doc.redo();
  EXPECT_EQ(doc.table(), afterTable);
  EXPECT_EQ(doc.splits().size(), 1u);

  // An edit of the new row in the same step as the split: undone with it, redone with it.
  doc.beginEdit("split and paint");
  doc.addSplit(splitOf(bundle, 1, 3, {6}));
  doc.row(3)[0] = {1, 1, 1, 1};
  doc.endEdit();
  doc.undo();
  EXPECT_EQ(doc.table(), afterTable);
  doc.redo();
  EXPECT_EQ(doc.table().at(3, 0), (lwv::Rgba{1, 1, 1, 1}));

  doc.beginEdit("cancelled");
  doc.addSplit(splitOf(bundle, 1, 4, {7}));
  doc.cancelEdit();
  EXPECT_EQ(doc.table().rows(), 4u);
  EXPECT_EQ(doc.splits().size(), 2u);
}

TEST(SplitDocument, RefusesASplitThatIsNotTheNextRow) {
  const Bundle bundle = barBundle();
  EditDocument doc(lwv::TransferFunctionTable(2, 256));
  doc.beginEdit("split");
  EXPECT_THROW(doc.addSplit(splitOf(bundle, 1, 3, {5})), std::invalid_argument);
  doc.cancelEdit();
  EXPECT_EQ(doc.table().rows(), 2u);
}

}  // namespace
