#include "topology/simplification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <type_traits>
#include <vector>

#include "core/common/input_error.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

const char* toString(Measure m) {
  switch (m) {
    case Measure::Volume: return "volume";
    case Measure::Hypervolume: return "hypervolume";
    case Measure::Persistence: break;
  }
  return "persistence";
}

bool measureNamed(const std::string& name, Measure& measure) {
  for (const Measure m : {Measure::Persistence, Measure::Volume, Measure::Hypervolume})
    if (name == toString(m)) {
      measure = m;
      return true;
    }
  return false;
}

namespace {

// Depth of every branch below the root (parents may have larger indices than children).
std::vector<std::uint32_t> depths(const std::vector<FullBranch>& b) {
  constexpr std::uint32_t kUnknown = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> depth(b.size(), kUnknown);
  depth[0] = 0;
  std::vector<std::uint32_t> chain;
  for (std::uint32_t i = 0; i < b.size(); ++i) {
    std::uint32_t k = i;
    while (depth[k] == kUnknown) {
      chain.push_back(k);
      k = b[k].parent;
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) depth[*it] = depth[b[*it].parent] + 1;
    chain.clear();
  }
  return depth;
}

// Each full branch's labelled voxels, prominent voxels and hypervolume: its region's, with the
// voxels that plateau blobs grew into (plateau_blobs.hpp) moved from the branch they lie on to the
// blob. A blob hangs on its plateau at its own value, so its hypervolume above its saddle would
// be 0: it counts instead its height above where its plateau stands out of the rest — the saddle
// of its nearest ancestor of nonzero persistence (a saturated aneurism is as bright a feature as
// its saturated vessels).
struct LabelledRegions {
  std::vector<double> voxels, prominent, hypervolume;
  LabelledRegions(const Decomposition& d, const lwv::VolumeView& volume, double minBlobDepth) {
    const auto& full = d.branches;
    voxels.resize(full.size());
    prominent.resize(full.size());
    hypervolume.resize(full.size());
    for (std::size_t i = 0; i < full.size(); ++i) {
      voxels[i] = static_cast<double>(full[i].voxels);
      prominent[i] = static_cast<double>(full[i].prominent);
      hypervolume[i] = full[i].hypervolume;
    }
    for (const GrownVoxel& g : d.grown) {
      const double value = volume.valueAt(g.voxel), from = volume.valueAt(full[g.from].saddle);
      const bool wasProminent =
          full[g.from].kind == lwv::BranchKind::Min ? value < from - d.noiseFloor : value > from + d.noiseFloor;
      voxels[g.from] -= 1;
      voxels[g.to] += 1;
      prominent[g.from] -= wasProminent;
      prominent[g.to] += 1;  // a blob's voxels all count
      hypervolume[g.from] = std::max(0.0, hypervolume[g.from] - std::abs(value - volume.valueAt(full[g.from].saddle)));
      hypervolume[g.to] += std::abs(value - volume.valueAt(full[g.to].saddle));
    }
    for (std::size_t b = 1; b < full.size(); ++b) {
      if (!(full[b].depth >= minBlobDepth && full[b].persistence == 0.0)) continue;
      std::uint32_t a = full[b].parent;
      for (std::size_t steps = 0; a != 0 && full[a].persistence == 0.0 && steps < full.size(); ++steps) a = full[a].parent;
      hypervolume[b] = voxels[b] * std::abs(volume.valueAt(full[b].extremum) - volume.valueAt(full[a].saddle));
    }
  }
};

}  // namespace

namespace {

// The median of the nonzero |v(x+1) − v(x)| over about 2^20 pairs along x, evenly strided over the
// volume (the pair after p: the same strides, without a division per pair). Integers count their
// differences in a histogram (a 1 M-element nth_element cost more than the rest of the stage).
template <typename T>
double medianStep(const T* data, const lwv::Dims& d, std::uint64_t pairs) {
  const std::uint64_t stride = std::max<std::uint64_t>(1, pairs >> 20), width = d[0] - 1;
  const std::uint64_t rowStep = stride / width, xStep = stride % width;
  constexpr bool kCounted = std::is_integral_v<T>;
  std::vector<std::uint32_t> counts(kCounted ? 65536 : 0);
  std::vector<double> differences;
  if (!kCounted) differences.reserve(static_cast<std::size_t>(pairs / stride + 1));
  std::uint64_t nonzero = 0;
  for (std::uint64_t p = 0, row = 0, x = 0; p < pairs; p += stride) {
    const std::size_t i = static_cast<std::size_t>(row * d[0] + x);
    if constexpr (kCounted) {
      const auto difference = static_cast<std::uint32_t>(std::abs(static_cast<std::int32_t>(data[i + 1]) - static_cast<std::int32_t>(data[i])));
      counts[difference]++;
      nonzero += difference != 0;
    } else {
      const double difference = std::abs(static_cast<double>(data[i + 1]) - static_cast<double>(data[i]));
      if (difference > 0.0) differences.push_back(difference);
    }
    row += rowStep, x += xStep;
    if (x >= width) x -= width, ++row;
  }
  if constexpr (kCounted) {
    if (nonzero == 0) return 0.0;
    // The element at index nonzero / 2 of the sorted nonzero differences (what nth_element gave).
    std::uint64_t seen = 0;
    for (std::uint32_t v = 1; v < counts.size(); ++v)
      if ((seen += counts[v]) > nonzero / 2) return v;
    return 0.0;
  } else {
    if (differences.empty()) return 0.0;
    auto middle = differences.begin() + static_cast<std::ptrdiff_t>(differences.size() / 2);
    std::nth_element(differences.begin(), middle, differences.end());
    return *middle;
  }
}

}  // namespace

double noiseLevel(const lwv::VolumeView& volume) {
  const lwv::Dims& d = volume.dims;
  const std::uint64_t pairs = std::uint64_t{d[0] > 1 ? d[0] - 1 : 0} * d[1] * d[2];
  if (pairs == 0) return 0.0;
  double median = 0.0;
  switch (volume.type) {
    case lwv::ScalarType::UInt8: median = medianStep(static_cast<const std::uint8_t*>(volume.data), d, pairs); break;
    case lwv::ScalarType::UInt16: median = medianStep(static_cast<const std::uint16_t*>(volume.data), d, pairs); break;
    case lwv::ScalarType::Int16: median = medianStep(static_cast<const std::int16_t*>(volume.data), d, pairs); break;
    case lwv::ScalarType::Float32: median = medianStep(static_cast<const float*>(volume.data), d, pairs); break;
  }
  return 1.4826 * median / std::sqrt(2.0);
}

Simplification simplify(const Decomposition& d, const SimplifyParams& params, const lwv::VolumeView& volume) {
  const auto& full = d.branches;
  const std::size_t count = full.size();
  const std::vector<std::uint32_t> depth = depths(full);
  std::vector<std::uint32_t> deepestFirst(count);
  std::iota(deepestFirst.begin(), deepestFirst.end(), 0u);
  std::sort(deepestFirst.begin(), deepestFirst.end(), [&](auto a, auto b) { return depth[a] > depth[b]; });

  const double smallestSpacing = std::min({volume.spacing[0], volume.spacing[1], volume.spacing[2]});
  const double minDepth = params.minBlobDepth * smallestSpacing;
  const LabelledRegions regions(d, volume, minDepth);
  const double noiseFloor = d.noiseFloor;
  // Subtree maxima of persistence (then blob depth), subtree sums of voxels and hypervolumes,
  // and whether a significant branch is in the subtree: children before parents.
  std::vector<double> subtreePersistence(count), subtreeDepth(count), subtreeVoxels(count), subtreeHypervolume(count);
  std::vector<char> significant(count);
  for (std::size_t i = 0; i < count; ++i) {
    subtreePersistence[i] = full[i].persistence;
    subtreeDepth[i] = full[i].depth;
    subtreeVoxels[i] = regions.prominent[i];
    subtreeHypervolume[i] = regions.hypervolume[i];
    significant[i] = full[i].persistence > noiseFloor || full[i].depth >= minDepth;
  }
  for (std::uint32_t b : deepestFirst) {
    if (b == 0) continue;
    const std::uint32_t p = full[b].parent;
    subtreePersistence[p] = std::max(subtreePersistence[p], subtreePersistence[b]);
    subtreeDepth[p] = std::max(subtreeDepth[p], subtreeDepth[b]);
    subtreeVoxels[p] += subtreeVoxels[b];
    subtreeHypervolume[p] += subtreeHypervolume[b];
    significant[p] = significant[p] || significant[b];
  }
  const std::vector<double>& importance = params.measure == Measure::Volume        ? subtreeVoxels
                                          : params.measure == Measure::Hypervolume ? subtreeHypervolume
                                                                                   : subtreePersistence;
  const double threshold = params.persistence * (volume.maxValue - volume.minValue);

  std::vector<std::uint32_t> order;
  for (std::uint32_t b = 1; b < count; ++b)
    if (significant[b] && (params.persistence <= 0.0 || subtreePersistence[b] >= threshold)) order.push_back(b);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) {
    if (importance[a] != importance[b]) return importance[a] > importance[b];
    if (subtreeDepth[a] != subtreeDepth[b]) return subtreeDepth[a] > subtreeDepth[b];
    if (depth[a] != depth[b]) return depth[a] < depth[b];
    return a < b;
  });
  std::size_t keep = order.size() + 1;
  if (params.branches > 0) keep = std::min<std::size_t>(keep, params.branches);
  if (keep > 65535)
    throw InputError("preprocess", std::to_string(keep) +
                                       " branches exceed the 65535 labels; give --branches or --persistence");

  Simplification s;
  s.noiseFloor = noiseFloor;
  s.kept.push_back(0);
  s.kept.insert(s.kept.end(), order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep - 1));
  constexpr std::uint32_t kPruned = std::numeric_limits<std::uint32_t>::max();
  s.labelOfFull.assign(count, kPruned);
  for (std::uint32_t id = 0; id < s.kept.size(); ++id) s.labelOfFull[s.kept[id]] = id;
  // Pruned branches fold into their nearest kept ancestor: parents first.
  for (auto it = deepestFirst.rbegin(); it != deepestFirst.rend(); ++it)
    if (s.labelOfFull[*it] == kPruned) s.labelOfFull[*it] = s.labelOfFull[full[*it].parent];

  s.branches.resize(s.kept.size());
  s.measures.resize(s.kept.size());
  for (std::uint32_t id = 0; id < s.kept.size(); ++id) {
    const FullBranch& f = full[s.kept[id]];
    lwv::BranchInfo& b = s.branches[id];
    b.id = static_cast<lwv::BranchId>(id);
    b.parent = static_cast<lwv::BranchId>(s.labelOfFull[f.parent]);
    b.kind = s.kept[id] == 0 ? lwv::BranchKind::Root : f.kind;
    b.extremum = {f.extremum, volume.valueAt(f.extremum)};
    b.saddle = {f.saddle, volume.valueAt(f.saddle)};
    b.persistence = f.persistence;
    b.minValue = std::numeric_limits<double>::infinity();
    b.maxValue = -std::numeric_limits<double>::infinity();
    s.measures[id].depth = f.depth;
    s.measures[id].importance = importance[s.kept[id]];
    s.measures[id].significant = significant[s.kept[id]] != 0;
  }
  for (std::size_t i = 0; i < count; ++i) {
    s.measures[s.labelOfFull[i]].hypervolume += regions.hypervolume[i];
    if (full[i].voxels == 0) continue;
    lwv::BranchInfo& b = s.branches[s.labelOfFull[i]];
    b.minValue = std::min(b.minValue, full[i].minValue);
    b.maxValue = std::max(b.maxValue, full[i].maxValue);
  }
  for (std::size_t i = 0; i < count; ++i)
    s.branches[s.labelOfFull[i]].voxels += static_cast<std::uint64_t>(std::llround(regions.voxels[i]));
  for (auto& b : s.branches)
    if (b.voxels == 0) b.minValue = b.maxValue = b.extremum.value;
  return s;
}

std::vector<lwv::BranchId> labelVoxels(const Simplification& s, const Decomposition& d,
                                       const std::vector<std::uint32_t>& voxelSegment) {
  std::vector<lwv::BranchId> labelOfSegment(d.segmentBranch.size());
  for (std::size_t k = 0; k < labelOfSegment.size(); ++k)
    labelOfSegment[k] = static_cast<lwv::BranchId>(s.labelOfFull[d.segmentBranch[k]]);
  const std::size_t n = voxelSegment.size();
  std::vector<lwv::BranchId> labels(n);
  forEachSlab(n, topologyThreads(), [&](unsigned, std::uint64_t begin, std::uint64_t end) {
    for (std::uint64_t i = begin; i < end; ++i) labels[i] = labelOfSegment[voxelSegment[i]];
  });
  for (const GrownVoxel& g : d.grown) labels[g.voxel] = static_cast<lwv::BranchId>(s.labelOfFull[g.to]);
  return labels;
}

}  // namespace lwv::kernel::topology
