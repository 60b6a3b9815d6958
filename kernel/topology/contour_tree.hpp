// The contour tree augmented by the vertices of the join and split trees (the candidates,
// candidates.hpp), merged from the two trees (Carr, Snoeyink & Axen 2003): leaves are peeled one at a time; an upper leaf of the join tree whose split-tree
// down-degree is 1 contributes its join-tree edge, a lower leaf of the split tree whose join-tree
// up-degree is 1 its split-tree edge, and the vertex is contracted out of the other tree.
//
// Representation: every vertex but the last one peeled has exactly one edge, to next[v]; the
// edge goes down (next[v] is lower) when `goesDown(v)`. That is the whole tree (n − 1 edges).
#pragma once

#include <cstdint>
#include <vector>

#include "topology/merge_tree.hpp"

namespace lwv::kernel::topology {

struct ContourTree {
  std::vector<Vertex> next;          ///< kNoVertex only for the last vertex
  std::vector<Vertex> peeled;        ///< all vertices but the last, in the order they were peeled:
                                     ///< each before next[] of it (children before parents)
  std::vector<std::uint8_t> flags;   ///< bit 0: the edge to next goes down
  bool goesDown(Vertex v) const { return flags[v] & 1u; }
  void swap(ContourTree& other) noexcept {
    next.swap(other.next);
    peeled.swap(other.peeled);
    flags.swap(other.flags);
  }
};

/// Consumes both trees (their memory is reused).
ContourTree mergeTrees(MergeTree&& join, MergeTree&& split);

}  // namespace lwv::kernel::topology
