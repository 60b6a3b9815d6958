#include "topology/merge_tree.hpp"

#include <array>

#include "topology/union_find.hpp"
#include "topology/vertex_order.hpp"

namespace lwv::kernel::topology {

namespace {

// Randomized linking (Goel, Khanna, Larkin & Tarjan 2014): the root of higher pseudo-random
// priority wins. Together with path halving this keeps finds short without a rank array.
inline std::uint32_t priority(Vertex v) { return v * 0x9E3779B1u; }

template <typename Iterator>
MergeTree sweepIn(const Grid& grid, const lwv::VolumeView& volume, Iterator begin, Iterator end, bool down) {
  const std::uint32_t n = grid.size();
  MergeTree tree{std::vector<Vertex>(n, kNoVertex), {}, {}};
  // An extremum is older than another if the sweep met it first.
  auto older = [&](Vertex a, Vertex b) { return down ? precedes(volume, b, a) : precedes(volume, a, b); };
  // uf[v] == kNoVertex: not swept yet. Per component root: tail = the vertex swept last (the
  // tree edge from a component to the vertex that extends it starts there), oldest = the oldest
  // extremum (it survives merges by the elder rule).
  std::vector<Vertex> uf(n, kNoVertex), tail(n), oldest(n);
  std::array<Vertex, 14> merged;
  for (Iterator it = begin; it != end; ++it) {
    const Vertex v = *it;
    uf[v] = v;
    Vertex root = v;
    int joined = 0;
    grid.forEachNeighbor(v, [&](Vertex u) {
      if (uf[u] == kNoVertex) return;
      const Vertex r = findRoot(uf, u);
      if (r == root) return;
      tree.parent[tail[r]] = v;
      merged[joined++] = oldest[r];
      const Vertex winner = priority(r) > priority(root) ? r : root;
      uf[winner == r ? root : r] = winner;
      root = winner;
    });
    tail[root] = v;
    if (joined == 0) {
      oldest[root] = v;
      continue;
    }
    int elder = 0;
    for (int k = 1; k < joined; ++k)
      if (older(merged[k], merged[elder])) elder = k;
    oldest[root] = merged[elder];
    for (int k = 0; k < joined; ++k)
      if (k != elder) tree.pairs.push_back({merged[k], v});
  }
  std::vector<Vertex>().swap(uf);
  std::vector<Vertex>().swap(tail);
  std::vector<Vertex>().swap(oldest);
  // Children per vertex, counted once the sweep's scratch memory is free.
  tree.degree.assign(n, 0);
  for (Vertex v = 0; v < n; ++v)
    if (tree.parent[v] != kNoVertex) ++tree.degree[tree.parent[v]];
  return tree;
}

}  // namespace

MergeTree computeMergeTree(const Grid& grid, const lwv::VolumeView& volume, const std::vector<Vertex>& order,
                           Sweep sweep) {
  return sweep == Sweep::Down ? sweepIn(grid, volume, order.rbegin(), order.rend(), true)
                              : sweepIn(grid, volume, order.begin(), order.end(), false);
}

}  // namespace lwv::kernel::topology
