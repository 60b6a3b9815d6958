#include "topology/rooted_skeleton.hpp"

#include <stdexcept>

namespace lwv::kernel::topology {

// By peeling leaves (the root aside) in node order, which is the grid's order, so that the
// arrays are read near where they were last, not by a breadth-first search that jumps through
// the tree: a leaf's one neighbour is the XOR of its neighbours, and that neighbour is its
// parent. A node is peeled once all its children are, so its subtree's size is known then and is
// added to its parent's right away.
RootedSkeleton rootSkeleton(const std::vector<SkeletonArc>& arcs, std::uint32_t nodeCount, std::uint32_t root) {
  // What the peeling reads and writes of a node, in one place: a leaf's parent is mostly far
  // away in node order (a small feature's saddle on a long trunk), one cache miss.
  struct Peeling {
    std::uint32_t neighbours = 0;  // XOR of the unpeeled neighbours' ids
    std::uint32_t arcs = 0;        // XOR of their arcs' ids
    std::uint32_t degree = 0;      // unpeeled neighbours
    RootedSkeleton::Subtree subtree;
  };
  std::vector<Peeling> at(nodeCount);
  const auto attach = [&](std::uint32_t end, std::uint32_t other, std::uint32_t a) {
    at[end].neighbours ^= other;
    at[end].arcs ^= a;
    ++at[end].degree;
  };
  for (std::uint32_t a = 0; a < arcs.size(); ++a) {
    attach(arcs[a].upper, arcs[a].lower, a);
    attach(arcs[a].lower, arcs[a].upper, a);
  }
  RootedSkeleton r;
  r.root = root;
  r.peeled.reserve(nodeCount > 0 ? nodeCount - 1 : 0);
  for (std::uint32_t k = 0; k < nodeCount; ++k) {
    // Peel k if it is a leaf, then its parent if that became one and was passed already.
    for (std::uint32_t x = k; x != root && at[x].degree == 1;) {
      const std::uint32_t p = at[x].neighbours, a = at[x].arcs;
      r.peeled.push_back(x);
      at[x].degree = 0;
      Peeling& up = at[p];
      up.neighbours ^= x;
      up.arcs ^= a;
      --up.degree;
      const std::uint32_t size = at[x].subtree.size;
      up.subtree.size += size;
      if (size > up.subtree.heavySize) up.subtree = {up.subtree.size, x, size};
      if (p > k) break;
      x = p;
    }
  }
  if (nodeCount > 0 && r.peeled.size() + 1 != nodeCount) throw std::logic_error("topology: the skeleton is not one tree");
  // A peeled node's neighbours and arcs are left at its parent and the arc to it.
  r.up.resize(nodeCount);
  r.subtree.resize(nodeCount);
  for (std::uint32_t k = 0; k < nodeCount; ++k) {
    if (k != root) r.up[k] = {at[k].neighbours, at[k].arcs, 0};
    r.subtree[k] = at[k].subtree;
  }
  for (std::size_t i = r.peeled.size(); i-- > 0;) {  // parents first
    RootedSkeleton::Up& x = r.up[r.peeled[i]];
    x.depth = r.up[x.parent].depth + 1;
  }
  return r;
}

}  // namespace lwv::kernel::topology
