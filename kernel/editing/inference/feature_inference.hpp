// From the samples along the seeds' rays to what a stroke means (Guo & Yuan §6.2): the working
// branch (highest mean visibility among unlocked branches), the working set B widened by scope,
// and the value ranges where B's visible samples cluster.
#pragma once

#include <set>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/tool.hpp>

namespace lwv::kernel {

/// What the inference needs of the editing model's branch sets (editing/branch_sets.hpp, a layer
/// above): the locked branches, whose samples count for nothing, and the groups that a stroke of
/// Group scope widens its working branch to.
struct BranchRules {
  const std::set<lwv::BranchId>& locks;
  const std::vector<std::set<lwv::BranchId>>& groups;
};

/// `branchCount` rows in the table.
lwv::Inference inferFeatures(const std::vector<lwv::RayTrace>& traces, const BranchRules& rules, lwv::Scope scope,
                             std::size_t branchCount);

/// Visibility-weighted clusters of normalized scalars: regions of a 64-bin weighted histogram grown
/// around its peaks (bins ≥ 5 % of the peak), heaviest first; a second cluster only if it carries
/// ≥ 25 % of the first's weight. Ranges are padded by one bin.
std::vector<lwv::ValueRange> clusterValues(const std::vector<std::pair<float, float>>& scalarAndWeight);

}  // namespace lwv::kernel
