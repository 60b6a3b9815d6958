// The document the user edits — the local transfer-function table and the branch sets — with an
// exact undo/redo stack. An edit records, for every row it touched, the row's entries and style
// before and after, and the sets before and after: undo restores them bit for bit.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <lwv/transfer_function.hpp>

#include "editing/annotations.hpp"
#include "editing/branch_sets.hpp"
#include "render/split_scene.hpp"
#include "render/transfer_function_2d_spec.hpp"
#include "render/styles/lit_sphere.hpp"

namespace lwv::kernel {

/// Which branches are drawn with which lit-sphere style, and the one light all styles share.
struct LitSphereAssignment {
  std::map<lwv::BranchId, LitSphereStyle> styles;
  lwv::Vec3 light = defaultStyleLight();
  bool operator==(const LitSphereAssignment&) const = default;
};

class EditDocument {
 public:
  explicit EditDocument(lwv::TransferFunctionTable table);

  const lwv::TransferFunctionTable& table() const { return table_; }
  const BranchSets& sets() const { return sets_; }

  /// Starts collecting changes into one undo step; `label` names it ("colorize", "lock", ...).
  void beginEdit(const std::string& label);
  /// Closes the step; an edit that changed nothing is dropped. Clears the redo stack otherwise.
  void endEdit();
  /// Throws away the open edit's changes, restoring the document (a failed tool stroke).
  void cancelEdit();
  bool editing() const { return open_.has_value(); }

  /// Mutable access to one row (entries and style), recorded in the open edit.
  lwv::Rgba* row(lwv::BranchId r);
  lwv::BranchStyle& style(lwv::BranchId r);
  /// Mutable access to the sets, recorded in the open edit.
  BranchSets& mutableSets();

  const std::vector<Annotation>& annotations() const { return annotations_; }
  /// Mutable access to the annotations, recorded in the open edit.
  std::vector<Annotation>& mutableAnnotations();
  const LitSphereAssignment& litSpheres() const { return litSpheres_; }
  /// Mutable access to the styles and their light, recorded in the open edit.
  LitSphereAssignment& mutableLitSpheres();

  /// The 2-D transfer-function widgets over (intensity, SUSAN or gradient magnitude), added to the
  /// local tables by the renderers; none at first.
  const TransferFunction2DSpec& widgets2D() const { return widgets2D_; }
  /// Mutable access to the 2-D widgets, recorded in the open edit.
  TransferFunction2DSpec& mutableWidgets2D();

  /// The splits made so far, oldest first (the regions are the bundle's with these applied).
  const SplitLog& splits() const { return splits_; }
  /// Records a split in the open edit. The table grows by the new branch's row, a copy of the cut
  /// branch's row and style; the new branch joins every set the cut one is in (selection, locks,
  /// groups, drill-down levels, ghost view) and takes its lit-sphere style: the image is unchanged
  /// until the user edits one side. Throws std::invalid_argument unless `split->to` is the next row.
  void addSplit(std::shared_ptr<const BranchSplit> split);

  bool canUndo() const { return !undo_.empty(); }
  std::size_t undoSteps() const { return undo_.size(); }
  std::size_t redoSteps() const { return redo_.size(); }
  bool canRedo() const { return !redo_.empty(); }
  /// Returns the rows it changed (for the renderer).
  std::vector<lwv::BranchId> undo();
  std::vector<lwv::BranchId> redo();

  /// Rows changed since the last call (for incremental renderer uploads).
  std::vector<lwv::BranchId> takeChangedRows();

 private:
  struct RowState {
    std::vector<lwv::Rgba> entries;
    lwv::BranchStyle style;
  };
  struct Edit {
    std::string label;
    std::map<lwv::BranchId, RowState> before, after;
    std::optional<BranchSets> setsBefore, setsAfter;
    std::optional<std::vector<Annotation>> annotationsBefore, annotationsAfter;
    std::optional<LitSphereAssignment> stylesBefore, stylesAfter;
    std::optional<TransferFunction2DSpec> widgetsBefore, widgetsAfter;
    std::optional<std::size_t> rowsBefore, rowsAfter;  ///< set when the edit added rows (a split)
    std::optional<SplitLog> splitsBefore, splitsAfter;
  };
  void record(lwv::BranchId r);
  RowState stateOf(lwv::BranchId r) const;
  void restore(lwv::BranchId r, const RowState& s);
  std::vector<lwv::BranchId> apply(const Edit& e, bool forward);

  lwv::TransferFunctionTable table_;
  BranchSets sets_;
  std::vector<Annotation> annotations_;
  LitSphereAssignment litSpheres_;
  TransferFunction2DSpec widgets2D_;
  SplitLog splits_;
  std::optional<Edit> open_;
  std::vector<Edit> undo_, redo_;
  std::vector<lwv::BranchId> changed_;
};

}  // namespace lwv::kernel
