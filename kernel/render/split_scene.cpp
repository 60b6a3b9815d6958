#include "render/split_scene.hpp"

#include <stdexcept>
#include <string>

namespace lwv::kernel {

SplitScene::SplitScene(const Bundle& bundle) : bundle_(&bundle), branches_(bundle.branches) {}

lwv::LabelView SplitScene::labels() const {
  return {bundle_->volume.dims, labels_.empty() ? bundle_->labels.data() : labels_.data()};
}

void SplitScene::check(const BranchSplit& split, const std::vector<lwv::BranchId>& labels, std::size_t branches) {
  if (split.from >= branches) throw std::invalid_argument("split of branch " + std::to_string(split.from) + ", which does not exist");
  if (split.to != branches)
    throw std::invalid_argument("split into branch " + std::to_string(split.to) + " where the next id is " + std::to_string(branches));
  for (std::uint64_t v : split.voxels)
    if (v >= labels.size() || labels[v] != split.from)
      throw std::invalid_argument("split of branch " + std::to_string(split.from) + " moves voxel " + std::to_string(v) +
                                  ", which is not in it");
}

void SplitScene::apply(const BranchSplit& split) {
  if (labels_.empty()) labels_ = bundle_->labels;
  check(split, labels_, branches_.size());
  branches_.reserve(branches_.size() + 1);  // (what can fail, before any voxel changes)
  applied_.reserve(applied_.size() + 1);
  for (std::uint64_t v : split.voxels) labels_[v] = split.to;
  branches_[split.from] = split.fromAfter;
  branches_.push_back(split.created);
}

void SplitScene::unapply(const BranchSplit& split) {
  for (std::uint64_t v : split.voxels) labels_[v] = split.from;
  branches_.pop_back();
  branches_[split.from] = split.fromBefore;
}

bool SplitScene::sync(const SplitLog& log) {
  std::size_t common = 0;
  while (common < log.size() && common < applied_.size() && log[common] == applied_[common]) ++common;
  if (common == log.size() && common == applied_.size()) return false;
  const SplitLog before = applied_;
  while (applied_.size() > common) {
    unapply(*applied_.back());
    applied_.pop_back();
  }
  try {
    for (std::size_t i = common; i < log.size(); ++i) {
      apply(*log[i]);
      applied_.push_back(log[i]);
    }
  } catch (...) {  // back to the scene of `before`
    while (applied_.size() > common) {
      unapply(*applied_.back());
      applied_.pop_back();
    }
    for (std::size_t i = common; i < before.size(); ++i) {
      apply(*before[i]);
      applied_.push_back(before[i]);
    }
    if (applied_.empty()) labels_ = {};
    throw;
  }
  if (applied_.empty()) labels_ = {};  // the bundle's labels again; the copy's memory goes back
  return true;
}

}  // namespace lwv::kernel
