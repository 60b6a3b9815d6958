// Bundles are checked structurally once their checksums match (bundle/bundle_checks.hpp): each
// crafted bundle here has valid checksums (writeBundle writes them) and wrong contents.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "temp_dir.hpp"

using lwv::kernel::Bundle;
using lwv::kernel::InputError;
using lwv::test::TempDir;

namespace {

Bundle sampleBundle() {
  const lwv::Dims dims{14, 11, 9};
  std::vector<double> values(lwv::voxelCount(dims));
  for (std::uint32_t z = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x)
        values[lwv::voxelIndex(dims, x, y, z)] = 1000 * std::sin(0.7 * x) * std::cos(0.5 * y) + 300 * std::sin(0.9 * z);
  return lwv::kernel::makeBundle(lwv::kernel::makeVolume(dims, lwv::ScalarType::Int16, values, {0.5, 0.5, 2.0}), "synthetic.raw",
                                 {6, 0.0, lwv::kernel::topology::Measure::Persistence});
}

/// The message readBundle gives for the sample bundle changed by `craft` (empty if it reads).
std::string refusalOf(const std::function<void(Bundle&)>& craft) {
  TempDir dir;
  Bundle b = sampleBundle();
  craft(b);
  lwv::kernel::writeBundle(b, dir / "crafted.lwv");
  try {
    lwv::kernel::readBundle(dir / "crafted.lwv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BundleStructure, TheSampleIsATreeAndReads) {
  const Bundle b = sampleBundle();
  ASSERT_GE(b.decomposition.branches.size(), 4u) << "the crafts below need a few branches";
  EXPECT_EQ(refusalOf([](Bundle&) {}), "");
  std::uint64_t voxels = 0;
  for (const auto& br : b.decomposition.branches) voxels += br.voxels;
  EXPECT_EQ(voxels, b.volume.size()) << "every voxel in one branch's region";
}

TEST(BundleStructure, BranchParentsFormingACycleAreRefused) {
  // This grew `lwv topology` until the kernel killed it: the simplification followed the parents.
  const std::string e = refusalOf([](Bundle& b) {
    b.decomposition.branches[2].parent = 3;
    b.decomposition.branches[3].parent = 2;
  });
  EXPECT_NE(e.find("corrupt: the branch parents form a cycle"), std::string::npos) << e;
}

TEST(BundleStructure, TheRootAndParentsAreChecked) {
  EXPECT_NE(refusalOf([](Bundle& b) { b.decomposition.branches[2].parent = 2; }).find("branch 2 is its own parent"), std::string::npos);
  EXPECT_NE(refusalOf([](Bundle& b) { b.decomposition.branches[0].kind = lwv::BranchKind::Max; }).find("branch 0 is not the root"),
            std::string::npos);
  EXPECT_NE(refusalOf([](Bundle& b) { b.decomposition.branches[1].kind = lwv::BranchKind::Root; }).find("a second root"), std::string::npos);
  EXPECT_NE(refusalOf([](Bundle& b) { b.decomposition.branches[0].parent = 1; }).find("the root is not its own parent"), std::string::npos);
  EXPECT_NE(refusalOf([](Bundle& b) { b.decomposition.branches[1].parent = 1000000; }).find("parent is out of range"), std::string::npos);
}

TEST(BundleStructure, ValuesAndCountsAreChecked) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusalOf([&](Bundle& b) { b.decomposition.branches[1].persistence = nan; }).find("persistence"), std::string::npos);
  EXPECT_NE(refusalOf([&](Bundle& b) { b.decomposition.branches[1].minValue = 1e9; }).find("value range"), std::string::npos);
  EXPECT_NE(refusalOf([](Bundle& b) { b.decomposition.branches[1].voxels += b.volume.size(); }).find("more voxels than the grid"),
            std::string::npos);
  EXPECT_NE(refusalOf([](Bundle& b) { b.decomposition.branches[1].voxels = b.volume.size(); }).find("more voxels than the grid"),
            std::string::npos);
  // A parameter out of range is not even written (and refused by the reader in a foreign bundle).
  TempDir dir;
  for (const double p : {2.0, nan}) {
    Bundle b = sampleBundle();
    b.params.persistence = p;
    EXPECT_THROW(lwv::kernel::writeBundle(b, dir / "p.lwv"), InputError) << p;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "p.lwv"));
  EXPECT_NE(refusalOf([](Bundle& b) { b.volume.spacing[1] = -1; }).find("spacing"), std::string::npos);
  EXPECT_NE(refusalOf([](Bundle& b) { b.decomposition.segmentBranch[0] = 60000; }).find("segment's branch is out of range"),
            std::string::npos);
}
