// One pass over the grid in index order (both cores) that looks at each vertex's 14 neighbours
// once: its step up and its step down (the neighbours next to it in the total order, above and
// below), and whether it is a candidate (candidates.hpp). The later stages follow these steps —
// monotone paths between neighbours — instead of sweeping the grid in value order.
//
// Why the nearest neighbour and not the steepest: a vertex's contour-tree edge is found by
// descending the tree from its step up's (voxel_segments.hpp), past every node whose value lies
// between the two; a big contour (an organ's surface in a noisy CT) meets thousands of noise
// saddles per unit of value, so the smallest step keeps that descent short.
#pragma once

#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

#include "topology/grid.hpp"

namespace lwv::kernel::topology {

inline constexpr int kNoNeighbour = 15;

struct NeighbourhoodScan {
  /// Per vertex: the low nibble is the index k (Grid::neighborDeltas) of its lowest neighbour
  /// above it in the total order, kNoNeighbour at a maximum; the high nibble the index of its
  /// highest neighbour below it, kNoNeighbour at a minimum.
  std::vector<std::uint8_t> step;
  std::vector<Vertex> candidates;  ///< ascending
  /// Per candidate, in the order of `candidates`: the neighbours above it (bits 0–13) and below
  /// it (bits 16–29), as bits over Grid::neighborDeltas: what the merge trees' sweeps would
  /// otherwise read the 14 neighbours' values again for.
  std::vector<std::uint32_t> links;
};

inline std::uint32_t upperLink(std::uint32_t links) { return links & 0x3FFFu; }
inline std::uint32_t lowerLink(std::uint32_t links) { return links >> 16; }

inline int stepUp(std::uint8_t s) { return s & 15; }
inline int stepDown(std::uint8_t s) { return s >> 4; }

/// `manyAtOnce`: the interior of each row in SIMD lanes (scan_lanes.hpp); false scans one voxel
/// at a time, the reference that the lanes are tested against.
NeighbourhoodScan scanNeighbourhoods(const Grid& grid, const lwv::VolumeView& volume, bool manyAtOnce = true);

}  // namespace lwv::kernel::topology
