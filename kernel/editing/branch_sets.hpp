// The branch sets of the editing model (Guo & Yuan §4): the selection S, the locks L, the groups
// G_i, and the drill-down stack (each level: the branches it hid and locked).
#pragma once

#include <map>
#include <set>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv::kernel {

struct BranchSets {
  std::set<lwv::BranchId> selection;
  std::set<lwv::BranchId> locks;
  std::vector<std::set<lwv::BranchId>> groups;  ///< disjoint
  std::vector<std::set<lwv::BranchId>> drillDown;
  /// The ghost view (arrow gesture): its branches, ghosted in the main view, and the ghost factors
  /// they had before, restored by roll-up.
  std::set<lwv::BranchId> ghostView;
  std::map<lwv::BranchId, float> ghostBefore;

  /// The group holding `b`, or nullptr.
  const std::set<lwv::BranchId>* groupOf(lwv::BranchId b) const {
    for (const auto& g : groups)
      if (g.count(b)) return &g;
    return nullptr;
  }

  /// Makes the selection a new group (its branches leave the groups they were in). No-op for an
  /// empty selection.
  void groupSelection() {
    if (selection.empty()) return;
    ungroupSelection();
    groups.push_back(selection);
  }
  /// Removes every group that shares a branch with the selection.
  void ungroupSelection() {
    std::erase_if(groups, [&](const std::set<lwv::BranchId>& g) {
      for (auto b : selection)
        if (g.count(b)) return true;
      return false;
    });
  }
  friend bool operator==(const BranchSets&, const BranchSets&) = default;
};

}  // namespace lwv::kernel
