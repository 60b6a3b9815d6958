// What each part of the decomposition holds once every voxel has its segment: the regular voxels
// of each skeleton arc, and each branch's region (its arcs and nodes: voxel count and value
// range). One pass over the voxels gathers both, per segment, in the volume's own type; the
// branches then add up their segments.
#pragma once

#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

#include "topology/branch_decomposition.hpp"
#include "topology/skeleton.hpp"

namespace lwv::kernel::topology {

/// Fills `arcs[a].voxels` and each branch's `voxels`, `minValue`, `maxValue` (a branch without
/// voxels takes its extremum's value), `hypervolume` and `prominent` from `voxelSegment` (per
/// voxel: its segment, arcs then nodes, as `decomposition.segmentBranch` is indexed), with
/// `decomposition.noiseFloor` as the prominence a voxel needs. Both cores.
void computeRegions(Decomposition& decomposition, std::vector<SkeletonArc>& arcs,
                    const std::vector<std::uint32_t>& voxelSegment, const lwv::VolumeView& volume,
                    double minBlobDepth);

}  // namespace lwv::kernel::topology
