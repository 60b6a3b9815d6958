// Join and split trees over the candidate vertices (candidates.hpp), by one union–find sweep
// each (Carr, Snoeyink & Axen 2003), visiting only the candidates in value order.
//
// Join tree: sweep from the highest candidate down; superlevel components are born at maxima
// and merge at join saddles. parent[c] is the candidate at which c's component is next extended
// (the next lower candidate of the tree); degree[c] the components that c extends (0 at a
// maximum). The last candidate has no parent. The split tree is the same sweep upward. Every
// non-candidate vertex is regular in both trees: its superlevel component at its own value is
// that of the maximum its monotone path climbs to (monotone_paths.hpp), and nothing merges there.
// Trees over all candidates, not over the critical points alone, so that either tree holds the
// other's nodes, as the contour tree's merge needs.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "topology/candidates.hpp"
#include "topology/extrema.hpp"
#include "topology/grid.hpp"

namespace lwv::kernel::topology {

/// A component born at `extremum` that dies at `saddle` by the elder rule: where components
/// merge, all but the one with the oldest extremum (highest in the down sweep, lowest in the up
/// sweep) die. Vertex ids of the grid.
struct PersistencePair {
  Vertex extremum;
  Vertex saddle;
};

/// Over compact candidate ids.
struct MergeTree {
  std::vector<std::uint32_t> parent;   ///< kNoVertex at the root
  std::vector<std::uint8_t> degree;    ///< children: ≤ 14
  std::vector<PersistencePair> pairs;  ///< in sweep order of their saddles
};

enum class Sweep { Down, Up };

/// `order`: the candidates' compact ids ascending in the total order (vertex_order.hpp).
/// `links`: per compact id, the candidate's upper and lower links (neighbourhood_scan.hpp).
/// `pathEnd`: per vertex, the number (extrema.hpp) of the extremum its monotone path reaches —
/// the maximum upward for Down (the join tree and the maximum–saddle pairs), the minimum
/// downward for Up (the split tree and the minimum–saddle pairs).
MergeTree computeMergeTree(const Grid& grid, const CandidateSet& candidates, const Extrema& extrema,
                           const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& links,
                           std::span<const std::uint32_t> pathEnd, Sweep sweep);

}  // namespace lwv::kernel::topology
