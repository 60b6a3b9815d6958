// Simplification of the branch decomposition to the branches a user works with, and the
// labelled volume: each voxel gets the id of its branch, or of the nearest kept ancestor when its
// branch was pruned (pruned regions fold into the branch they hang on).
//
// Importance of a branch: the largest persistence (or, with the volume measure, the voxel
// count) of the subtree it roots — never smaller than a child's, so any most-important prefix
// keeps every kept branch's parent. `--branches N` keeps the N most important (0 = all);
// `--persistence P` keeps those whose subtree holds a persistence ≥ P × the value range. Both
// together keep what both keep. The root is always kept.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lwv/branch.hpp>

#include "topology/branch_decomposition.hpp"

namespace lwv::kernel::topology {

enum class Measure { Persistence, Volume };

const char* toString(Measure m);

struct SimplifyParams {
  std::uint32_t branches = 128;  ///< 0: no limit
  double persistence = 0.0;      ///< fraction of the value range, [0, 1]
  Measure measure = Measure::Persistence;
};

struct Simplification {
  std::vector<std::uint32_t> kept;        ///< full-decomposition index of each kept branch, by id
  std::vector<std::uint32_t> labelOfFull;  ///< id of the kept branch each full branch folds into
  lwv::BranchList branches;               ///< the kept branches, id = index, root = 0
};

/// Throws InputError if more than 65535 branches would be kept (labels are 16-bit).
Simplification simplify(const Decomposition& decomposition, const SimplifyParams& params,
                        const lwv::VolumeView& volume);

/// One label per voxel (both cores).
std::vector<lwv::BranchId> labelVoxels(const Simplification& simplification, const Decomposition& decomposition,
                                       const std::vector<std::uint32_t>& voxelSegment);

}  // namespace lwv::kernel::topology
