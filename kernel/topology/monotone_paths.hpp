// Where each vertex's monotone path ends: stepping up (neighbourhood_scan.hpp) from any vertex
// climbs to a maximum, stepping down descends to a minimum. A vertex's maximum lies in its
// superlevel component at every level up to its value, which is all the join sweep needs to
// know of a regular vertex (likewise the minimum for the split sweep).
#pragma once

#include <cstdint>
#include <vector>

#include "core/memory/uninitialized_vector.hpp"
#include "topology/candidates.hpp"
#include "topology/extrema.hpp"
#include "topology/grid.hpp"

namespace lwv::kernel::topology {

/// Per vertex, a number (extrema.hpp); filled on every core, not first by one.
using PathEnds = UninitializedVector<std::uint32_t>;

struct MonotonePathEnds {
  PathEnds maximumOf;  ///< per vertex: number (extrema.hpp) of the maximum its path up reaches
  PathEnds minimumOf;  ///< per vertex: number of the minimum its path down reaches
};

/// `step` as in neighbourhood_scan.hpp. Both cores; each vertex is walked over twice per
/// direction at most, and the paths run between neighbours, so the walks stay within a few
/// cache lines.
MonotonePathEnds monotonePathEnds(const Grid& grid, const std::vector<std::uint8_t>& step, const CandidateSet& candidates,
                                  const Extrema& extrema);

}  // namespace lwv::kernel::topology
