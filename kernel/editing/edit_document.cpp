#include "editing/edit_document.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace lwv::kernel {

EditDocument::EditDocument(lwv::TransferFunctionTable table) : table_(std::move(table)) {}

void EditDocument::beginEdit(const std::string& label) {
  if (open_) throw std::logic_error("edit already open");
  open_ = Edit{label, {}, {}, std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
}

EditDocument::RowState EditDocument::stateOf(lwv::BranchId r) const {
  return {std::vector<lwv::Rgba>(table_.row(r), table_.row(r) + table_.bins()), table_.style(r)};
}

void EditDocument::restore(lwv::BranchId r, const RowState& s) {
  std::copy(s.entries.begin(), s.entries.end(), table_.row(r));
  table_.style(r) = s.style;
  changed_.push_back(r);
}

void EditDocument::record(lwv::BranchId r) {
  if (!open_) throw std::logic_error("change outside an edit");
  if (r >= table_.rows()) throw std::out_of_range("branch id beyond the table");
  if (!open_->before.count(r)) open_->before.emplace(r, stateOf(r));
  changed_.push_back(r);
}

lwv::Rgba* EditDocument::row(lwv::BranchId r) {
  record(r);
  return table_.row(r);
}

lwv::BranchStyle& EditDocument::style(lwv::BranchId r) {
  record(r);
  return table_.style(r);
}

BranchSets& EditDocument::mutableSets() {
  if (!open_) throw std::logic_error("change outside an edit");
  if (!open_->setsBefore) open_->setsBefore = sets_;
  return sets_;
}

std::vector<Annotation>& EditDocument::mutableAnnotations() {
  if (!open_) throw std::logic_error("change outside an edit");
  if (!open_->annotationsBefore) open_->annotationsBefore = annotations_;
  return annotations_;
}

LitSphereAssignment& EditDocument::mutableLitSpheres() {
  if (!open_) throw std::logic_error("change outside an edit");
  if (!open_->stylesBefore) open_->stylesBefore = litSpheres_;
  return litSpheres_;
}

void EditDocument::endEdit() {
  if (!open_) return;
  Edit e = std::move(*open_);
  open_.reset();
  for (auto it = e.before.begin(); it != e.before.end();) {
    RowState now = stateOf(it->first);
    if (now.entries == it->second.entries && now.style == it->second.style) {
      it = e.before.erase(it);
    } else {
      e.after.emplace(it->first, std::move(now));
      ++it;
    }
  }
  if (e.setsBefore && *e.setsBefore == sets_) e.setsBefore.reset();
  if (e.setsBefore) e.setsAfter = sets_;
  if (e.annotationsBefore && *e.annotationsBefore == annotations_) e.annotationsBefore.reset();
  if (e.annotationsBefore) e.annotationsAfter = annotations_;
  if (e.stylesBefore && *e.stylesBefore == litSpheres_) e.stylesBefore.reset();
  if (e.stylesBefore) e.stylesAfter = litSpheres_;
  if (e.before.empty() && !e.setsBefore && !e.annotationsBefore && !e.stylesBefore) return;
  undo_.push_back(std::move(e));
  redo_.clear();
}

void EditDocument::cancelEdit() {
  if (!open_) return;
  Edit e = std::move(*open_);
  open_.reset();
  for (const auto& [r, s] : e.before) restore(r, s);
  if (e.setsBefore) sets_ = *e.setsBefore;
  if (e.annotationsBefore) annotations_ = *e.annotationsBefore;
  if (e.stylesBefore) litSpheres_ = *e.stylesBefore;
}

std::vector<lwv::BranchId> EditDocument::apply(const Edit& e, bool forward) {
  std::vector<lwv::BranchId> rows;
  for (const auto& [r, s] : forward ? e.after : e.before) {
    restore(r, s);
    rows.push_back(r);
  }
  if (e.setsBefore) sets_ = forward ? *e.setsAfter : *e.setsBefore;
  if (e.annotationsBefore) annotations_ = forward ? *e.annotationsAfter : *e.annotationsBefore;
  if (e.stylesBefore) litSpheres_ = forward ? *e.stylesAfter : *e.stylesBefore;
  return rows;
}

std::vector<lwv::BranchId> EditDocument::undo() {
  if (undo_.empty()) return {};
  Edit e = std::move(undo_.back());
  undo_.pop_back();
  auto rows = apply(e, false);
  redo_.push_back(std::move(e));
  return rows;
}

std::vector<lwv::BranchId> EditDocument::redo() {
  if (redo_.empty()) return {};
  Edit e = std::move(redo_.back());
  redo_.pop_back();
  auto rows = apply(e, true);
  undo_.push_back(std::move(e));
  return rows;
}

std::vector<lwv::BranchId> EditDocument::takeChangedRows() {
  std::sort(changed_.begin(), changed_.end());
  changed_.erase(std::unique(changed_.begin(), changed_.end()), changed_.end());
  return std::exchange(changed_, {});
}

}  // namespace lwv::kernel
