// Simplification of the branch decomposition to the branches a user works with, and the
// labelled volume: each voxel gets the id of its branch, or of the nearest kept ancestor when its
// branch was pruned (pruned regions fold into the branch they hang on).
//
// Importance of a branch, by the measure of the subtree it roots (never smaller than a child's,
// so any most-important prefix keeps every kept branch's parent):
//   persistence — the largest persistence in it (plateau blobs: by their depth among equals);
//   volume      — its prominent voxels: those beyond the noise floor from their branch's saddle
//                 (branch_decomposition.hpp; plateau blobs' grown voxels included), so that the
//                 noise around a speck or in a basin of the background adds nothing;
//   hypervolume — the sum of its branches' hypervolumes (Σ |value − saddle value| over regions).
// A branch is kept only if its subtree holds a significant branch: one whose persistence rises
// above the noise floor (`Decomposition::noiseFloor`: `noiseSigmas` × the volume's noise level,
// noiseLevel(), fixed when preprocessing), or a plateau blob at
// least `minBlobDepth` voxels deeper than its neck. So the basins and bumps of noise never
// outrank a feature by their size, and branches of zero persistence cut from a plateau by the
// order's tie-break alone are never kept on their own.
// `--branches N` keeps the N most important (0 = all); `--persistence P` keeps those whose subtree
// holds a persistence ≥ P × the value range. Both together keep what both keep. The root is
// always kept.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lwv/branch.hpp>

#include "topology/branch_decomposition.hpp"

namespace lwv::kernel::topology {

enum class Measure { Persistence, Volume, Hypervolume };

const char* toString(Measure m);
/// The measure named `name` ("persistence", "volume", "hypervolume"); false if none is.
bool measureNamed(const std::string& name, Measure& measure);

struct SimplifyParams {
  std::uint32_t branches = 128;  ///< 0: no limit
  double persistence = 0.0;      ///< fraction of the value range, [0, 1]
  Measure measure = Measure::Hypervolume;
  double minBlobDepth = 2.0;     ///< voxels of the smallest spacing (topology.hpp's TopologyOptions)
  double noiseSigmas = 3.0;      ///< the noise floor in noise levels (preprocessing: TopologyOptions)

  bool operator==(const SimplifyParams&) const = default;
};

/// The volume's noise level σ, from the differences of neighbours along x: 1.4826 × their median
/// absolute value / √2, over the pairs that differ (plateaus and a clipped background would
/// otherwise make it 0). Volume units.
double noiseLevel(const lwv::VolumeView& volume);

/// What ranks a kept branch: the measures of its own labelled region and of its kept subtree.
struct BranchMeasures {
  double hypervolume = 0.0;    ///< of its own region (and the pruned branches folded into it)
  double depth = 0.0;          ///< of its full branch (branch_decomposition.hpp)
  double importance = 0.0;     ///< of its subtree, by the measure it was simplified by
  bool significant = false;    ///< its subtree holds a branch of persistence > 0 or a deep enough blob
};

struct Simplification {
  std::vector<std::uint32_t> kept;        ///< full-decomposition index of each kept branch, by id
  std::vector<std::uint32_t> labelOfFull;  ///< id of the kept branch each full branch folds into
  lwv::BranchList branches;               ///< the kept branches, id = index, root = 0
  std::vector<BranchMeasures> measures;   ///< by id
  double noiseFloor = 0.0;                ///< the persistence a significant branch exceeds
};

/// Throws InputError if more than 65535 branches would be kept (labels are 16-bit).
Simplification simplify(const Decomposition& decomposition, const SimplifyParams& params,
                        const lwv::VolumeView& volume);

/// One label per voxel (both cores).
std::vector<lwv::BranchId> labelVoxels(const Simplification& simplification, const Decomposition& decomposition,
                                       const std::vector<std::uint32_t>& voxelSegment);

}  // namespace lwv::kernel::topology
