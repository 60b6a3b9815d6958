// The 3-D cut of a region of one branch into two sides, given a knife: the voxels of the region
// that lie on the cutting surface, and which side of it every voxel near the surface is on. The
// region is the branch's visible part (the voxels whose values its transfer function does not make
// transparent): the background a branch may also hold (the root's noise around a saturated tube)
// is not what the user strokes across, and is never cut. The region is partitioned geodesically: a
// breadth-first growth through it (6-neighbours, never through the knife) from the voxels beside
// the knife, both sides at once, level by level. Where the knife cuts the region through, one side
// runs out of voxels first and is closed off; where it does not (a stroke that stops inside the
// region) the sides meet halfway, at equal path length from the knife, as a geodesic Voronoi
// partition does. Voxels connected to neither side stay with the branch.
//
// The side that moves to the new branch is the one closed off first (the smaller, in geodesic
// extent), unless it holds the voxel to keep (the branch's extremum), and then the other. Growth
// stops as soon as the moving side is known and complete: a small piece cut off a large branch
// costs the piece, plus one pass over the grid.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv::kernel {

/// Which side of the cutting surface a voxel lies on: +1 or −1.
using SideOf = std::function<int(std::uint64_t voxel)>;

/// The voxels a cut may move: those labelled `branch` whose normalized value falls in a bin
/// marked in `bins` (TransferFunctionTable::binOf's bins), or all of them when `bins` is empty.
struct CutRegion {
  lwv::LabelView labels;
  lwv::BranchId branch = 0;
  lwv::VolumeView volume;   ///< the values (for the bins, and the value ranges of the result)
  std::vector<bool> bins;

  bool contains(std::uint64_t voxel) const {
    if (labels.data[voxel] != branch) return false;
    if (bins.empty()) return true;
    const double v = volume.normalizedAt(voxel);
    const auto bin = v > 0.0 ? static_cast<std::size_t>(v * static_cast<double>(bins.size())) : 0;
    return bins[std::min(bin, bins.size() - 1)];
  }
};

struct BranchCut {
  std::vector<std::uint64_t> moving;  ///< the side that becomes the new branch, ascending voxel indices
  int movingSide = 0;                 ///< +1 or −1 (sideOf's sign); 0 when nothing moves
  bool through = false;               ///< the knife closed a side off before the sides met
  std::uint64_t kept = 0;             ///< the branch's voxels that stay (in the region or not)
  double keptMin = std::numeric_limits<double>::infinity();  ///< their value range (volume units)
  double keptMax = -std::numeric_limits<double>::infinity();
};

/// Cuts the region along `knife` (voxels of the region, any order, repeats allowed; others are
/// ignored). Knife voxels go to their own side; `sideOf` is asked only about knife voxels and their
/// 6-neighbours. Nothing moves when either side is empty. `volume` must be set (ranges).
BranchCut cutBranch(const CutRegion& region, const std::vector<std::uint64_t>& knife, const SideOf& sideOf,
                    std::optional<std::uint64_t> keep = std::nullopt);

}  // namespace lwv::kernel
