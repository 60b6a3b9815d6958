#include "topology/contour_tree.hpp"

namespace lwv::kernel::topology {

namespace {

constexpr std::uint8_t kDown = 1, kGoneFromJoin = 2, kGoneFromSplit = 4, kPeeled = 8;

// Nearest ancestor of v in a tree that has not been contracted away (`gone` flag), shortening
// the path behind it: contracting a vertex of degree one reattaches its child to its parent.
inline Vertex liveParent(std::vector<Vertex>& parent, const std::vector<std::uint8_t>& flags, std::uint8_t gone,
                         Vertex v) {
  Vertex p = parent[v];
  while (p != kNoVertex && (flags[p] & gone)) p = parent[p];
  // Path compression: point every vertex on the way at p.
  Vertex w = parent[v];
  while (w != p) {
    const Vertex up = parent[w];
    parent[w] = p;
    w = up;
  }
  parent[v] = p;
  return p;
}

}  // namespace

ContourTree mergeTrees(MergeTree&& join, MergeTree&& split) {
  const auto n = static_cast<std::uint32_t>(join.parent.size());
  ContourTree ct;
  ct.flags.assign(n, 0);
  std::vector<std::uint8_t>& up = join.degree;     // children in the join tree (higher neighbours)
  std::vector<std::uint8_t>& down = split.degree;  // children in the split tree (lower neighbours)
  auto isLeaf = [&](Vertex v) { return (up[v] == 0 && down[v] == 1) || (down[v] == 0 && up[v] == 1); };

  std::vector<Vertex> stack;
  stack.reserve(n / 8 + 16);
  for (Vertex v = 0; v < n; ++v)
    if (isLeaf(v)) stack.push_back(v);

  ct.next.assign(n, kNoVertex);
  ct.peeled.reserve(n > 0 ? n - 1 : 0);
  std::uint32_t remaining = n;
  while (remaining > 1 && !stack.empty()) {
    const Vertex v = stack.back();
    stack.pop_back();
    if ((ct.flags[v] & kPeeled) || !isLeaf(v)) continue;
    Vertex w;
    if (up[v] == 0) {  // upper leaf: its join-tree edge goes down
      w = liveParent(join.parent, ct.flags, kGoneFromJoin, v);
      ct.flags[v] |= kDown | kGoneFromSplit | kGoneFromJoin;
      --up[w];
    } else {           // lower leaf: its split-tree edge goes up
      w = liveParent(split.parent, ct.flags, kGoneFromSplit, v);
      ct.flags[v] |= kGoneFromJoin | kGoneFromSplit;
      --down[w];
    }
    ct.flags[v] |= kPeeled;
    ct.next[v] = w;
    ct.peeled.push_back(v);
    --remaining;
    if (isLeaf(w)) stack.push_back(w);
  }
  for (auto& f : ct.flags) f &= kDown;
  return ct;
}

}  // namespace lwv::kernel::topology
