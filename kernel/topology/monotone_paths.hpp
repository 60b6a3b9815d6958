// Where each vertex's monotone path ends: stepping up (neighbourhood_scan.hpp) from any vertex
// climbs to a maximum, stepping down descends to a minimum. A vertex's maximum lies in its
// superlevel component at every level up to its value, which is all the join sweep needs to
// know of a regular vertex (likewise the minimum for the split sweep).
#pragma once

#include <cstdint>
#include <vector>

#include "topology/candidates.hpp"
#include "topology/grid.hpp"

namespace lwv::kernel::topology {

enum class Direction { Up, Down };

/// Per vertex: the compact id of the extremum its monotone path reaches (its maximum for Up,
/// its minimum for Down). `step` as in neighbourhood_scan.hpp. Both cores; each vertex is walked
/// over once, and the paths run between neighbours, so the walks stay within a few cache lines.
std::vector<std::uint32_t> monotonePathEnds(const Grid& grid, const std::vector<std::uint8_t>& step,
                                            const CandidateSet& candidates, Direction direction);

}  // namespace lwv::kernel::topology
