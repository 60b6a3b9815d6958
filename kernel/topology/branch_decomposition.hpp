// The branch decomposition of the contour tree by persistence (Pascucci, Cole-McLaughlin &
// Scorzelli 2004), from the elder-rule pairs of the join and split sweeps: each maximum–saddle
// and minimum–saddle pair is the monotone contour-tree path between them, and the root branch
// joins the global minimum to the global maximum. Every arc and node of the skeleton belongs to
// exactly one branch.
//
// The pair paths are mostly disjoint and cover the tree, but not always: a pair's tree path can
// cross a branch laid before (seen on 2-D slabs of noise: a minimum's path running down through a
// maximum's and up again to its saddle). Paths are laid down in order of decreasing persistence;
// each takes the arcs of its path that no earlier one took, past any crossing; a pair left with
// no arc is dropped. `overlaps` counts the pairs that crossed or were dropped.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <lwv/branch.hpp>
#include <lwv/volume.hpp>

#include "topology/keys.hpp"
#include "topology/merge_tree.hpp"
#include "topology/rooted_skeleton.hpp"
#include "topology/skeleton.hpp"

namespace lwv::kernel::topology {

struct FullBranch {
  Vertex extremum = 0;          ///< root: the global maximum
  Vertex saddle = 0;            ///< root: the global minimum; else where the branch hangs on its parent
  lwv::BranchKind kind = lwv::BranchKind::Root;
  std::uint32_t parent = 0;     ///< index into the decomposition; the root (0) is its own parent
  double persistence = 0.0;     ///< |value(extremum) − value(saddle)|, volume units
  /// Where extremum and saddle share a value (a blob of a plateau and its neck): how much deeper
  /// inside the plateau the extremum lies than the saddle, world units (plateau_order.hpp); else 0.
  double depth = 0.0;
  // The branch's own region (its arcs and nodes), filled by computeRegions() (regions.hpp):
  std::uint64_t voxels = 0;
  double minValue = 0.0;
  double maxValue = 0.0;
  /// Σ |value − value(saddle)| over the region (Carr, Snoeyink & van de Panne 2004), volume units × voxels.
  double hypervolume = 0.0;
  /// The region's voxels that stand out of the noise: beyond `noiseFloor` from the saddle's value
  /// (above it for maxima and the root, below for minima); all of a plateau blob's.
  std::uint64_t prominent = 0;
};

/// A voxel of a plateau that a blob's branch takes from the branch whose arc it lies on
/// (plateau_blobs.hpp): the labels follow `to`, the contour tree keeps it on `from`.
struct GrownVoxel {
  Vertex voxel = 0;
  std::uint32_t from = 0, to = 0;  ///< full-decomposition branches
};

struct Decomposition {
  std::vector<FullBranch> branches;         ///< [0] is the root; then by decreasing persistence
  std::vector<std::uint32_t> segmentBranch;  ///< branch of each skeleton segment
  std::vector<GrownVoxel> grown;             ///< by increasing voxel
  double noiseFloor = 0.0;                   ///< the persistence a significant branch exceeds (simplification.hpp)
  std::uint32_t overlaps = 0;
};

/// What the decomposition reads of the skeleton: its arcs' ends, its rooted tree, each node's
/// grid vertex, and the node of a paired vertex (it throws std::logic_error for a vertex that is
/// no node). It does not read the voxels' segments, so it can run while they are being placed.
struct SkeletonNodes {
  const std::vector<SkeletonArc>& arcs;
  const RootedSkeleton& rooted;  ///< rooted at the global minimum; only its `root` and `up` are read
  const std::vector<Vertex>& vertices;
  std::function<std::uint32_t(Vertex)> nodeOf;
};

Decomposition decompose(const SkeletonNodes& skeleton, const OrderKeys& keys,
                        const std::vector<PersistencePair>& maximumPairs,
                        const std::vector<PersistencePair>& minimumPairs);

}  // namespace lwv::kernel::topology
