#include "topology/voxel_segments.hpp"

#include <array>
#include <atomic>

#include "topology/keys.hpp"
#include "topology/neighbourhood_scan.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {

constexpr std::uint32_t kUnknown = 0xFFFFFFFFu;

// The contour tree over the candidates as seen by a descent. Each edge is named by the vertex
// that owns it (c, from c to next[c]); for the searches the tree is rooted at its lowest vertex.
//
// A vertex x between a node y above it and x's minimum m lies on the tree path from y to m, which
// is monotone; x's edge is where that path crosses x's value. The path climbs from y to the
// lowest common ancestor of y and m, then comes down m's ancestors. Descents are long where a
// big contour sweeps past many small features (a noisy background puts tens of thousands of
// saddles between two adjacent grey values), so each part of the path is searched with skew-binary
// jump pointers (Myers 1983), O(log depth) steps, and "is an ancestor of" is read off preorder
// intervals.
class Descent {
 public:
  Descent(const ContourTree& tree, const std::vector<std::uint64_t>& keys) : tree_(tree) {
    const auto n = static_cast<std::uint32_t>(tree.next.size());
    nodes_.resize(n);
    for (std::uint32_t c = 0; c < n; ++c) nodes_[c].key = keys[c];
    if (n > 0) rootAndNumber(n);
  }

  // The edge of the vertex at `self` (an orderKey) whose minimum is `minimum`, from a node `above`
  // on its way down (key above `self`).
  std::uint32_t edgeFrom(std::uint32_t above, std::uint64_t self, std::uint32_t minimum) const {
    std::uint32_t y = above;
    if (!ancestorOf(y, minimum)) {
      // Up from y while below the common ancestor and above `self`.
      const Node& m = nodes_[minimum];
      const std::uint32_t a = lastAncestor(y, [&](const Node& c) { return c.key > self && !c.holds(m); });
      const std::uint32_t p = nodes_[a].parent;
      if (nodes_[p].key < self) return edgeToParent(a);  // the edge from a to p crosses `self`
      y = p;  // the common ancestor, above `self`
    }
    // Up from the minimum while below `self` and below y.
    const Node& top = nodes_[y];
    return edgeToParent(lastAncestor(minimum, [&](const Node& c) { return c.key < self && !top.isIn(c); }));
  }

  // The lower end of an edge.
  std::uint32_t lowerEnd(std::uint32_t edge) const { return tree_.goesDown(edge) ? tree_.next[edge] : edge; }
  std::uint64_t key(std::uint32_t c) const { return nodes_[c].key; }

 private:
  // What a search reads of a node, in one cache line.
  struct alignas(32) Node {
    std::uint64_t key = 0;  // orderKey
    std::uint32_t parent = kNoVertex, jump = 0;
    std::uint32_t begin = 0, size = 1;  // preorder interval of the subtree
    bool holds(const Node& other) const { return other.begin >= begin && other.begin < begin + size; }
    bool isIn(const Node& other) const { return other.holds(*this); }
  };

  // The last of c's ancestors (c included) for which `holds`, which holds for c and, along the
  // ancestors, holds up to some node and not after it.
  template <typename Predicate>
  std::uint32_t lastAncestor(std::uint32_t c, Predicate holds) const {
    while (nodes_[c].parent != kNoVertex && holds(nodes_[nodes_[c].parent]))
      c = holds(nodes_[nodes_[c].jump]) ? nodes_[c].jump : nodes_[c].parent;
    return c;
  }

  bool ancestorOf(std::uint32_t a, std::uint32_t c) const { return nodes_[a].holds(nodes_[c]); }

  // Roots the tree at its lowest vertex, then numbers it: preorder intervals by sizes summed
  // leaves-up and handed out root-down in breadth-first order, which also puts parents before
  // children for the jump pointers (no recursion: trees can be deep). Rooted at the global
  // minimum, a descent to a voxel's (nearby) minimum mostly runs toward the root and leaves that
  // direction late, so the climb from the node above finds the crossing in a few steps.
  void rootAndNumber(std::uint32_t n) {
    std::uint32_t root = 0;
    for (std::uint32_t c = 1; c < n; ++c)
      if (nodes_[c].key < nodes_[root].key) root = c;
    // Neighbours per vertex (CSR) from the edges c – next[c].
    std::vector<std::uint32_t> start(n + 1, 0), around;
    for (std::uint32_t c = 0; c < n; ++c)
      if (tree_.next[c] != kNoVertex) ++start[c + 1], ++start[tree_.next[c] + 1];
    for (std::uint32_t c = 0; c < n; ++c) start[c + 1] += start[c];
    around.resize(start[n]);
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::uint32_t c = 0; c < n; ++c)
        if (tree_.next[c] != kNoVertex) around[fill[c]++] = tree_.next[c], around[fill[tree_.next[c]]++] = c;
    }
    std::vector<std::uint32_t> bfs;
    bfs.reserve(n);
    bfs.push_back(root);
    for (std::size_t head = 0; head < bfs.size(); ++head) {
      const std::uint32_t x = bfs[head];
      for (std::uint32_t i = start[x]; i < start[x + 1]; ++i)
        if (around[i] != nodes_[x].parent) {
          nodes_[around[i]].parent = x;
          bfs.push_back(around[i]);
        }
    }
    for (std::size_t i = bfs.size(); i-- > 1;) nodes_[nodes_[bfs[i]].parent].size += nodes_[bfs[i]].size;
    std::vector<std::uint32_t> depth(n, 0);
    for (std::uint32_t x : bfs) {
      std::uint32_t cursor = nodes_[x].begin + 1;
      for (std::uint32_t i = start[x]; i < start[x + 1]; ++i)
        if (around[i] != nodes_[x].parent) {
          nodes_[around[i]].begin = cursor;
          cursor += nodes_[around[i]].size;
        }
      const std::uint32_t p = nodes_[x].parent;
      if (p == kNoVertex) {
        nodes_[x].jump = x;
        continue;
      }
      depth[x] = depth[p] + 1;
      const std::uint32_t j = nodes_[p].jump;
      nodes_[x].jump = depth[p] - depth[j] == depth[j] - depth[nodes_[j].jump] ? nodes_[j].jump : p;
    }
  }

  // The edge between c and its parent p, named by its owner.
  std::uint32_t edgeToParent(std::uint32_t c) const { return tree_.next[c] == nodes_[c].parent ? c : nodes_[c].parent; }

  const ContourTree& tree_;
  std::vector<Node> nodes_;  // per compact id
};

template <typename Key>
void resolveEdges(const Grid& grid, Key key, const std::vector<std::uint8_t>& step,
                  const std::vector<std::uint32_t>& minimumOf, const CandidateSet& candidates, const Descent& descent,
                  std::vector<std::uint32_t>& edge) {
  std::array<std::int64_t, 14> offsets;
  for (int k = 0; k < 14; ++k) offsets[static_cast<std::size_t>(k)] = grid.offset(k);
  auto load = [&](Vertex v) { return std::atomic_ref<std::uint32_t>(edge[v]).load(std::memory_order_relaxed); };
  // The result does not depend on which slab resolves a vertex first: the slabs share `edge`.
  forEachSlab(grid.size(), topologyThreads(), [&](unsigned, std::uint64_t begin, std::uint64_t end) {
    std::vector<Vertex> walk;
    for (auto v = static_cast<Vertex>(begin); v < end; ++v) {
      if (candidates.contains(v) || load(v) != kUnknown) continue;
      // Up the monotone path to a candidate (a node) or a resolved vertex (an edge).
      walk.clear();
      Vertex u = v;
      std::uint32_t node = kNoVertex, current = kUnknown;
      while (true) {
        walk.push_back(u);
        const Vertex w = static_cast<Vertex>(std::int64_t{u} + offsets[static_cast<std::size_t>(stepUp(step[u]))]);
        if (candidates.contains(w)) {
          node = candidates.idOf(w);
          break;
        }
        current = load(w);
        if (current != kUnknown) break;
        u = w;
      }
      // Back down, each vertex's edge from the one above it.
      for (std::size_t i = walk.size(); i-- > 0;) {
        const Vertex x = walk[i];
        const std::uint64_t self = orderKey(key(x), x);
        if (node != kNoVertex) {
          current = descent.edgeFrom(node, self, minimumOf[x]);
          node = kNoVertex;
        } else if (const std::uint32_t lower = descent.lowerEnd(current); descent.key(lower) > self) {
          current = descent.edgeFrom(lower, self, minimumOf[x]);
        }
        std::atomic_ref<std::uint32_t>(edge[x]).store(current, std::memory_order_relaxed);
      }
    }
  });
}

}  // namespace

std::vector<std::uint32_t> voxelSegments(const Grid& grid, const lwv::VolumeView& volume,
                                         const std::vector<std::uint8_t>& step,
                                         const std::vector<std::uint32_t>& minimumOf, const CandidateContourTree& ct) {
  const CandidateSet& candidates = ct.candidates;
  std::vector<std::uint32_t> segment(grid.size(), kUnknown);
  withKeys(volume, [&](auto key) {
    std::vector<std::uint64_t> keys(candidates.size());
    for (std::uint32_t c = 0; c < candidates.size(); ++c) keys[c] = orderKey(key(candidates.vertex(c)), candidates.vertex(c));
    const Descent descent(ct.tree, keys);
    resolveEdges(grid, key, step, minimumOf, candidates, descent, segment);
    return 0;
  });
  // Edges → arcs, candidates → their own segments.
  forEachSlab(grid.size(), topologyThreads(), [&](unsigned, std::uint64_t begin, std::uint64_t end) {
    for (auto v = static_cast<Vertex>(begin); v < end; ++v)
      segment[v] = candidates.contains(v) ? ct.skeleton.segment[candidates.idOf(v)] : ct.edgeArc[segment[v]];
  });
  return segment;
}

}  // namespace lwv::kernel::topology
