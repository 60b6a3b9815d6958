#include "topology/branch_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "topology/keys.hpp"

namespace lwv::kernel::topology {

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// Walks of tree paths over the skeleton's rooted tree.
class PathWalker {
 public:
  explicit PathWalker(const std::vector<RootedSkeleton::Up>& up) : up_(up) {}

  // Calls lay(arc) for the arcs of the tree path from node a to node b, in order from a, until
  // lay returns false; returns the node reached. The part of the path that climbs from a is
  // followed as it goes (a branch's path mostly climbs from its extremum and stops early, at a
  // branch laid before), the rest kept in `fromB`.
  template <typename Lay>
  std::uint32_t walk(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t>& fromB, Lay lay) const {
    fromB.clear();
    while (a != b) {
      if (up_[a].depth >= up_[b].depth) {
        if (!lay(up_[a].arc)) return a;
        a = up_[a].parent;
      } else {
        fromB.push_back(b);
        b = up_[b].parent;
      }
    }
    for (std::size_t i = fromB.size(); i-- > 0;) {
      if (!lay(up_[fromB[i]].arc)) return a;
      a = fromB[i];
    }
    return a;
  }

 private:
  const std::vector<RootedSkeleton::Up>& up_;
};

struct Candidate {
  Vertex extremum, saddle;
  lwv::BranchKind kind;
  double persistence;
};

}  // namespace

Decomposition decompose(const SkeletonNodes& s, const OrderKeys& keys, const std::vector<PersistencePair>& maximumPairs,
                        const std::vector<PersistencePair>& minimumPairs) {
  // Global extrema: the first and last vertices of the total order; the first is the rooted
  // skeleton's root.
  const Vertex globalMin = s.vertices[s.rooted.root];
  const Vertex globalMax = s.vertices[extremesOf(keys, s.vertices).highest];
  const lwv::VolumeView& volume = keys.volume;
  auto persistence = [&](Vertex a, Vertex b) { return std::abs(volume.valueAt(a) - volume.valueAt(b)); };
  std::vector<Candidate> candidates;
  candidates.reserve(maximumPairs.size() + minimumPairs.size());
  for (const auto& p : maximumPairs)
    candidates.push_back({p.extremum, p.saddle, lwv::BranchKind::Max, persistence(p.extremum, p.saddle)});
  for (const auto& p : minimumPairs)
    candidates.push_back({p.extremum, p.saddle, lwv::BranchKind::Min, persistence(p.extremum, p.saddle)});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.persistence != b.persistence) return a.persistence > b.persistence;
    if (a.extremum != b.extremum) return a.extremum < b.extremum;
    return a.saddle < b.saddle;
  });

  Decomposition d;
  d.branches.reserve(candidates.size() + 1);  // at most: the root and one per pair
  const auto arcCount = static_cast<std::uint32_t>(s.arcs.size());
  d.segmentBranch.assign(arcCount + s.vertices.size(), kNone);
  const PathWalker tree(s.rooted.up);

  // Lay down each branch's path: every arc of it not laid before. A path that meets a branch laid
  // before goes on past it: the elder-rule pairs of the two sweeps are not always disjoint paths
  // of the contour tree (a minimum's path can run down through a maximum's and up again to its
  // saddle: 2-D slabs of noise showed it), and the arcs after the crossing belong to no other
  // pair. Such a branch's region is then in pieces; `overlaps` counts them.
  std::vector<std::uint32_t> pathBuffer;
  struct Laid {
    std::uint32_t arcs = 0, crossed = 0;
  };
  auto layDown = [&](Vertex from, Vertex to, std::uint32_t branch) {
    Laid laid;
    tree.walk(s.nodeOf(from), s.nodeOf(to), pathBuffer, [&](std::uint32_t a) {
      if (d.segmentBranch[a] != kNone) {
        ++laid.crossed;
      } else {
        d.segmentBranch[a] = branch;
        ++laid.arcs;
      }
      return true;
    });
    return laid;
  };
  FullBranch root;
  root.extremum = globalMax;
  root.saddle = globalMin;
  root.persistence = persistence(globalMax, globalMin);
  d.branches.push_back(root);
  layDown(globalMax, globalMin, 0);
  for (const auto& c : candidates) {
    const auto id = static_cast<std::uint32_t>(d.branches.size());
    const Laid laid = layDown(c.extremum, c.saddle, id);
    if (laid.arcs == 0) {
      ++d.overlaps;
      continue;
    }
    if (laid.crossed > 0) ++d.overlaps;
    FullBranch b;
    b.extremum = c.extremum;
    b.saddle = c.saddle;
    b.kind = c.kind;
    b.persistence = c.persistence;
    d.branches.push_back(b);
  }
  for (std::uint32_t a = 0; a < arcCount; ++a)
    if (d.segmentBranch[a] == kNone) throw std::logic_error("topology: a contour-tree arc belongs to no branch");

  // Nodes: an extremum belongs to its branch; any other node to the branch passing through it
  // (one that neither starts nor ends there), which is also the parent of the branches ending
  // there: the first such of its arcs' branches (by arc id), else its first arc's.
  std::vector<std::uint32_t> ownerOfNode(s.vertices.size(), kNone), firstArcBranch(s.vertices.size(), kNone);
  for (std::uint32_t b = 0; b < d.branches.size(); ++b) ownerOfNode[s.nodeOf(d.branches[b].extremum)] = b;
  for (std::uint32_t a = 0; a < arcCount; ++a) {
    const std::uint32_t b = d.segmentBranch[a];
    for (const std::uint32_t k : {s.arcs[a].upper, s.arcs[a].lower}) {
      if (firstArcBranch[k] == kNone) firstArcBranch[k] = b;
      if (ownerOfNode[k] == kNone && (b == 0 || d.branches[b].saddle != s.vertices[k])) ownerOfNode[k] = b;
    }
  }
  for (std::uint32_t k = 0; k < s.vertices.size(); ++k)
    if (ownerOfNode[k] == kNone) ownerOfNode[k] = firstArcBranch[k];
  if (s.vertices.size() == 1) ownerOfNode[0] = 0;
  for (std::uint32_t k = 0; k < s.vertices.size(); ++k) d.segmentBranch[arcCount + k] = ownerOfNode[k];
  // A branch hangs on the branch through its saddle, which was laid before it (more persistent).
  // Where paths crossed, that owner can be a later branch, or the branch itself: it then hangs on
  // the earliest branch with an arc at its saddle, so that parents always come first and the
  // hierarchy has no cycle.
  std::vector<std::uint32_t> earliestAtNode(s.vertices.size(), kNone);
  for (std::uint32_t a = 0; a < arcCount; ++a)
    for (const std::uint32_t k : {s.arcs[a].upper, s.arcs[a].lower})
      earliestAtNode[k] = std::min(earliestAtNode[k], d.segmentBranch[a]);
  for (std::uint32_t b = 1; b < d.branches.size(); ++b) {
    const std::uint32_t node = s.nodeOf(d.branches[b].saddle);
    const std::uint32_t owner = ownerOfNode[node];
    d.branches[b].parent = owner < b ? owner : earliestAtNode[node] < b ? earliestAtNode[node] : 0;
  }
  return d;
}

}  // namespace lwv::kernel::topology
