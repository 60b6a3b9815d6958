// From the samples along the seeds' rays to what a stroke means (Guo & Yuan §6.2): the working
// branch (highest mean visibility among unlocked branches), the working set B widened by scope,
// and the value ranges where B's visible samples cluster.
#pragma once

#include <vector>

#include <lwv/image.hpp>
#include <lwv/tool.hpp>

#include "editing/branch_sets.hpp"

namespace lwv::kernel {

/// `branchCount` rows in the table. Samples of locked branches still count for nothing.
lwv::Inference inferFeatures(const std::vector<lwv::RayTrace>& traces, const BranchSets& sets, lwv::Scope scope,
                             std::size_t branchCount);

/// Visibility-weighted clusters of normalized scalars: regions of a 64-bin weighted histogram grown
/// around its peaks (bins ≥ 5 % of the peak), heaviest first; a second cluster only if it carries
/// ≥ 25 % of the first's weight. Ranges are padded by one bin.
std::vector<lwv::ValueRange> clusterValues(const std::vector<std::pair<float, float>>& scalarAndWeight);

}  // namespace lwv::kernel
