#include "topology/plateau_blobs.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "topology/keys.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// What the separation reads of the order: each vertex's place in it, depth and value.
struct PlateauReader {
  const PlateauOrder& order;
  const lwv::VolumeView& volume;
  std::uint64_t at(Vertex v) const { return orderKey(order.key(v), v); }
  double depth(Vertex v) const { return order.depthOf(order.key(v)); }
  // Equal values have equal ranks in the refined keys: one array read (a cache miss per vertex,
  // the cost of this pass, where the branches' vertices lie all over the grid), not two.
  bool sameValue(Vertex a, Vertex b) const { return order.key(a) >> order.placeBits == order.key(b) >> order.placeBits; }
  double value(Vertex v) const { return volume.valueAt(v); }
};

// The keys of vertexOf(0 … n−1), vertices all over the grid, each read a few reads after a
// prefetch of it: the cache misses overlap instead of coming one after the other (a hundred
// thousand branches' extrema and saddles cost 20 ms read one by one).
template <typename VertexOf>
std::vector<std::uint32_t> keysOf(const PlateauOrder& order, std::size_t n, VertexOf&& vertexOf) {
  constexpr std::size_t kAhead = 16;
  std::vector<std::uint32_t> keys(n);
  const auto prefetch = [&](Vertex v) {
    if (order.keys16.empty()) __builtin_prefetch(order.keys.data() + v);
    else __builtin_prefetch(order.keys16.data() + v);
  };
  for (std::size_t i = 0; i < std::min(n, kAhead); ++i) prefetch(vertexOf(i));
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) prefetch(vertexOf(i + kAhead));
    keys[i] = order.key(vertexOf(i));
  }
  return keys;
}

// Lists per branch, as one flat array (a counting sort: no allocation per branch, of which there
// may be a hundred thousand) until a swap gives a branch a list of its own.
class ListsPerBranch {
 public:
  // items[i] belongs to branch ownerOf(i), for i < count.
  template <typename OwnerOf>
  ListsPerBranch(std::size_t branches, std::size_t count, OwnerOf&& ownerOf) : start_(branches + 1, 0), own_(branches), replaced_(branches, 0) {
    for (std::size_t i = 0; i < count; ++i)
      if (const std::uint32_t b = ownerOf(i); b != kNone) ++start_[b + 1];
    for (std::size_t b = 0; b < branches; ++b) start_[b + 1] += start_[b];
    items_.resize(start_[branches]);
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < count; ++i)
      if (const std::uint32_t b = ownerOf(i); b != kNone) items_[next[b]++] = static_cast<std::uint32_t>(i);
  }
  std::span<const std::uint32_t> of(std::uint32_t b) const {
    if (replaced_[b]) return own_[b];
    return {items_.data() + start_[b], items_.data() + start_[b + 1]};
  }
  void set(std::uint32_t b, std::vector<std::uint32_t> list) {
    own_[b] = std::move(list);
    replaced_[b] = 1;
  }

 private:
  std::vector<std::uint32_t> start_, items_;
  std::vector<std::vector<std::uint32_t>> own_;
  std::vector<char> replaced_;  // the branches whose list is own_[b] (perhaps emptied)
};

// The branches' children and tops, kept current while blobs are swapped off (their segments are
// d.segmentBranch itself).
class Ownership {
 public:
  explicit Ownership(const Decomposition& d)
      : children(d.branches.size(), d.branches.size(), [&](std::size_t b) { return b == 0 ? kNone : d.branches[b].parent; }),
        top(d.branches.size()) {
    for (std::uint32_t b = 0; b < d.branches.size(); ++b) top[b] = d.branches[b].extremum;
  }
  /// Where each node lies in the total order (orderKey), read once with prefetches, on the first
  /// swap: a swap at the root's neck looks at the lower node of most of the skeleton's arcs.
  const std::vector<std::uint64_t>& nodeOrder(const PlateauOrder& order, const std::vector<Vertex>& nodes) {
    if (nodeOrder_.empty() && !nodes.empty()) {
      const auto keys = keysOf(order, nodes.size(), [&](std::size_t k) { return nodes[k]; });
      nodeOrder_.resize(nodes.size());
      for (std::size_t k = 0; k < nodes.size(); ++k) nodeOrder_[k] = orderKey(keys[k], nodes[k]);
    }
    return nodeOrder_;
  }

  ListsPerBranch children;
  std::vector<Vertex> top;  // each branch's highest vertex (the root's may differ from its extremum)

 private:
  std::vector<std::uint64_t> nodeOrder_;
};

// The rival whose saddle is the branch's neck: a maximum of the same plateau hanging on it, at
// the highest saddle at least minDepth below the branch's top. kNone if there is none.
std::uint32_t neckRival(const Decomposition& d, const Ownership& own, const PlateauReader& r, std::uint32_t b,
                        double minDepth) {
  const Vertex top = own.top[b];
  const double topDepth = r.depth(top), deepest = topDepth - minDepth;
  if (topDepth < minDepth) return kNone;
  std::uint32_t best = kNone;
  for (const std::uint32_t c : own.children.of(b)) {
    const FullBranch& child = d.branches[c];
    if (child.kind != lwv::BranchKind::Max || !r.sameValue(child.extremum, top) || !r.sameValue(child.saddle, top)) continue;
    if (r.depth(child.saddle) > deepest) continue;
    if (best == kNone || r.at(child.saddle) > r.at(d.branches[best].saddle)) best = c;
  }
  return best;
}

// Moves branch b's part above the neck to `rival`, and rival's path to b.
void swapAtNeck(Decomposition& d, Ownership& own, const std::vector<SkeletonArc>& arcs, const std::vector<Vertex>& nodes,
                const PlateauReader& r, std::uint32_t b, std::uint32_t rival) {
  const auto arcCount = static_cast<std::uint32_t>(arcs.size());
  const std::uint64_t neck = r.at(d.branches[rival].saddle);
  const std::vector<std::uint64_t>& at = own.nodeOrder(r.order, nodes);
  const auto above = [&](std::uint32_t s) { return s < arcCount ? at[arcs[s].lower] >= neck : at[s - arcCount] > neck; };
  // One sequential pass over the segments' owners (no list per branch to keep: a first swap built
  // them for every branch, and every swap at the root partitioned its list of most segments).
  for (std::uint32_t s = 0; s < d.segmentBranch.size(); ++s) {
    const std::uint32_t owner = d.segmentBranch[s];
    if (owner == b && above(s)) d.segmentBranch[s] = rival;
    else if (owner == rival) d.segmentBranch[s] = b;
  }

  std::vector<std::uint32_t> upKids, stayKids;
  for (const std::uint32_t c : own.children.of(b))
    if (c != rival) (r.at(d.branches[c].saddle) > neck ? upKids : stayKids).push_back(c);
  const std::span<const std::uint32_t> rivalKids = own.children.of(rival);
  for (const std::uint32_t c : upKids) d.branches[c].parent = rival;
  for (const std::uint32_t c : rivalKids) d.branches[c].parent = b;
  stayKids.insert(stayKids.end(), rivalKids.begin(), rivalKids.end());
  stayKids.push_back(rival);
  own.children.set(b, std::move(stayKids));
  own.children.set(rival, std::move(upKids));

  const Vertex blobTop = own.top[b];
  own.top[b] = own.top[rival];
  own.top[rival] = blobTop;
  if (b != 0) d.branches[b].extremum = own.top[b];
  FullBranch& blob = d.branches[rival];
  blob.extremum = blobTop;
  blob.persistence = std::abs(r.value(blobTop) - r.value(blob.saddle));
}

void fillDepths(Decomposition& d, const PlateauReader& r) {
  if (!r.order.refined()) {
    for (FullBranch& b : d.branches) b.depth = 0.0;
    return;
  }
  const auto extremum = keysOf(r.order, d.branches.size(), [&](std::size_t b) { return d.branches[b].extremum; });
  const auto saddle = keysOf(r.order, d.branches.size(), [&](std::size_t b) { return d.branches[b].saddle; });
  const unsigned bits = r.order.placeBits;
  for (std::size_t b = 0; b < d.branches.size(); ++b)
    d.branches[b].depth = extremum[b] >> bits == saddle[b] >> bits
                              ? std::abs(r.order.depthOf(extremum[b]) - r.order.depthOf(saddle[b]))
                              : 0.0;
}

}  // namespace

std::uint32_t separatePlateauBlobs(Decomposition& d, const std::vector<SkeletonArc>& arcs, const std::vector<Vertex>& nodes,
                                   const PlateauOrder& order, const lwv::VolumeView& volume, double minDepth) {
  const PlateauReader r{order, volume};
  if (!order.refined() || d.branches.empty()) {
    fillDepths(d, r);
    return 0;
  }
  // Only a branch whose top lies at least minDepth deep can have a neck (neckRival): most have
  // none, and the work starts from the others.
  const auto topKeys = keysOf(order, d.branches.size(), [&](std::size_t b) { return d.branches[b].extremum; });
  std::vector<std::uint32_t> work;
  for (std::uint32_t b = 0; b < d.branches.size(); ++b)
    if ((b == 0 || d.branches[b].kind == lwv::BranchKind::Max) && order.depthOf(topKeys[b]) >= minDepth) work.push_back(b);
  if (work.empty()) {
    fillDepths(d, r);
    d.branches[0].depth = 0.0;  // the root spans the range
    return 0;
  }
  Ownership own(d);
  std::uint32_t separated = 0;
  // Each swap gives a branch a shallower top, so the work ends; the bound guards the proof.
  const std::size_t bound = 4 * d.branches.size() + 16;
  for (std::size_t steps = 0; !work.empty() && steps < bound; ++steps) {
    const std::uint32_t b = work.back();
    work.pop_back();
    const std::uint32_t rival = neckRival(d, own, r, b, minDepth);
    if (rival == kNone) continue;
    swapAtNeck(d, own, arcs, nodes, r, b, rival);
    ++separated;
    work.push_back(b);
    work.push_back(rival);
  }
  fillDepths(d, r);
  if (!d.branches.empty()) d.branches[0].depth = 0.0;  // the root spans the range
  return separated;
}

void growPlateauBlobs(Decomposition& d, const Grid& grid, const std::vector<std::uint32_t>& voxelSegment,
                      const PlateauOrder& order, const lwv::VolumeView& volume, const std::array<double, 3>& spacing,
                      double minDepth) {
  d.grown.clear();
  if (!order.refined()) return;
  std::vector<char> isBlob(d.branches.size(), 0);
  bool any = false;
  for (std::uint32_t b = 1; b < d.branches.size(); ++b) {
    const FullBranch& f = d.branches[b];
    isBlob[b] = f.kind == lwv::BranchKind::Max && f.depth >= minDepth && volume.valueAt(f.extremum) == volume.valueAt(f.saddle);
    any = any || isBlob[b];
  }
  if (!any) return;
  const auto branchOf = [&](Vertex v) { return d.segmentBranch[voxelSegment[v]]; };
  // Which segments a blob owns: one look per segment instead of two per voxel.
  std::vector<char> blobSegment(d.segmentBranch.size());
  for (std::size_t s = 0; s < blobSegment.size(); ++s) blobSegment[s] = isBlob[d.segmentBranch[s]];
  // Every voxel of a blob's own region is a centre, its depth the radius of its ball. Found on
  // all cores, each slab's in index order, then taken in slab order: the same queue as one pass.
  struct Reach {
    Vertex voxel, centre;
  };
  const unsigned slabs = topologyThreads();
  std::vector<std::vector<Reach>> slabCentres(slabs);
  forEachSlab(grid.size(), slabs, [&](unsigned slab, std::uint64_t begin, std::uint64_t end) {
    for (auto v = static_cast<Vertex>(begin); v < end; ++v)
      if (blobSegment[voxelSegment[v]] && volume.valueAt(v) == volume.valueAt(d.branches[branchOf(v)].saddle))
        slabCentres[slab].push_back({v, v});
  });
  std::vector<Reach> queue;
  for (const auto& centres : slabCentres) queue.insert(queue.end(), centres.begin(), centres.end());
  std::vector<bool> reached(grid.size(), false);
  for (const Reach& r : queue) reached[r.voxel] = true;
  const lwv::Dims& dims = grid.dims();
  const auto coordinate = [&](Vertex v, int axis) {
    return axis == 0 ? v % dims[0] : axis == 1 ? v / dims[0] % dims[1] : v / dims[0] / dims[1];
  };
  const double tolerance = 0.5 * std::min({spacing[0], spacing[1], spacing[2]});
  const auto insideBallOf = [&](Vertex u, Vertex c) {
    double d2 = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double delta = (static_cast<double>(coordinate(u, axis)) - coordinate(c, axis)) * spacing[axis];
      d2 += delta * delta;
    }
    const double radius = order.depthOf(order.key(c)) + tolerance;
    return d2 <= radius * radius;
  };
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Reach at = queue[head];
    grid.forEachNeighbor(at.voxel, [&](Vertex u) {
      if (reached[u] || volume.valueAt(u) != volume.valueAt(at.voxel) || isBlob[branchOf(u)]) return;
      if (!insideBallOf(u, at.centre)) return;
      reached[u] = true;
      queue.push_back({u, at.centre});
    });
  }
  for (const Reach& r : queue)
    if (r.centre != r.voxel) d.grown.push_back({r.voxel, branchOf(r.voxel), branchOf(r.centre)});
  std::sort(d.grown.begin(), d.grown.end(), [](const GrownVoxel& a, const GrownVoxel& b) { return a.voxel < b.voxel; });
}

}  // namespace lwv::kernel::topology
