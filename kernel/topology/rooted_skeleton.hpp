// The skeleton (skeleton.hpp) as a tree rooted at its lowest node, the global minimum: each
// node's parent is its neighbour towards the root. Found once for both the branch decomposition
// (branch_decomposition.hpp), which walks tree paths by `up`, and the placement's descent
// (voxel_segments.hpp), which is built from all of it. The two run at the same time, one per
// core; the placement releases the parts only its build reads (`releaseDescentParts`) before it
// places the voxels, and the decomposition reads only `root` and `up`.
#pragma once

#include <cstdint>
#include <vector>

#include "topology/skeleton.hpp"

namespace lwv::kernel::topology {

struct RootedSkeleton {
  /// Where a node goes towards the root: its parent (kNoVertex at the root), the arc to it, and
  /// the node's depth (0 at the root). One struct, so that a path walk reads one cache line.
  struct Up {
    std::uint32_t parent = kNoVertex;
    std::uint32_t arc = kNoVertex;
    std::uint32_t depth = 0;
  };
  /// What the descent's build reads of a node's subtree: its size (nodes, itself included), its
  /// heavy child — the child with the largest subtree, the first peeled of equal ones, kNoVertex
  /// for a leaf — and that child's size (0 for a leaf).
  struct Subtree {
    std::uint32_t size = 1;
    std::uint32_t heavy = kNoVertex;
    std::uint32_t heavySize = 0;
  };
  std::uint32_t root = 0;
  std::vector<Up> up;  ///< per node
  // For the descent's build only:
  std::vector<Subtree> subtree;       ///< per node
  std::vector<std::uint32_t> peeled;  ///< the nodes other than the root, each before its parent

  /// Frees `subtree` and `peeled`.
  void releaseDescentParts() {
    std::vector<Subtree>().swap(subtree);
    std::vector<std::uint32_t>().swap(peeled);
  }
};

/// Roots the tree of `arcs` over nodes 0 … nodeCount − 1 at `root`. Throws std::logic_error if
/// the arcs do not form one tree over the nodes.
RootedSkeleton rootSkeleton(const std::vector<SkeletonArc>& arcs, std::uint32_t nodeCount, std::uint32_t root);

}  // namespace lwv::kernel::topology
