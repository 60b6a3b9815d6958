// Colour style transfer between branches (Guo & Yuan §6.3.1, after Lu & Ebert): per colour
// channel, the opacity-weighted mean and standard deviation of the source's table entries are
// imposed on the destination's: c' = μ_s + (c − μ_d)·σ_s/σ_d. Stable at the extremes: a
// destination without spread (σ_d = 0, a single bin) takes the source's mean; a source or
// destination without opacity falls back to unweighted statistics.
#pragma once

#include <set>

#include <lwv/transfer_function.hpp>

#include "editing/edit_document.hpp"

namespace lwv::kernel {

struct ChannelStatistics {
  std::array<double, 3> mean{0, 0, 0};
  std::array<double, 3> deviation{0, 0, 0};
};

/// Statistics of the entries of all `rows` together.
ChannelStatistics colourStatistics(const lwv::TransferFunctionTable& table, const std::set<lwv::BranchId>& rows);

/// Imposes the statistics of `source` on every row of `destination` (locked rows excepted), as
/// part of the document's open edit; the source's lit-sphere style (if any) goes with them.
void transferStyle(EditDocument& document, const std::set<lwv::BranchId>& source, const std::set<lwv::BranchId>& destination);

}  // namespace lwv::kernel
