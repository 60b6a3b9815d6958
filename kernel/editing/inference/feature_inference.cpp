#include "editing/inference/feature_inference.hpp"

#include <algorithm>
#include <numeric>

namespace lwv::kernel {

std::vector<lwv::ValueRange> clusterValues(const std::vector<std::pair<float, float>>& samples) {
  constexpr int kBins = 64;
  std::vector<double> h(kBins, 0.0);
  for (const auto& [s, w] : samples) h[std::min(kBins - 1, static_cast<int>(std::clamp(s, 0.f, 1.f) * kBins))] += w;
  // Grow a region around each remaining peak (bins ≥ 5 % of the peak), heaviest regions first.
  struct Cluster {
    int lo, hi;
    double weight;
  };
  std::vector<Cluster> clusters;
  for (int k = 0; k < 4; ++k) {
    const int peak = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
    if (!(h[peak] > 0)) break;
    int lo = peak, hi = peak;
    while (lo > 0 && h[lo - 1] > 0 && h[lo - 1] >= 0.05 * h[peak]) --lo;
    while (hi + 1 < kBins && h[hi + 1] > 0 && h[hi + 1] >= 0.05 * h[peak]) ++hi;
    clusters.push_back({lo, hi, std::accumulate(h.begin() + lo, h.begin() + hi + 1, 0.0)});
    std::fill(h.begin() + lo, h.begin() + hi + 1, 0.0);
  }
  std::sort(clusters.begin(), clusters.end(), [](const Cluster& a, const Cluster& b) { return a.weight > b.weight; });
  std::vector<lwv::ValueRange> out;
  for (std::size_t k = 0; k < clusters.size() && k < 2; ++k) {
    if (k == 1 && clusters[1].weight < 0.25 * clusters[0].weight) break;
    out.push_back({std::max(0, clusters[k].lo - 1) / static_cast<double>(kBins),
                   std::min(kBins, clusters[k].hi + 2) / static_cast<double>(kBins)});
  }
  return out;
}

namespace {

const std::set<lwv::BranchId>* groupOf(const BranchRules& rules, lwv::BranchId b) {
  for (const auto& g : rules.groups)
    if (g.count(b)) return &g;
  return nullptr;
}

}  // namespace

lwv::Inference inferFeatures(const std::vector<lwv::RayTrace>& traces, const BranchRules& rules, lwv::Scope scope,
                             std::size_t branchCount) {
  lwv::Inference result;
  std::vector<double> visibility(branchCount, 0.0);
  for (const auto& t : traces)
    for (const auto& s : t.samples)
      if (s.branch < branchCount) visibility[s.branch] += s.visibility;
  int working = -1;
  for (std::size_t b = 0; b < branchCount; ++b)
    if (!rules.locks.count(static_cast<lwv::BranchId>(b)) && visibility[b] > 0 && (working < 0 || visibility[b] > visibility[working]))
      working = static_cast<int>(b);
  if (working < 0) return result;
  result.workingBranch = static_cast<lwv::BranchId>(working);

  std::vector<lwv::BranchId> set;
  if (scope == lwv::Scope::Global) {
    for (std::size_t b = 0; b < branchCount; ++b) set.push_back(static_cast<lwv::BranchId>(b));
  } else if (const auto* group = scope == lwv::Scope::Group ? groupOf(rules, result.workingBranch) : nullptr) {
    set.assign(group->begin(), group->end());
  } else {
    set.push_back(result.workingBranch);
  }
  std::erase_if(set, [&](lwv::BranchId b) { return rules.locks.count(b) > 0; });

  // The samples of B, clustered together: the value ranges the stroke is about.
  std::vector<bool> inSet(branchCount, false);
  for (auto b : set) inSet[b] = true;
  std::vector<std::pair<float, float>> all;
  std::vector<std::vector<std::pair<float, float>>> own(branchCount);
  for (const auto& t : traces)
    for (const auto& s : t.samples)
      if (s.branch < branchCount && inSet[s.branch] && s.visibility > 0) {
        all.emplace_back(s.scalar, s.visibility);
        own[s.branch].emplace_back(s.scalar, s.visibility);
      }
  const auto shared = clusterValues(all);
  for (auto b : set) {
    result.branches.push_back(b);
    // A branch with visible samples of its own gets its own clusters; others share B's.
    result.ranges.push_back(own[b].empty() ? shared : clusterValues(own[b]));
  }
  return result;
}

}  // namespace lwv::kernel
