#include "bundle/bundle_checks.hpp"

#include <cmath>
#include <vector>

#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "core/common/number_ranges.hpp"

namespace lwv::kernel {

namespace {

[[noreturn]] void corrupt(const std::string& what, const std::string& reason) { throw InputError(what, "corrupt: " + reason); }

std::string branchName(std::size_t i) { return "branch " + std::to_string(i); }

void checkMetadata(const Bundle& b, const std::string& what) {
  for (double s : b.volume.spacing)
    if (!(std::isfinite(s) && s > 0)) corrupt(what, "the voxel spacing must be finite and positive");
  for (double x : b.volume.orientation.origin)
    if (!std::isfinite(x)) corrupt(what, "the orientation's origin must be finite");
  for (int a = 0; a < 3; ++a) {
    const auto d = b.volume.orientation.axis(a);
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(std::abs(length - 1.0) < 1e-3)) corrupt(what, "the orientation's directions must be unit vectors");
  }
  if (!ranges::kPersistence.contains(b.params.persistence)) corrupt(what, "the persistence parameter is not " + ranges::kPersistence.describe());
  if (b.params.branches > 65535) corrupt(what, "more than 65535 branches asked for");
  if (!ranges::kMinBlobDepth.contains(b.params.minBlobDepth)) corrupt(what, "the min blob depth is not " + ranges::kMinBlobDepth.describe());
  if (!ranges::kNoiseSigmas.contains(b.params.noiseSigmas)) corrupt(what, "the noise sigmas are not " + ranges::kNoiseSigmas.describe());
  if (!ranges::kNoiseFloor.contains(b.decomposition.noiseFloor)) corrupt(what, "the noise floor is not " + ranges::kNoiseFloor.describe());
  if (b.criticalNodes > b.volume.size()) corrupt(what, "more critical points than voxels");
}

void checkBranch(const topology::FullBranch& br, std::size_t i, std::size_t count, std::uint64_t voxels, const std::string& what) {
  const bool root = i == 0;
  if (root != (br.kind == lwv::BranchKind::Root)) corrupt(what, root ? "branch 0 is not the root" : branchName(i) + " is a second root");
  if (br.parent >= count) corrupt(what, branchName(i) + "'s parent is out of range");
  if (root != (br.parent == i)) corrupt(what, root ? "the root is not its own parent" : branchName(i) + " is its own parent");
  if (br.extremum >= voxels || br.saddle >= voxels) corrupt(what, branchName(i) + "'s extremum or saddle is out of range");
  if (!(std::isfinite(br.persistence) && br.persistence >= 0)) corrupt(what, branchName(i) + "'s persistence is not a finite, non-negative number");
  if (!(std::isfinite(br.minValue) && std::isfinite(br.maxValue) && br.minValue <= br.maxValue))
    corrupt(what, branchName(i) + "'s value range is not finite and ordered");
  if (br.voxels > voxels) corrupt(what, branchName(i) + " has more voxels than the grid");
  if (br.prominent > br.voxels) corrupt(what, branchName(i) + " has more prominent voxels than voxels");
  if (!(std::isfinite(br.depth) && br.depth >= 0 && std::isfinite(br.hypervolume) && br.hypervolume >= 0))
    corrupt(what, branchName(i) + "'s depth or hypervolume is not a finite, non-negative number");
}

/// Every branch's chain of parents reaches the root: each chain is walked once, marking the
/// branches on it, so the whole check is linear and a cycle is met as a branch already on the walk.
void checkTree(const topology::Decomposition& d, const std::string& what) {
  enum : std::uint8_t { kUnseen, kOnWalk, kReachesRoot };
  std::vector<std::uint8_t> state(d.branches.size(), kUnseen);
  state[0] = kReachesRoot;
  std::vector<std::uint32_t> walk;
  for (std::uint32_t start = 1; start < d.branches.size(); ++start) {
    walk.clear();
    std::uint32_t b = start;
    while (state[b] == kUnseen) {
      state[b] = kOnWalk;
      walk.push_back(b);
      b = d.branches[b].parent;
    }
    if (state[b] == kOnWalk) corrupt(what, "the branch parents form a cycle (through " + branchName(b) + ")");
    for (auto w : walk) state[w] = kReachesRoot;
  }
}

}  // namespace

void checkBundleStructure(const Bundle& b, const std::string& what) {
  checkMetadata(b, what);
  const auto& d = b.decomposition;
  const std::uint64_t voxels = b.volume.size();
  if (d.branches.empty()) corrupt(what, "no branches");
  if (d.branches.size() > voxels) corrupt(what, "more branches than voxels");
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < d.branches.size(); ++i) {
    checkBranch(d.branches[i], i, d.branches.size(), voxels, what);
    total += d.branches[i].voxels;  // no overflow: each addend is at most the grid's size, checked at once
    if (total > voxels) corrupt(what, "the branches hold more voxels than the grid");
  }
  checkTree(d, what);
}

}  // namespace lwv::kernel
