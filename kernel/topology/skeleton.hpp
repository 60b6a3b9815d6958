// The contour tree reduced to its critical nodes (maxima, minima, saddles: CT degree ≠ (1 up,
// 1 down)) and the arcs between them, with every vertex assigned to a segment: the arc whose
// interior it lies in, or, for a critical vertex, its node. Built over the tree's own vertices
// (the candidates); voxel_segments.hpp places the other voxels.
//
// Segment ids: arcs are 0 … arcs.size() − 1, node k is arcs.size() + k.
#pragma once

#include <cstdint>
#include <vector>

#include "topology/contour_tree.hpp"

namespace lwv::kernel::topology {

struct SkeletonArc {
  std::uint32_t upper = 0;   ///< node index of the higher end
  std::uint32_t lower = 0;   ///< node index of the lower end
  std::uint64_t voxels = 0;  ///< regular voxels in the arc's interior (counted once all are placed)
};

struct Skeleton {
  std::vector<Vertex> nodes;  ///< critical vertices, in index order
  std::vector<SkeletonArc> arcs;
  std::vector<std::uint32_t> segment;  ///< per voxel
  std::uint32_t nodeSegment(std::uint32_t node) const { return static_cast<std::uint32_t>(arcs.size()) + node; }
};

/// The skeleton of `tree` over the tree's own vertex ids.
Skeleton buildSkeleton(const ContourTree& tree);

}  // namespace lwv::kernel::topology
