#include "topology/merge_tree.hpp"

#include <array>

#include "topology/vertex_order.hpp"

namespace lwv::kernel::topology {

namespace {

// Root of v's component, halving the path as it goes.
inline Vertex findRoot(std::vector<Vertex>& uf, Vertex v) {
  while (uf[v] != v) {
    uf[v] = uf[uf[v]];
    v = uf[v];
  }
  return v;
}

template <typename Iterator>
MergeTree sweepIn(const Grid& grid, const lwv::VolumeView& volume, Iterator begin, Iterator end, bool down) {
  const std::uint32_t n = grid.size();
  MergeTree tree{std::vector<Vertex>(n, kNoVertex), std::vector<std::uint8_t>(n, 0), {}};
  // An extremum is older than another if the sweep met it first.
  auto older = [&](Vertex a, Vertex b) { return down ? precedes(volume, b, a) : precedes(volume, a, b); };
  // uf[v] == kNoVertex: not swept yet. The newest vertex becomes the root of the components it
  // joins, so a root is always its component's latest vertex and the tree edge from a component
  // to v is simply root → v. extremum[root] is the oldest extremum of the root's component.
  std::vector<Vertex> uf(n, kNoVertex), extremum(n);
  std::array<Vertex, 14> merged;
  for (Iterator it = begin; it != end; ++it) {
    const Vertex v = *it;
    uf[v] = v;
    int joined = 0;
    grid.forEachNeighbor(v, [&](Vertex u) {
      if (uf[u] == kNoVertex) return;
      const Vertex r = findRoot(uf, u);
      if (r == v) return;
      tree.parent[r] = v;
      uf[r] = v;
      merged[joined++] = extremum[r];
    });
    tree.degree[v] = static_cast<std::uint8_t>(joined);
    if (joined == 0) {
      extremum[v] = v;
      continue;
    }
    int elder = 0;
    for (int k = 1; k < joined; ++k)
      if (older(merged[k], merged[elder])) elder = k;
    extremum[v] = merged[elder];
    for (int k = 0; k < joined; ++k)
      if (k != elder) tree.pairs.push_back({merged[k], v});
  }
  return tree;
}

}  // namespace

MergeTree computeMergeTree(const Grid& grid, const lwv::VolumeView& volume, const std::vector<Vertex>& order,
                           Sweep sweep) {
  return sweep == Sweep::Down ? sweepIn(grid, volume, order.rbegin(), order.rend(), true)
                              : sweepIn(grid, volume, order.begin(), order.end(), false);
}

}  // namespace lwv::kernel::topology
