// The candidate vertices of the contour tree: every vertex that can be a node of the join or the
// split tree — an extremum, or a vertex whose upper or lower link falls into several pieces (a
// possible saddle). All other vertices are regular in both trees, so the trees' structure is that
// of their candidates, and the critical points of the contour tree are among them.
//
// Candidates get compact ids 0 … count − 1 in index order; the set answers membership and a
// vertex's id in O(1) from a bitmap with a prefix count per 64 vertices (1.5 bits per voxel).
#pragma once

#include <cstdint>
#include <vector>

#include "topology/grid.hpp"

namespace lwv::kernel::topology {

class CandidateSet {
 public:
  /// `vertices`: ascending indices below `gridSize`.
  CandidateSet(std::vector<Vertex> vertices, std::uint32_t gridSize);

  std::uint32_t size() const { return static_cast<std::uint32_t>(vertices_.size()); }
  /// Compact id → vertex.
  Vertex vertex(std::uint32_t id) const { return vertices_[id]; }
  const std::vector<Vertex>& vertices() const { return vertices_; }

  bool contains(Vertex v) const { return (bits_[v >> 6] >> (v & 63)) & 1u; }
  /// The compact id of candidate v.
  std::uint32_t idOf(Vertex v) const {
    const std::uint64_t below = bits_[v >> 6] & ((std::uint64_t{1} << (v & 63)) - 1);
    return before_[v >> 6] + static_cast<std::uint32_t>(__builtin_popcountll(below));
  }

 private:
  std::vector<Vertex> vertices_;
  std::vector<std::uint64_t> bits_;
  std::vector<std::uint32_t> before_;  // candidates in the words before
};

}  // namespace lwv::kernel::topology
