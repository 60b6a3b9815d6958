#include "topology/simplification.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "common/input_error.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

const char* toString(Measure m) { return m == Measure::Volume ? "volume" : "persistence"; }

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

}  // namespace

Simplification simplify(const Decomposition& d, const SimplifyParams& params, const lwv::VolumeView& volume) {
  const auto& full = d.branches;
  const std::size_t count = full.size();
  const std::vector<std::uint32_t> depth = depths(full);
  std::vector<std::uint32_t> deepestFirst(count);
  std::iota(deepestFirst.begin(), deepestFirst.end(), 0u);
  std::sort(deepestFirst.begin(), deepestFirst.end(), [&](auto a, auto b) { return depth[a] > depth[b]; });

  // Subtree maxima of persistence, subtree sums of voxels: children before parents.
  std::vector<double> subtreePersistence(count), subtreeVoxels(count);
  for (std::size_t i = 0; i < count; ++i) {
    subtreePersistence[i] = full[i].persistence;
    subtreeVoxels[i] = static_cast<double>(full[i].voxels);
  }
  for (std::uint32_t b : deepestFirst) {
    if (b == 0) continue;
    const std::uint32_t p = full[b].parent;
    subtreePersistence[p] = std::max(subtreePersistence[p], subtreePersistence[b]);
    subtreeVoxels[p] += subtreeVoxels[b];
  }
  const std::vector<double>& importance = params.measure == Measure::Volume ? subtreeVoxels : subtreePersistence;
  const double threshold = params.persistence * (volume.maxValue - volume.minValue);

  std::vector<std::uint32_t> order;
  for (std::uint32_t b = 1; b < count; ++b)
    if (params.persistence <= 0.0 || subtreePersistence[b] >= threshold) order.push_back(b);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) {
    if (importance[a] != importance[b]) return importance[a] > importance[b];
    if (depth[a] != depth[b]) return depth[a] < depth[b];
    return a < b;
  });
  std::size_t keep = order.size() + 1;
  if (params.branches > 0) keep = std::min<std::size_t>(keep, params.branches);
  if (keep > 65535)
    throw InputError("preprocess", std::to_string(keep) +
                                       " branches exceed the 65535 labels; give --branches or --persistence");

  Simplification s;
  s.kept.push_back(0);
  s.kept.insert(s.kept.end(), order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep - 1));
  constexpr std::uint32_t kPruned = std::numeric_limits<std::uint32_t>::max();
  s.labelOfFull.assign(count, kPruned);
  for (std::uint32_t id = 0; id < s.kept.size(); ++id) s.labelOfFull[s.kept[id]] = id;
  // Pruned branches fold into their nearest kept ancestor: parents first.
  for (auto it = deepestFirst.rbegin(); it != deepestFirst.rend(); ++it)
    if (s.labelOfFull[*it] == kPruned) s.labelOfFull[*it] = s.labelOfFull[full[*it].parent];

  s.branches.resize(s.kept.size());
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
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (full[i].voxels == 0) continue;
    lwv::BranchInfo& b = s.branches[s.labelOfFull[i]];
    b.voxels += full[i].voxels;
    b.minValue = std::min(b.minValue, full[i].minValue);
    b.maxValue = std::max(b.maxValue, full[i].maxValue);
  }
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
  return labels;
}

}  // namespace lwv::kernel::topology
