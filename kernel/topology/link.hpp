// The link of a vertex in the Freudenthal triangulation: its ≤ 14 neighbours, two of them joined
// when they are neighbours of each other (the triangulation is a flag complex: any pairwise
// adjacent vertices span a simplex, so such a pair and the vertex form a triangle). A subset of
// the link is given as a 14-bit mask over Grid::neighborDeltas().
#pragma once

#include <array>
#include <cstdint>

namespace lwv::kernel::topology {

/// Per 14-bit mask: 1 if those neighbours form at most one connected piece of the link. For the
/// upper (lower) neighbours of a vertex that means that they all lie in one superlevel
/// (sublevel) component just above (below) it. 16 KiB, built on first use (thread-safe).
const std::array<std::uint8_t, 1u << 14>& linkConnectedTable();

/// Per 14-bit mask of the neighbours above a vertex that has all 14 neighbours: 1 if the vertex
/// is regular (some neighbours above and some below, each one piece of the link), so that no
/// contour-tree node can be there. 16 KiB, built on first use (thread-safe).
const std::array<std::uint8_t, 1u << 14>& interiorRegularTable();

inline bool linkConnected(std::uint16_t mask) { return linkConnectedTable()[mask & 0x3FFFu] != 0; }

}  // namespace lwv::kernel::topology
