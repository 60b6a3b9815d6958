#include "topology/regions.hpp"

#include <algorithm>
#include <limits>

#include "topology/keys.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {

// The voxels of one segment that one slab saw, and their lowest and highest value.
template <typename T>
struct SegmentRange {
  std::uint32_t voxels = 0;
  T lo = std::numeric_limits<T>::max();
  T hi = std::numeric_limits<T>::lowest();
};

// Per slab, per segment. Runs of voxels on one segment (a plateau's row, a smooth arc) are
// gathered in registers and written once: a per-voxel update of the same entry would chain every
// voxel through a store and a load.
template <typename T>
std::vector<std::vector<SegmentRange<T>>> segmentRanges(const std::vector<std::uint32_t>& voxelSegment,
                                                        std::size_t segments, const T* values) {
  const unsigned slabs = topologyThreads();
  std::vector<std::vector<SegmentRange<T>>> perSlab(slabs);
  forEachSlab(voxelSegment.size(), slabs, [&](unsigned slab, std::uint64_t begin, std::uint64_t end) {
    auto& ranges = perSlab[slab];
    ranges.resize(segments);
    if (begin == end) return;
    SegmentRange<T> run;
    std::uint32_t current = voxelSegment[begin];
    const auto flush = [&] {
      SegmentRange<T>& r = ranges[current];
      r.voxels += run.voxels;
      r.lo = std::min(r.lo, run.lo);
      r.hi = std::max(r.hi, run.hi);
    };
    for (std::uint64_t i = begin; i < end; ++i) {
      const std::uint32_t s = voxelSegment[i];
      if (s != current) {
        flush();
        current = s;
        run = SegmentRange<T>();
      }
      const T v = values[i];
      ++run.voxels;
      run.lo = std::min(run.lo, v);
      run.hi = std::max(run.hi, v);
    }
    flush();
  });
  return perSlab;
}

template <typename T>
void gather(Decomposition& d, std::vector<SkeletonArc>& arcs, const std::vector<std::uint32_t>& voxelSegment,
            const lwv::VolumeView& volume) {
  const auto perSlab = segmentRanges(voxelSegment, d.segmentBranch.size(), static_cast<const T*>(volume.data));
  struct Region {
    std::uint64_t voxels = 0;
    double lo = 0.0, hi = 0.0;
  };
  std::vector<Region> regions(d.branches.size());
  for (const auto& ranges : perSlab)
    for (std::size_t s = 0; s < ranges.size(); ++s) {
      const SegmentRange<T>& r = ranges[s];
      if (r.voxels == 0) continue;
      if (s < arcs.size()) arcs[s].voxels += r.voxels;
      Region& region = regions[d.segmentBranch[s]];
      const double lo = r.lo, hi = r.hi;
      region.lo = region.voxels ? std::min(region.lo, lo) : lo;
      region.hi = region.voxels ? std::max(region.hi, hi) : hi;
      region.voxels += r.voxels;
    }
  for (std::size_t b = 0; b < regions.size(); ++b) {
    FullBranch& branch = d.branches[b];
    const Region& region = regions[b];
    branch.voxels = region.voxels;
    branch.minValue = region.voxels ? region.lo : volume.valueAt(branch.extremum);
    branch.maxValue = region.voxels ? region.hi : volume.valueAt(branch.extremum);
  }
}

}  // namespace

void computeRegions(Decomposition& d, std::vector<SkeletonArc>& arcs, const std::vector<std::uint32_t>& voxelSegment,
                    const lwv::VolumeView& volume) {
  for (SkeletonArc& arc : arcs) arc.voxels = 0;
  withKeys(volume, [&](auto key) {
    gather<typename decltype(key)::Value>(d, arcs, voxelSegment, volume);
    return 0;
  });
}

}  // namespace lwv::kernel::topology
