// The link of a vertex in the Freudenthal triangulation: its ≤ 14 neighbours, two of them joined
// when they are neighbours of each other (the triangulation is a flag complex: any pairwise
// adjacent vertices span a simplex, so such a pair and the vertex form a triangle). A subset of
// the link is given as a 14-bit mask over Grid::neighborDeltas().
#pragma once

#include <cstdint>

namespace lwv::kernel::topology {

/// True if the neighbours in `mask` form at most one connected piece of the link. For the upper
/// (lower) neighbours of a vertex that means that they all lie in one superlevel (sublevel)
/// component just above (below) it.
bool linkConnected(std::uint16_t mask);

}  // namespace lwv::kernel::topology
