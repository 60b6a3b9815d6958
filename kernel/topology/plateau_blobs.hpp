// Blobs of a plateau as branches of their own: a saturated ball on a saturated tube (an
// aneurism on its artery, a tumour on an organ).
//
// With ties broken by depth (plateau_order.hpp) the ball's centre is a maximum and its core —
// the voxels deeper than the tube's radius — rises above a neck. But the elder rule keeps the
// deepest maximum on its parent's path: the ball's core ends up on top of the branch that holds
// the whole tube (or on top of the root), so an edit of the ball is an edit of the tube.
//
// `separatePlateauBlobs` swaps such a core off its branch: where a branch's extremum lies at
// least `minDepth` deeper than the highest saddle at which a rival of the same plateau hangs on
// it (the neck), the part above the neck becomes the rival's branch — now the blob's — and the
// branch continues through the rival instead (the choice the elder rule would make by volume).
// The root keeps the global maximum as its extremum.
//
// `growPlateauBlobs` then gives each blob branch the rest of its blob: the voxels of its plateau
// that lie inside the inscribed ball of one of its core voxels (the union of the core's maximal
// balls), which the contour tree leaves on the parent's arc below the neck. The tree is not
// changed by either: only which branch owns which arcs, and, for the grown voxels, the labels.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

#include "topology/branch_decomposition.hpp"
#include "topology/grid.hpp"
#include "topology/plateau_order.hpp"
#include "topology/skeleton.hpp"

namespace lwv::kernel::topology {

/// Fills every branch's `depth`, then separates the blobs; returns how many it separated.
/// `nodes`: the skeleton's node vertices; `d.segmentBranch` covers arcs, then nodes.
std::uint32_t separatePlateauBlobs(Decomposition& d, const std::vector<SkeletonArc>& arcs,
                                   const std::vector<Vertex>& nodes, const PlateauOrder& order,
                                   const lwv::VolumeView& volume, double minDepth);

/// Fills `d.grown` for the branches whose extremum and saddle share a value and lie at least
/// `minDepth` apart (world units).
void growPlateauBlobs(Decomposition& d, const Grid& grid, const std::vector<std::uint32_t>& voxelSegment,
                      const PlateauOrder& order, const lwv::VolumeView& volume, const std::array<double, 3>& spacing,
                      double minDepth);

}  // namespace lwv::kernel::topology
