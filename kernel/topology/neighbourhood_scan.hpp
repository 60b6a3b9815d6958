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

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <lwv/volume.hpp>

#include "topology/grid.hpp"
#include "topology/keys.hpp"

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

/// The neighbours along +x and −x (Grid::neighborDeltas), the smallest index offsets: a vertex
/// whose next voxel in its row has its value (a plateau, such as a CT's air) steps up to it, and
/// down to the previous one.
inline constexpr int kPlusX = 0, kMinusX = 7;

/// Voxels a pass takes at once where a whole block of them steps along its row.
inline constexpr int kRowBlock = 16;

/// True if each of the kRowBlock steps from `step` goes up to +x (`up`) or down to −x.
inline bool blockStepsAlongRow(const std::uint8_t* step, bool up) {
#if defined(__SSE2__)
  const __m128i s = _mm_loadu_si128(reinterpret_cast<const __m128i*>(step));
  const __m128i nibble = _mm_and_si128(s, _mm_set1_epi8(static_cast<char>(up ? 0x0F : 0xF0)));
  const __m128i want = _mm_set1_epi8(static_cast<char>(up ? kPlusX : kMinusX << 4));
  return _mm_movemask_epi8(_mm_cmpeq_epi8(nibble, want)) == 0xFFFF;
#else
  for (int i = 0; i < kRowBlock; ++i)
    if ((up ? stepUp(step[i]) : stepDown(step[i])) != (up ? kPlusX : kMinusX)) return false;
  return true;
#endif
}

/// `manyAtOnce`: the interior of each row in SIMD lanes (scan_lanes.hpp); false scans one voxel
/// at a time, the reference that the lanes are tested against.
NeighbourhoodScan scanNeighbourhoods(const Grid& grid, const OrderKeys& volume, bool manyAtOnce = true);

}  // namespace lwv::kernel::topology
