#include "topology/voxel_segments.hpp"

#include <array>
#include <atomic>

#include "topology/keys.hpp"
#include "topology/neighbourhood_scan.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {

constexpr std::uint32_t kUnknown = 0xFFFFFFFFu;
constexpr std::uint64_t kChunk = 1u << 16;  // voxels handed out at a time

// The contour tree over the candidates as seen by a descent, rooted at its lowest vertex.
//
// A vertex x between a node y above it and x's minimum m lies on the tree path from y to m, which
// is monotone; x's arc is where that path crosses x's value. The path climbs from y to the
// lowest common ancestor of y and m, then comes down m's ancestors. Descents are long where a
// big contour sweeps past many small features (a noisy background puts tens of thousands of
// saddles between two adjacent grey values). The nodes are stored in preorder, heavy child first
// (heavy-path decomposition): along a heavy path the ancestors of a node are the nodes just
// before it in the array, so each part of the path is searched by galloping down the array and
// halving, O(log distance) probes mostly within a few cache lines, and O(log n) heavy paths.
// "Is an ancestor of" is read off preorder intervals. (Skew-binary jump pointers, Myers 1983,
// took 10–15 % longer.)
class Descent {
 public:
  /// `keyOf(c)`: the orderKey of compact id c; `edgeArc` as in skeleton.hpp. Consumes the tree
  /// (its next[] become the parents).
  template <typename KeyOf>
  Descent(ContourTree& tree, KeyOf keyOf, const std::vector<std::uint32_t>& edgeArc) {
    const auto n = static_cast<std::uint32_t>(tree.next.size());
    if (n > 0) build(tree, keyOf, edgeArc);
  }

  // The arc of a vertex at `self` (an orderKey) whose minimum is `minimum` (a compact id), from
  // a node on its way down (key above `self`), given by its preorder number `above`.
  std::uint32_t arcFrom(std::uint32_t above, std::uint64_t self, std::uint32_t minimum) const {
    std::uint32_t y = above;
    const std::uint32_t m = preorder_[minimum];
    if (!holds(y, m)) {
      // Up from y while below the common ancestor and above `self`.
      const std::uint32_t a = lastAncestor(y, [&](std::uint32_t c) { return nodes_[c].key > self && !holds(c, m); });
      const std::uint32_t p = parent(a);
      if (nodes_[p].key < self) return arc_[a];  // the edge from a to p crosses `self`
      y = p;  // the common ancestor, above `self`
    }
    // Up from the minimum while below `self` and below y.
    return arc_[lastAncestor(m, [&](std::uint32_t c) { return nodes_[c].key < self && !holds(c, y); })];
  }

  /// The preorder number of compact id c.
  std::uint32_t preorderOf(std::uint32_t c) const { return preorder_[c]; }
  /// The key of the node numbered p.
  std::uint64_t keyAt(std::uint32_t p) const { return nodes_[p].key; }

 private:
  // What a search's probes read of a node (indexed by preorder), in 16 bytes: a probe reads one
  // cache line (the edge's arc, read once per search, is kept apart). A node p is the first
  // child of p − 1, on its heavy path, exactly when p − 1 has a subtree of more than itself; then
  // its parent is p − 1 and `link` names the top of the heavy path. At the top of a heavy path
  // `link` names the parent (kNoVertex at the root).
  struct Node {
    std::uint64_t key = 0;  // the orderKey
    std::uint32_t link = kNoVertex;
    std::uint32_t size = 1;  // of the subtree: [p, p + size)
  };
  static_assert(sizeof(Node) == 16);

  bool holds(std::uint32_t a, std::uint32_t c) const { return c - a < nodes_[a].size; }
  bool onHeavyPathOfParent(std::uint32_t p) const { return p > 0 && nodes_[p - 1].size > 1; }
  std::uint32_t parent(std::uint32_t p) const { return onHeavyPathOfParent(p) ? p - 1 : nodes_[p].link; }
  std::uint32_t headOf(std::uint32_t p) const { return onHeavyPathOfParent(p) ? nodes_[p].link : p; }

  // The last of c's ancestors (c included) for which `holds`, which holds for c and, along the
  // ancestors, holds up to some node and not after it.
  template <typename Predicate>
  std::uint32_t lastAncestor(std::uint32_t c, Predicate holds) const {
    while (true) {
      // c's ancestors up to the top of its heavy path are c − 1, c − 2, …, head: gallop down the
      // array (strides 1, 2, 4, …), then halve the last stride.
      const std::uint32_t head = headOf(c);
      std::uint32_t good = c, bad = kNoVertex;
      for (std::uint32_t stride = 1;; stride *= 2) {
        if (good - head <= stride) {
          if (holds(head)) good = head;
          else bad = head;
          break;
        }
        if (!holds(good - stride)) {
          bad = good - stride;
          break;
        }
        good -= stride;
      }
      if (bad != kNoVertex) {
        while (good - bad > 1) {
          const std::uint32_t middle = bad + (good - bad) / 2;
          if (holds(middle)) good = middle;
          else bad = middle;
        }
        return good;
      }
      // All of the heavy path holds: on to the next one up.
      const std::uint32_t p = nodes_[head].link;
      if (p == kNoVertex || !holds(p)) return head;
      c = p;
    }
  }

  // Roots the tree at its lowest vertex: the edges to next[] already form a tree rooted at the
  // last vertex peeled, so only the path between the two turns around. Subtree sizes are summed
  // in the peel order (children before parents), the path last; preorder numbers are handed out
  // in the reverse order, parents first, the largest child right after its parent (so that a
  // heavy path is a run of the array).
  template <typename KeyOf>
  void build(ContourTree& tree, KeyOf keyOf, const std::vector<std::uint32_t>& edgeArc) {
    const auto n = static_cast<std::uint32_t>(tree.next.size());
    std::uint32_t root = 0;
    for (std::uint32_t c = 1; c < n; ++c)
      if (keyOf(c) < keyOf(root)) root = c;
    std::vector<std::uint32_t>& parent = tree.next;  // turned into the parents in place
    std::vector<std::uint32_t> path;                 // root … the last vertex peeled
    for (std::uint32_t c = root; c != kNoVertex; c = parent[c]) path.push_back(c);
    for (std::size_t i = path.size(); i-- > 1;) parent[path[i]] = path[i - 1];
    parent[root] = kNoVertex;
    std::vector<std::uint8_t> onPath(n, 0);
    for (const std::uint32_t c : path) onPath[c] = 1;

    std::vector<std::uint32_t> size(n, 1), heavy(n, kNoVertex);
    const auto addToParent = [&](std::uint32_t c) {
      const std::uint32_t p = parent[c];
      size[p] += size[c];
      if (heavy[p] == kNoVertex || size[c] > size[heavy[p]]) heavy[p] = c;
    };
    for (const std::uint32_t c : tree.peeled)
      if (!onPath[c]) addToParent(c);
    for (std::size_t i = path.size(); i-- > 1;) addToParent(path[i]);

    preorder_.assign(n, 0);
    nodes_.resize(n);
    arc_.assign(n, kUnknown);
    // Once x is numbered its size is in its node, and size[x] becomes the next free number among
    // x's other children (one array less at the peak).
    std::vector<std::uint32_t>& cursor = size;
    // The number of the top of placed x's heavy path (the array's nodes are not all placed yet,
    // so this reads `heavy`, not the sizes).
    const auto headNumber = [&](std::uint32_t x) {
      return parent[x] != kNoVertex && heavy[parent[x]] == x ? nodes_[preorder_[x]].link : preorder_[x];
    };
    const auto place = [&](std::uint32_t x) {
      const std::uint32_t p = parent[x];
      std::uint32_t number = 0;
      if (p != kNoVertex && heavy[p] == x) {
        number = preorder_[p] + 1;
      } else if (p != kNoVertex) {
        number = cursor[p];
        cursor[p] += size[x];
      }
      preorder_[x] = number;
      Node& node = nodes_[number];
      node.key = keyOf(x);
      node.size = size[x];
      cursor[x] = number + 1 + (heavy[x] != kNoVertex ? size[heavy[x]] : 0);
      if (p == kNoVertex) return;
      node.link = heavy[p] == x ? headNumber(p) : preorder_[p];
      arc_[number] = edgeArc[onPath[x] ? p : x];  // the edge's owner: next[] pointed the other way on the path
    };
    for (const std::uint32_t c : path) place(c);
    for (std::size_t i = tree.peeled.size(); i-- > 0;)
      if (!onPath[tree.peeled[i]]) place(tree.peeled[i]);
  }

  std::vector<Node> nodes_;              // by preorder
  std::vector<std::uint32_t> arc_;       // by preorder: the arc of the edge to the parent
  std::vector<std::uint32_t> preorder_;  // per compact id
};

// What a placement reads of a skeleton arc: its lower end, where a voxel below it goes on from.
struct ArcEnd {
  std::uint64_t key = 0;
  std::uint32_t node = 0;  // the descent's preorder number
};

std::vector<ArcEnd> lowerEnds(const Skeleton& skeleton, const Descent& descent) {
  std::vector<ArcEnd> ends(skeleton.arcs.size());
  for (std::size_t a = 0; a < ends.size(); ++a) {
    const std::uint32_t lower = descent.preorderOf(skeleton.nodes[skeleton.arcs[a].lower]);
    ends[a] = {descent.keyAt(lower), lower};
  }
  return ends;
}

// Places the voxels that are not candidates; `segment` holds the candidates' segments already.
class Placement {
 public:
  Placement(const Grid& grid, const std::vector<std::uint8_t>& step, const std::vector<std::uint32_t>& minimumOf,
            const CandidateContourTree& ct, const Descent& descent, std::vector<std::uint32_t>& segment)
      : grid_(grid), step_(step), minimumOf_(minimumOf), ct_(ct), descent_(descent),
        lowerEnds_(lowerEnds(ct.skeleton, descent)), arcs_(static_cast<std::uint32_t>(ct.skeleton.arcs.size())),
        segment_(segment) {
    for (int k = 0; k < 14; ++k) offsets_[static_cast<std::size_t>(k)] = grid.offset(k);
  }

  // Each unplaced voxel walks up its steps to a placed one, then every voxel of the walk takes its
  // segment from the one above it. The result does not depend on which thread places a voxel
  // first: the threads share `segment`, in chunks (noisy regions cost far more than smooth ones).
  template <typename Key>
  void run(Key key) const {
    forEachChunk(grid_.size(), kChunk, topologyThreads(), [&](std::uint64_t begin, std::uint64_t end) {
      std::vector<Vertex> walk;
      for (auto v = static_cast<Vertex>(begin); v < end; ++v) {
        if (load(v) != kUnknown) continue;
        walk.clear();
        std::uint32_t above;
        for (Vertex u = v;;) {
          walk.push_back(u);
          u = neighbour(u, stepUp(step_[u]));
          if ((above = load(u)) != kUnknown) break;
        }
        for (std::size_t i = walk.size(); i-- > 0;) {
          const Vertex x = walk[i];
          above = segmentBelow(x, orderKey(key(x), x), above);
          store(x, above);
        }
      }
    });
  }

 private:
  // The segment of x (key `self`, not a candidate) from the segment of a vertex above it on its
  // monotone path: the same arc while that arc reaches below x; otherwise x's arc is found by a
  // descent from that arc's lower node (or from the node itself) to x's minimum. (Tried and
  // dropped: first testing the arcs of x's neighbours and of the last searches, in O(1) each: in
  // a noisy background they seldom hold x, and testing them cost more than it saved.)
  std::uint32_t segmentBelow(Vertex x, std::uint64_t self, std::uint32_t above) const {
    std::uint32_t from;
    if (above < arcs_) {
      if (lowerEnds_[above].key < self) return above;
      from = lowerEnds_[above].node;
    } else {
      from = descent_.preorderOf(ct_.skeleton.nodes[above - arcs_]);
    }
    return descent_.arcFrom(from, self, minimumOf_[x]);
  }

  Vertex neighbour(Vertex v, int k) const {
    return static_cast<Vertex>(std::int64_t{v} + offsets_[static_cast<std::size_t>(k)]);
  }
  std::uint32_t load(Vertex v) const {
    return std::atomic_ref<std::uint32_t>(segment_[v]).load(std::memory_order_relaxed);
  }
  void store(Vertex v, std::uint32_t s) const {
    std::atomic_ref<std::uint32_t>(segment_[v]).store(s, std::memory_order_relaxed);
  }

  const Grid& grid_;
  const std::vector<std::uint8_t>& step_;
  const std::vector<std::uint32_t>& minimumOf_;
  const CandidateContourTree& ct_;
  const Descent& descent_;
  const std::vector<ArcEnd> lowerEnds_;
  const std::uint32_t arcs_;
  std::vector<std::uint32_t>& segment_;
  std::array<std::int64_t, 14> offsets_;
};

}  // namespace

std::vector<std::uint32_t> voxelSegments(const Grid& grid, const lwv::VolumeView& volume,
                                         const std::vector<std::uint8_t>& step,
                                         const std::vector<std::uint32_t>& minimumOf, const CandidateContourTree& ct) {
  const CandidateSet& candidates = ct.candidates;
  std::vector<std::uint32_t> segment;
  withKeys(volume, [&](auto key) {
    const Descent descent(ct.tree, [&](std::uint32_t c) { return orderKey(key(candidates.vertex(c)), candidates.vertex(c)); },
                          ct.edgeArc);
    // The tree is all in the descent now. The voxels' array only now, for the lower peak: the
    // descent's build needs more memory than it keeps.
    ContourTree().swap(ct.tree);
    std::vector<std::uint32_t>().swap(ct.edgeArc);
    segment.assign(grid.size(), kUnknown);
    for (std::uint32_t c = 0; c < candidates.size(); ++c) segment[candidates.vertex(c)] = ct.candidateSegment[c];
    Placement(grid, step, minimumOf, ct, descent, segment).run(key);
    return 0;
  });
  return segment;
}

}  // namespace lwv::kernel::topology
