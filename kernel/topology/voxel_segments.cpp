#include "topology/voxel_segments.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <stdexcept>

#include "topology/keys.hpp"
#include "topology/neighbourhood_scan.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {

constexpr std::uint32_t kUnknown = 0xFFFFFFFFu;

// The skeleton as seen by a descent: a tree over the critical nodes, rooted at the lowest one
// (rooted_skeleton.hpp), each arc the edge from its child end to its parent end. (The regular
// candidates inside the arcs are left out: the arc a search ends on is the same, and the tree is
// half the size.)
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
  /// `keyOf(k)`: the orderKey of skeleton node k.
  template <typename KeyOf>
  Descent(const RootedSkeleton& tree, KeyOf keyOf) {
    if (!tree.up.empty()) build(tree, keyOf);
  }

  // Where the last searches up from a node ended, per value (1024 slots): in a noisy
  // background a search climbs thousands of saddles of the trunk it hangs on (adjacent grey values
  // are far apart in the total order, each holding a saddle of every small feature), and the
  // voxels of one value that a thread places one after another cross that trunk close together,
  // so a search that starts where the last one of its value ended probes a few cache lines, not
  // ~20. One per thread.
  class Fingers {
   public:
    Fingers() { at_.fill(kNoVertex); }
    // By the value's key folded to 10 bits: a byte's own value, and a float's exponent and
    // leading mantissa bits (its low bits are often all zero).
    std::uint32_t& of(std::uint64_t self) {
      const auto key = static_cast<std::uint32_t>(self >> 32);
      return at_[(key ^ (key >> 10) ^ (key >> 20)) & (at_.size() - 1)];
    }

   private:
    std::array<std::uint32_t, 1024> at_;
  };

  // The arc of a vertex at `self` (an orderKey) whose minimum is the node numbered `minimum`,
  // from a node on its way down (key above `self`), given by its preorder number `above`.
  std::uint32_t arcFrom(std::uint32_t above, std::uint64_t self, std::uint32_t minimum, Fingers& fingers) const {
    std::uint32_t y = above;
    const std::uint32_t m = minimum;
    if (!holds(y, m)) {
      // Up from y while below the common ancestor and above `self`.
      std::uint32_t& finger = fingers.of(self);
      const std::uint32_t a =
          lastAncestorNear(y, finger, [&](std::uint32_t c) { return nodes_[c].key > self && !holds(c, m); });
      finger = a;
      const std::uint32_t p = parent(a);
      if (nodes_[p].key < self) return arc_[a];  // the edge from a to p crosses `self`
      y = p;  // the common ancestor, above `self`
    }
    // Up from the minimum while below `self` and below y.
    return arc_[lastAncestor(m, [&](std::uint32_t c) { return nodes_[c].key < self && !holds(c, y); })];
  }

  /// The preorder number of skeleton node k.
  std::uint32_t preorderOf(std::uint32_t k) const { return preorder_[k]; }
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
      const std::uint32_t head = headOf(c);
      const std::uint32_t last = lastOnHeavyPath(c, head, holds);
      if (last != kNoVertex) return last;
      // All of the heavy path holds: on to the next one up.
      const std::uint32_t p = nodes_[head].link;
      if (p == kNoVertex || !holds(p)) return head;
      c = p;
    }
  }

  // The same, the search starting at `finger` when that is on c's heavy path at or above c (any
  // node there is an ancestor of c): up from it if it holds, else down from it towards c.
  template <typename Predicate>
  std::uint32_t lastAncestorNear(std::uint32_t c, std::uint32_t finger, Predicate holds) const {
    const std::uint32_t head = headOf(c);
    if (finger - head > c - head) return lastAncestor(c, holds);  // elsewhere (or kNoVertex)
    if (holds(finger)) {
      const std::uint32_t last = lastOnHeavyPath(finger, head, holds);
      if (last != kNoVertex) return last;
      const std::uint32_t p = nodes_[head].link;
      if (p == kNoVertex || !holds(p)) return head;
      return lastAncestor(p, holds);
    }
    std::uint32_t bad = finger;
    for (std::uint32_t stride = 1;; stride *= 2) {
      if (c - bad <= stride) return halve(bad, c, holds);
      if (holds(bad + stride)) return halve(bad, bad + stride, holds);
      bad += stride;
    }
  }

  // On the heavy path from `good` (which holds) up to its top `head` — the nodes good − 1,
  // good − 2, …, head —: the last that holds, or kNoVertex if all do. Gallops down the array
  // (strides 1, 2, 4, …), then halves the last stride.
  template <typename Predicate>
  std::uint32_t lastOnHeavyPath(std::uint32_t good, std::uint32_t head, Predicate holds) const {
    for (std::uint32_t stride = 1;; stride *= 2) {
      if (good - head <= stride) return holds(head) ? kNoVertex : halve(head, good, holds);
      if (!holds(good - stride)) return halve(good - stride, good, holds);
      good -= stride;
    }
  }

  // Between `bad` (which does not hold) and the higher-numbered `good` (which does) on one heavy
  // path: the lowest-numbered node that holds.
  template <typename Predicate>
  static std::uint32_t halve(std::uint32_t bad, std::uint32_t good, Predicate holds) {
    while (good - bad > 1) {
      const std::uint32_t middle = bad + (good - bad) / 2;
      if (holds(middle)) good = middle;
      else bad = middle;
    }
    return good;
  }

  // Preorder numbers are handed out parents first (the rooted skeleton's peel order reversed),
  // the largest child right after its parent, so that a heavy path is a run of the array. What
  // the numbering reads and writes of a node's parent is in one place (`Numbering`): the parent
  // is mostly far away in the peel order, one cache miss.
  template <typename KeyOf>
  void build(const RootedSkeleton& tree, KeyOf keyOf) {
    const auto n = static_cast<std::uint32_t>(tree.up.size());
    // The keys first, in node order: the nodes' vertices and values are then read in grid order.
    std::vector<std::uint64_t> key(n);
    for (std::uint32_t k = 0; k < n; ++k) key[k] = keyOf(k);
    struct Numbering {
      std::uint32_t heavy;     // the heavy child
      std::uint32_t number;    // once numbered: its preorder number,
      std::uint32_t nextFree;  // the next free one in its subtree for a light child,
      std::uint32_t top;       // and the number of the top of its heavy path
    };
    std::vector<Numbering> at(n);
    for (std::uint32_t k = 0; k < n; ++k) at[k].heavy = tree.subtree[k].heavy;
    nodes_.resize(n);
    arc_.resize(n);
    const auto place = [&](std::uint32_t x) {
      const RootedSkeleton::Up& up = tree.up[x];
      const RootedSkeleton::Subtree& subtree = tree.subtree[x];
      Numbering& self = at[x];
      std::uint32_t link = kNoVertex;
      if (up.parent == kNoVertex) {
        self.number = self.top = 0;
      } else {
        Numbering& parent = at[up.parent];
        const bool heavy = parent.heavy == x;
        if (heavy) {
          self.number = parent.number + 1;
        } else {
          self.number = parent.nextFree;
          parent.nextFree += subtree.size;
        }
        self.top = heavy ? parent.top : self.number;
        link = heavy ? parent.top : parent.number;  // on the parent's heavy path its top; else the parent
      }
      self.nextFree = self.number + 1 + subtree.heavySize;
      nodes_[self.number] = {key[x], link, subtree.size};
      arc_[self.number] = up.arc;
    };
    place(tree.root);
    for (std::size_t i = tree.peeled.size(); i-- > 0;) place(tree.peeled[i]);
    preorder_.resize(n);
    for (std::uint32_t k = 0; k < n; ++k) preorder_[k] = at[k].number;
  }

  std::vector<Node> nodes_;              // by preorder
  std::vector<std::uint32_t> arc_;       // by preorder: the arc to the parent
  std::vector<std::uint32_t> preorder_;  // per skeleton node
};

// What a placement reads of a skeleton arc: its lower end, where a voxel below it goes on from.
struct ArcEnd {
  std::uint64_t key = 0;
  std::uint32_t node = 0;  // the descent's preorder number
};

std::vector<ArcEnd> lowerEnds(const Skeleton& skeleton, const Descent& descent) {
  std::vector<ArcEnd> ends(skeleton.arcs.size());
  for (std::size_t a = 0; a < ends.size(); ++a) {
    const std::uint32_t lower = descent.preorderOf(skeleton.arcs[a].lower);
    ends[a] = {descent.keyAt(lower), lower};
  }
  return ends;
}

// Per minimum (by number, extrema.hpp): its node's preorder number. A table the size of the
// minima, mostly in cache, which a descent reads first.
std::vector<std::uint32_t> minimumNodes(const CandidateContourTree& ct, const Descent& descent) {
  const auto arcs = static_cast<std::uint32_t>(ct.skeleton.arcs.size());
  std::vector<std::uint32_t> nodes(ct.extrema.minima.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const std::uint32_t segment = ct.candidateSegment[ct.extrema.minima[k]];
    if (segment < arcs) throw std::logic_error("topology: a minimum is not a contour-tree node");
    nodes[k] = descent.preorderOf(segment - arcs);
  }
  return nodes;
}

// Places the voxels that are not candidates; `segment` holds the candidates' segments already.
class Placement {
 public:
  Placement(const Grid& grid, const std::vector<std::uint8_t>& step, std::span<const std::uint32_t> minimumOf,
            const CandidateContourTree& ct, const Descent& descent, std::vector<std::uint32_t>& segment)
      : grid_(grid), step_(step), minimumOf_(minimumOf), descent_(descent),
        lowerEnds_(lowerEnds(ct.skeleton, descent)), minimumNodes_(minimumNodes(ct, descent)),
        arcs_(static_cast<std::uint32_t>(ct.skeleton.arcs.size())), segment_(segment) {
    for (int k = 0; k < 14; ++k) offsets_[static_cast<std::size_t>(k)] = grid.offset(k);
  }

  // Each unplaced voxel walks up its steps to a placed one, then every voxel of the walk takes its
  // segment from the one above it. The result does not depend on which thread places a voxel
  // first: the threads share `segment`, in chunks (noisy regions cost far more than smooth ones).
  template <typename Key>
  void run(Key key) const {
    // Backwards through the grid: inside a plateau the steps up go to higher indices, which are
    // then placed already (forwards, the first walk in a plateau climbed all of it).
    forEachChunkBackwards(grid_.size(), walkChunk(grid_.size()), topologyThreads(), [&](std::uint64_t begin, std::uint64_t end) {
      std::vector<Vertex> walk;
      Descent::Fingers fingers;
      for (auto v = static_cast<Vertex>(end); v-- > begin;) {
        if (v + 1 < end && v + 1 >= begin + kRowBlock && placeRowBlock(v + 1, key)) {
          v -= kRowBlock - 1;
          continue;
        }
        if (load(v) != kUnknown) continue;
        walk.clear();
        std::uint32_t above;
        for (Vertex u = v;;) {
          walk.push_back(u);
          // What the way back reads of u, asked for while the walk goes on.
          key.prefetch(u);
          __builtin_prefetch(&minimumOf_[u]);
          const int up = stepUp(step_[u]);
          // Every maximum is a candidate, placed before the walks: a walk never climbs past one.
          if (up == kNoNeighbour) throw std::logic_error("topology: a maximum is not a contour-tree candidate");
          u = neighbour(u, up);
          if ((above = load(u)) != kUnknown) break;
        }
        for (std::size_t i = walk.size(); i-- > 0;) {
          const Vertex x = walk[i];
          above = segmentBelow(x, orderKey(key(x), x), above, fingers);
          store(x, above);
        }
      }
    });
  }

 private:
  // The kRowBlock voxels before `next` (placed), if all of them step up along their row (a
  // plateau's row) and are unplaced, and next's arc reaches below the first of them: then the
  // arc is theirs (their keys rise along the row). Returns whether it placed them.
  template <typename Key>
  bool placeRowBlock(Vertex next, Key key) const {
    const Vertex first = next - kRowBlock;
    if (!blockStepsAlongRow(&step_[first], true)) return false;
    const std::uint32_t above = load(next);
    if (above >= arcs_ || !(lowerEnds_[above].key < orderKey(key(first), first))) return false;
    for (Vertex u = first; u < next; ++u)
      if (load(u) != kUnknown) return false;  // a candidate (or placed by a walk)
    for (Vertex u = first; u < next; ++u) store(u, above);
    return true;
  }

  // The segment of x (key `self`, not a candidate) from the segment of a vertex above it on its
  // monotone path: the same arc while that arc reaches below x; otherwise x's arc is found by a
  // descent from that arc's lower node (or from the node itself) to x's minimum. (Tried and
  // dropped: first testing the arcs of x's neighbours and of the last searches, in O(1) each: in
  // a noisy background they seldom hold x, and testing them cost more than it saved.)
  std::uint32_t segmentBelow(Vertex x, std::uint64_t self, std::uint32_t above, Descent::Fingers& fingers) const {
    std::uint32_t from;
    if (above < arcs_) {
      if (lowerEnds_[above].key < self) return above;
      from = lowerEnds_[above].node;
    } else {
      from = descent_.preorderOf(above - arcs_);
    }
    return descent_.arcFrom(from, self, minimumNodes_[minimumOf_[x]], fingers);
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
  std::span<const std::uint32_t> minimumOf_;
  const Descent& descent_;
  const std::vector<ArcEnd> lowerEnds_;
  const std::vector<std::uint32_t> minimumNodes_;  // per minimum (extrema.hpp): its preorder number
  const std::uint32_t arcs_;
  std::vector<std::uint32_t>& segment_;
  std::array<std::int64_t, 14> offsets_;
};

}  // namespace

std::vector<std::uint32_t> voxelSegments(const Grid& grid, const OrderKeys& volume,
                                         const std::vector<std::uint8_t>& step,
                                         std::span<const std::uint32_t> minimumOf, const CandidateContourTree& ct,
                                         RootedSkeleton& rooted) {
  const CandidateSet& candidates = ct.candidates;
  std::vector<std::uint32_t> segment;
  withKeys(volume, [&](auto key) {
    const auto keyOfNode = [&](std::uint32_t k) {
      const Vertex v = candidates.vertex(ct.skeleton.nodes[k]);
      return orderKey(key(v), v);
    };
    const Descent descent(rooted, keyOfNode);
    // The voxels' array only now, for the lower peak: the descent's build needs more memory than
    // it keeps.
    rooted.releaseDescentParts();
    segment.assign(grid.size(), kUnknown);
    for (std::uint32_t c = 0; c < candidates.size(); ++c) segment[candidates.vertex(c)] = ct.candidateSegment[c];
    Placement(grid, step, minimumOf, ct, descent, segment).run(key);
    return 0;
  });
  return segment;
}

}  // namespace lwv::kernel::topology
