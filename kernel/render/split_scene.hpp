// The regions a renderer draws: the bundle's labels and branches with the document's splits
// applied (Guo & Yuan's branches, cut in 3-D by the user where topology could not tell two
// features apart). A split is a value: the branch it cut, the id of the new branch, the voxels that
// moved, and both branches' records before and after, so that applying and unapplying it are exact
// inverses and undo needs nothing else. The labels are copied only when the first split arrives:
// a scene without splits costs nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <lwv/branch.hpp>
#include <lwv/volume.hpp>

#include "bundle/bundle.hpp"

namespace lwv::kernel {

struct BranchSplit {
  lwv::BranchId from = 0;              ///< the branch that was cut
  lwv::BranchId to = 0;                ///< the new branch: always the next id (the table's new row)
  std::vector<std::uint64_t> voxels;   ///< the voxels that moved from `from` to `to`, ascending
  lwv::BranchInfo fromBefore;          ///< `from` as it was
  lwv::BranchInfo fromAfter;           ///< `from` without the moved voxels
  lwv::BranchInfo created;             ///< the new branch
};

/// The splits in the order they were made; shared, so that undo steps copy pointers, not voxels.
using SplitLog = std::vector<std::shared_ptr<const BranchSplit>>;

class SplitScene {
 public:
  /// The bundle must outlive the scene.
  explicit SplitScene(const Bundle& bundle);

  /// Makes the scene show exactly `log`: unapplies the splits applied since their common prefix,
  /// newest first, then applies the rest. Returns whether anything changed. Throws
  /// std::invalid_argument for a split that does not fit (a `to` other than the next id, a voxel
  /// outside the grid or not in `from`); the scene is then as before the call.
  bool sync(const SplitLog& log);

  lwv::LabelView labels() const;
  const lwv::BranchList& branches() const { return branches_; }
  const SplitLog& applied() const { return applied_; }

 private:
  void apply(const BranchSplit& split);
  void unapply(const BranchSplit& split);
  static void check(const BranchSplit& split, const std::vector<lwv::BranchId>& labels, std::size_t branches);

  const Bundle* bundle_;
  std::vector<lwv::BranchId> labels_;  ///< empty until the first split: the bundle's labels are shown
  lwv::BranchList branches_;
  SplitLog applied_;
};

}  // namespace lwv::kernel
