// Every voxel's segment of the skeleton when the contour tree was built over the candidates
// alone (candidates.hpp). A candidate's segment is its own in the skeleton. Any other vertex v
// lies inside one arc, and that arc is found from v's step up u (neighbourhood_scan.hpp): the
// straight segment from v up to u is monotone, so its image in the contour tree is a monotone
// path, and v's arc is u's while that arc reaches below v; otherwise it is found by descending the
// tree from that arc's lower node to v's value. Where the tree forks downward (a split saddle),
// the branch to take is the one that holds the minimum of v's descending monotone path, which
// lies below v in v's own sublevel component. Each vertex is placed once, from the vertex above
// it on its path.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <lwv/volume.hpp>

#include "topology/candidates.hpp"
#include "topology/extrema.hpp"
#include "topology/grid.hpp"
#include "topology/keys.hpp"
#include "topology/rooted_skeleton.hpp"
#include "topology/skeleton.hpp"

namespace lwv::kernel::topology {

struct CandidateContourTree {
  const CandidateSet& candidates;
  const Extrema& extrema;
  const Skeleton& skeleton;  ///< over compact ids (its segments aside)
  const std::vector<std::uint32_t>& candidateSegment;  ///< the skeleton's segment per compact id
};

/// Per voxel: its skeleton segment (arcs, then nodes). `step` as in neighbourhood_scan.hpp,
/// `minimumOf` the number (extrema.hpp) of the end of each voxel's descending path, `rooted` the
/// skeleton's tree, whose descent-only parts are released once the descent is built (its `up`
/// is only read, and may be read by another thread meanwhile). Both cores.
std::vector<std::uint32_t> voxelSegments(const Grid& grid, const OrderKeys& volume,
                                         const std::vector<std::uint8_t>& step,
                                         std::span<const std::uint32_t> minimumOf, const CandidateContourTree& ct,
                                         RootedSkeleton& rooted);

}  // namespace lwv::kernel::topology
