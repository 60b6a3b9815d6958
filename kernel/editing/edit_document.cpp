#include "editing/edit_document.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace lwv::kernel {

EditDocument::EditDocument(lwv::TransferFunctionTable table) : table_(std::move(table)) {}

void EditDocument::beginEdit(const std::string& label) {
  if (open_) throw std::logic_error("edit already open");
  open_ = Edit{};
  open_->label = label;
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
  const bool added = open_->rowsBefore && r >= *open_->rowsBefore;  // a row of this edit: nothing to restore
  if (!added && !open_->before.count(r)) open_->before.emplace(r, stateOf(r));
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

TransferFunction2DSpec& EditDocument::mutableWidgets2D() {
  if (!open_) throw std::logic_error("change outside an edit");
  if (!open_->widgetsBefore) open_->widgetsBefore = widgets2D_;
  return widgets2D_;
}

void EditDocument::addSplit(std::shared_ptr<const BranchSplit> split) {
  if (!open_) throw std::logic_error("change outside an edit");
  if (!split || split->to != table_.rows() || split->from >= table_.rows())
    throw std::invalid_argument("a split adds the next row of the table");
  if (!open_->rowsBefore) open_->rowsBefore = table_.rows();
  if (!open_->splitsBefore) open_->splitsBefore = splits_;
  const lwv::BranchId from = split->from, to = split->to;
  table_.resizeRows(table_.rows() + 1);
  std::copy(table_.row(from), table_.row(from) + table_.bins(), table_.row(to));
  table_.style(to) = table_.style(from);
  changed_.push_back(to);
  BranchSets& sets = mutableSets();
  for (auto* set : {&sets.selection, &sets.locks, &sets.ghostView})
    if (set->count(from)) set->insert(to);
  for (auto& group : sets.groups)
    if (group.count(from)) group.insert(to);
  for (auto& level : sets.drillDown)
    if (level.count(from)) level.insert(to);
  if (const auto it = sets.ghostBefore.find(from); it != sets.ghostBefore.end()) sets.ghostBefore[to] = it->second;
  if (const auto it = litSpheres_.styles.find(from); it != litSpheres_.styles.end()) {
    const LitSphereStyle style = it->second;
    mutableLitSpheres().styles[to] = style;
  }
  splits_.push_back(std::move(split));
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
  if (e.widgetsBefore && *e.widgetsBefore == widgets2D_) e.widgetsBefore.reset();
  if (e.widgetsBefore) e.widgetsAfter = widgets2D_;
  if (e.rowsBefore) {
    e.rowsAfter = table_.rows();
    for (std::size_t r = *e.rowsBefore; r < table_.rows(); ++r) e.after.emplace(static_cast<lwv::BranchId>(r), stateOf(static_cast<lwv::BranchId>(r)));
  }
  if (e.splitsBefore) e.splitsAfter = splits_;
  if (e.before.empty() && !e.setsBefore && !e.annotationsBefore && !e.stylesBefore && !e.widgetsBefore && !e.rowsBefore && !e.splitsBefore) return;
  undo_.push_back(std::move(e));
  redo_.clear();
}

void EditDocument::cancelEdit() {
  if (!open_) return;
  Edit e = std::move(*open_);
  open_.reset();
  for (const auto& [r, s] : e.before) restore(r, s);
  if (e.rowsBefore) table_.resizeRows(*e.rowsBefore);
  if (e.splitsBefore) splits_ = *e.splitsBefore;
  if (e.setsBefore) sets_ = *e.setsBefore;
  if (e.annotationsBefore) annotations_ = *e.annotationsBefore;
  if (e.stylesBefore) litSpheres_ = *e.stylesBefore;
  if (e.widgetsBefore) widgets2D_ = *e.widgetsBefore;
}

std::vector<lwv::BranchId> EditDocument::apply(const Edit& e, bool forward) {
  std::vector<lwv::BranchId> rows;
  if (forward && e.rowsAfter) table_.resizeRows(*e.rowsAfter);  // the rows a split added, before their contents
  for (const auto& [r, s] : forward ? e.after : e.before) {
    restore(r, s);
    rows.push_back(r);
  }
  if (!forward && e.rowsBefore) table_.resizeRows(*e.rowsBefore);
  if (e.splitsBefore) splits_ = forward ? *e.splitsAfter : *e.splitsBefore;
  if (e.setsBefore) sets_ = forward ? *e.setsAfter : *e.setsBefore;
  if (e.annotationsBefore) annotations_ = forward ? *e.annotationsAfter : *e.annotationsBefore;
  if (e.stylesBefore) litSpheres_ = forward ? *e.stylesAfter : *e.stylesBefore;
  if (e.widgetsBefore) widgets2D_ = forward ? *e.widgetsAfter : *e.widgetsBefore;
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
  std::erase_if(changed_, [&](lwv::BranchId r) { return r >= table_.rows(); });  // rows an undo removed
  return std::exchange(changed_, {});
}

}  // namespace lwv::kernel
