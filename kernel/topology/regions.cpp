#include "topology/regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "topology/keys.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {

// The voxels of one segment that one slab saw, and their lowest and highest value.
// Integer values sum exactly in 64 bits (2^32 voxels of 16 bits fit) and compare as integers: a
// chain of integer adds per voxel instead of a chain of floating-point ones (4 times the latency).
template <typename T>
using ValueSum = std::conditional_t<std::is_floating_point_v<T>, double, std::int64_t>;

template <typename T>
struct SegmentRange {
  std::uint32_t voxels = 0;
  T lo = std::numeric_limits<T>::max();
  T hi = std::numeric_limits<T>::lowest();
  ValueSum<T> sum = 0;          // of the values, for the hypervolume
  std::uint32_t prominent = 0;  // voxels beyond the segment's thresholds
};

// The thresholds of prominence in the values' own type: v < below ⇔ v < lowest, v > above ⇔
// v > highest (for integers: the ceiling and the floor; ±infinity: never).
template <typename T>
struct Thresholds {
  ValueSum<T> lowest, highest;
  Thresholds(double below, double above) {
    if constexpr (std::is_floating_point_v<T>) {
      lowest = below, highest = above;
    } else {
      constexpr double kFar = 4.0e18;  // beyond every value, inside int64
      lowest = static_cast<std::int64_t>(std::clamp(std::ceil(below), -kFar, kFar));
      highest = static_cast<std::int64_t>(std::clamp(std::floor(above), -kFar, kFar));
    }
  }
  bool prominent(T v) const { return static_cast<ValueSum<T>>(v) < lowest || static_cast<ValueSum<T>>(v) > highest; }
};

// A voxel of a segment is prominent if its value lies outside [below, above] (its branch's saddle
// value ± the noise floor, one side open).
struct Prominence {
  std::vector<double> below, above;  // per segment
};

// Per slab, per segment. Runs of voxels on one segment (a plateau's row, a smooth arc) are
// gathered in registers and written once: a per-voxel update of the same entry would chain every
// voxel through a store and a load.
template <typename T>
std::vector<std::vector<SegmentRange<T>>> segmentRanges(const std::vector<std::uint32_t>& voxelSegment,
                                                        std::size_t segments, const T* values, const Prominence& prominence) {
  const unsigned slabs = topologyThreads();
  std::vector<std::vector<SegmentRange<T>>> perSlab(slabs);
  forEachSlab(voxelSegment.size(), slabs, [&](unsigned slab, std::uint64_t begin, std::uint64_t end) {
    auto& ranges = perSlab[slab];
    ranges.resize(segments);
    if (begin == end) return;
    SegmentRange<T> run;
    std::uint32_t current = voxelSegment[begin];
    Thresholds<T> thresholds(prominence.below[current], prominence.above[current]);
    const auto flush = [&] {
      SegmentRange<T>& r = ranges[current];
      r.voxels += run.voxels;
      r.lo = std::min(r.lo, run.lo);
      r.hi = std::max(r.hi, run.hi);
      r.sum += run.sum;
      r.prominent += run.prominent;
    };
    for (std::uint64_t i = begin; i < end; ++i) {
      const std::uint32_t s = voxelSegment[i];
      if (s != current) {
        flush();
        current = s;
        run = SegmentRange<T>();
        thresholds = Thresholds<T>(prominence.below[s], prominence.above[s]);
      }
      const T v = values[i];
      ++run.voxels;
      run.lo = std::min(run.lo, v);
      run.hi = std::max(run.hi, v);
      run.sum += static_cast<ValueSum<T>>(v);
      run.prominent += thresholds.prominent(v);
    }
    flush();
  });
  return perSlab;
}

// Per segment, from its branch: maxima and the root count values above saddle + floor, minima
// below saddle − floor, plateau blobs every value.
Prominence prominenceOf(const Decomposition& d, const lwv::VolumeView& volume, double minBlobDepth) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  std::vector<double> below(d.branches.size()), above(d.branches.size());
  for (std::size_t b = 0; b < d.branches.size(); ++b) {
    const FullBranch& f = d.branches[b];
    const double saddle = volume.valueAt(f.saddle);
    const bool blob = b != 0 && f.depth >= minBlobDepth && f.persistence == 0.0;
    below[b] = blob ? kNever : f.kind == lwv::BranchKind::Min ? saddle - d.noiseFloor : -kNever;
    above[b] = blob ? -kNever : f.kind == lwv::BranchKind::Min ? kNever : saddle + d.noiseFloor;
  }
  Prominence p;
  p.below.resize(d.segmentBranch.size());
  p.above.resize(d.segmentBranch.size());
  for (std::size_t s = 0; s < d.segmentBranch.size(); ++s) {
    p.below[s] = below[d.segmentBranch[s]];
    p.above[s] = above[d.segmentBranch[s]];
  }
  return p;
}

template <typename T>
void gather(Decomposition& d, std::vector<SkeletonArc>& arcs, const std::vector<std::uint32_t>& voxelSegment,
            const lwv::VolumeView& volume, double minBlobDepth) {
  const auto perSlab = segmentRanges(voxelSegment, d.segmentBranch.size(), static_cast<const T*>(volume.data),
                                     prominenceOf(d, volume, minBlobDepth));
  struct Region {
    std::uint64_t voxels = 0, prominent = 0;
    double lo = 0.0, hi = 0.0, sum = 0.0;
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
      region.sum += static_cast<double>(r.sum);
      region.prominent += r.prominent;
    }
  for (std::size_t b = 0; b < regions.size(); ++b) {
    FullBranch& branch = d.branches[b];
    const Region& region = regions[b];
    branch.voxels = region.voxels;
    branch.prominent = region.prominent;
    branch.minValue = region.voxels ? region.lo : volume.valueAt(branch.extremum);
    branch.maxValue = region.voxels ? region.hi : volume.valueAt(branch.extremum);
    // Above the saddle for maxima and the root, below it for minima.
    const double aboveSaddle = region.sum - static_cast<double>(region.voxels) * volume.valueAt(branch.saddle);
    branch.hypervolume = std::max(0.0, branch.kind == lwv::BranchKind::Min ? -aboveSaddle : aboveSaddle);
  }
}

}  // namespace

void computeRegions(Decomposition& d, std::vector<SkeletonArc>& arcs, const std::vector<std::uint32_t>& voxelSegment,
                    const lwv::VolumeView& volume, double minBlobDepth) {
  for (SkeletonArc& arc : arcs) arc.voxels = 0;
  withKeys(volume, [&](auto key) {
    gather<typename decltype(key)::Value>(d, arcs, voxelSegment, volume, minBlobDepth);
    return 0;
  });
}

}  // namespace lwv::kernel::topology
