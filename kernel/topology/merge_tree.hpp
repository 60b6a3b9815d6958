// Join and split trees, fully augmented (every vertex a node), by one union–find sweep each
// (Carr, Snoeyink & Axen 2003).
//
// Join tree: sweep from the highest vertex down; superlevel components are born at maxima and
// merge at join saddles. parent[v] is the vertex at which v's component is next extended (the
// next lower vertex of the tree); children(v) = `degree[v]` components that v joins (0 at a
// maximum). The global minimum has no parent. The split tree is the same sweep upward.
#pragma once

#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

#include "topology/grid.hpp"

namespace lwv::kernel::topology {

/// A component born at `extremum` that dies at `saddle` by the elder rule: where components
/// merge, all but the one with the oldest extremum (highest in the down sweep, lowest in the up
/// sweep) die.
struct PersistencePair {
  Vertex extremum;
  Vertex saddle;
};

struct MergeTree {
  std::vector<Vertex> parent;        ///< kNoVertex at the root
  std::vector<std::uint8_t> degree;  ///< children: ≤ 14
  std::vector<PersistencePair> pairs;  ///< in sweep order of their saddles
};

enum class Sweep { Down, Up };

/// `order` ascending (vertex_order.hpp) over `volume`'s values. Down gives the join tree and the
/// maximum–saddle pairs, Up the split tree and the minimum–saddle pairs.
MergeTree computeMergeTree(const Grid& grid, const lwv::VolumeView& volume, const std::vector<Vertex>& order,
                           Sweep sweep);

}  // namespace lwv::kernel::topology
