#include "topology/regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "topology/keys.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {

// The voxels of one segment that one slab saw: how many, how many of them are not prominent,
// their lowest and highest value and their sum. Integer values sum exactly in 64 bits (2^32
// voxels of 16 bits fit) and compare as integers: a chain of integer adds per voxel instead of a
// chain of floating-point ones (4 times the latency).
template <typename T>
using ValueSum = std::conditional_t<std::is_floating_point_v<T>, double, std::int64_t>;

template <typename T>
struct SegmentRange {
  std::uint32_t voxels = 0;
  std::uint32_t inside = 0;  // voxels within the segment's band: not prominent
  ValueSum<T> sum = 0;       // of the values, for the hypervolume
  T lo = std::numeric_limits<T>::max();
  T hi = std::numeric_limits<T>::lowest();
};

// The values of a segment that are not prominent: lowest ≤ v ≤ highest, in the values' own type
// for integers (two bytes a segment for uint8: the table stays in cache where the two doubles
// it stands for did not), in double for floating-point values, which compare as before.
template <typename T>
struct Band {
  using Bound = std::conditional_t<std::is_floating_point_v<T>, double, T>;
  Bound lowest, highest;

  // Prominent means v < below or v > above (either may be infinite).
  static Band of(double below, double above) {
    if constexpr (std::is_floating_point_v<T>) {
      return {below, above};
    } else {
      constexpr double kLowest = std::numeric_limits<T>::lowest(), kHighest = std::numeric_limits<T>::max();
      const double lo = std::ceil(below), hi = std::floor(above);
      if (!(lo <= hi) || lo > kHighest || hi < kLowest) return {std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest()};
      return {static_cast<T>(std::max(lo, kLowest)), static_cast<T>(std::min(hi, kHighest))};
    }
  }
  bool contains(T v) const { return !(v < lowest) && !(v > highest); }
};

// Per slab, per segment. Runs of voxels on one segment (a plateau's row, a smooth arc) are
// gathered in registers and written once: a per-voxel update of the same entry would chain every
// voxel through a store and a load.
template <typename T>
std::vector<std::vector<SegmentRange<T>>> segmentRanges(const std::vector<std::uint32_t>& voxelSegment,
                                                        const std::vector<Band<T>>& bands, const T* values) {
  const unsigned slabs = topologyThreads();
  std::vector<std::vector<SegmentRange<T>>> perSlab(slabs);
  forEachSlab(voxelSegment.size(), slabs, [&](unsigned slab, std::uint64_t begin, std::uint64_t end) {
    auto& ranges = perSlab[slab];
    ranges.resize(bands.size());
    if (begin == end) return;
    SegmentRange<T> run;
    std::uint32_t current = voxelSegment[begin];
    Band<T> band = bands[current];
    const auto flush = [&] {
      SegmentRange<T>& r = ranges[current];
      r.voxels += run.voxels;
      r.inside += run.inside;
      r.sum += run.sum;
      r.lo = std::min(r.lo, run.lo);
      r.hi = std::max(r.hi, run.hi);
    };
    for (std::uint64_t i = begin; i < end; ++i) {
      const std::uint32_t s = voxelSegment[i];
      if (s != current) {
        flush();
        current = s;
        run = SegmentRange<T>();
        band = bands[s];
      }
      const T v = values[i];
      ++run.voxels;
      run.inside += band.contains(v);
      run.sum += static_cast<ValueSum<T>>(v);
      run.lo = std::min(run.lo, v);
      run.hi = std::max(run.hi, v);
    }
    flush();
  });
  return perSlab;
}

// Per segment, from its branch: maxima and the root count values above saddle + floor, minima
// below saddle − floor, plateau blobs every value.
template <typename T>
std::vector<Band<T>> bandsOf(const Decomposition& d, const std::vector<double>& saddleValue, double minBlobDepth) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  std::vector<Band<T>> branchBand(d.branches.size());
  for (std::size_t b = 0; b < d.branches.size(); ++b) {
    const FullBranch& f = d.branches[b];
    const bool blob = b != 0 && f.depth >= minBlobDepth && f.persistence == 0.0;
    const bool min = f.kind == lwv::BranchKind::Min;
    branchBand[b] = blob ? Band<T>::of(kNever, -kNever)
                    : min ? Band<T>::of(saddleValue[b] - d.noiseFloor, kNever)
                          : Band<T>::of(-kNever, saddleValue[b] + d.noiseFloor);
  }
  std::vector<Band<T>> bands(d.segmentBranch.size());
  for (std::size_t s = 0; s < bands.size(); ++s) bands[s] = branchBand[d.segmentBranch[s]];
  return bands;
}

// Each branch's saddle value, read once: the branches' saddles lie all over the volume.
template <typename T>
std::vector<double> saddleValues(const Decomposition& d, const T* values) {
  std::vector<double> saddle(d.branches.size());
  for (std::size_t b = 0; b < saddle.size(); ++b) saddle[b] = static_cast<double>(values[d.branches[b].saddle]);
  return saddle;
}

template <typename T>
void gather(Decomposition& d, std::vector<SkeletonArc>& arcs, const std::vector<std::uint32_t>& voxelSegment,
            const lwv::VolumeView& volume, double minBlobDepth) {
  const T* values = static_cast<const T*>(volume.data);
  const std::vector<double> saddleValue = saddleValues(d, values);
  const auto perSlab = segmentRanges(voxelSegment, bandsOf<T>(d, saddleValue, minBlobDepth), values);
  struct Region {
    std::uint64_t voxels = 0, inside = 0;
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
      region.inside += r.inside;
      region.sum += static_cast<double>(r.sum);
    }
  for (std::size_t b = 0; b < regions.size(); ++b) {
    FullBranch& branch = d.branches[b];
    const Region& region = regions[b];
    branch.voxels = region.voxels;
    branch.prominent = region.voxels - region.inside;
    branch.minValue = region.voxels ? region.lo : volume.valueAt(branch.extremum);
    branch.maxValue = region.voxels ? region.hi : volume.valueAt(branch.extremum);
    // Above the saddle for maxima and the root, below it for minima.
    const double aboveSaddle = region.sum - static_cast<double>(region.voxels) * saddleValue[b];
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
