// lwv SDK — the tool plugin interface (plugins/tools/*) and the EditContext the kernel gives it.
//
// A tool never touches the table or the renderer itself: it asks the EditContext, and every
// change it requests becomes one undoable command in the kernel. A stroke is one begin(), any
// number of addPoint(), and one end(); the kernel groups all changes of one stroke into a single
// undo step.
//
// Threading: all calls come from the kernel's editing thread. Errors: throw lwv::PluginError;
// the kernel then rolls back the stroke's changes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <lwv/branch.hpp>
#include <lwv/parameters.hpp>
#include <lwv/stroke.hpp>
#include <lwv/transfer_function.hpp>

namespace lwv {

/// Which branches a stroke may edit: the inferred working branch (local), the group it belongs
/// to (group), or every branch that is not locked (global).
enum class Scope { Local, Group, Global };

/// A value interval in normalized units [0,1].
struct ValueRange {
  double low = 0.0;
  double high = 1.0;
};

/// What feature inference found under a stroke (Guo & Yuan §6.2).
struct Inference {
  BranchId workingBranch = 0;                 ///< highest mean visibility among unlocked branches
  std::vector<BranchId> branches;             ///< the working set B (widened by scope)
  std::vector<std::vector<ValueRange>> ranges;  ///< per entry of `branches`: value ranges to edit
  bool empty() const { return branches.empty(); }
};

/// How a selection change combines with the current selection.
enum class SelectionMode { Replace, Add, Remove };

/// Implemented by the kernel; valid only during the call that received it.
class EditContext {
 public:
  virtual ~EditContext() = default;

  virtual const TransferFunctionTable& table() const = 0;
  virtual const BranchList& branches() const = 0;

  /// Feature inference for the stroke points given so far (image pixels of the current view).
  virtual Inference infer(const Stroke& stroke, Scope scope) = 0;

  /// T'_b = T_b ⊕ rate·ΔT over the inferred ranges: colour blended toward `color` in CIE L*a*b*
  /// (a negative component leaves colour unchanged), opacity multiplied by `opacityFactor` (1 keeps
  /// it). rate in [0,1] is the time-rate constant λ.
  virtual void blend(const Inference& where, const std::array<float, 3>& color, double opacityFactor,
                     double rate) = 0;

  /// Sets the per-branch parameters of every branch in `where`.
  virtual void setStyle(const Inference& where, const BranchStyle& style) = 0;

  virtual void select(const std::vector<BranchId>& branches, SelectionMode mode) = 0;
  virtual std::vector<BranchId> selection() const = 0;
};

/// What a front end shows for a tool.
struct ToolInfo {
  std::string label;        ///< e.g. "Colorize"
  std::string description;
  std::vector<ParameterSpec> parameters;
};

class Tool {
 public:
  virtual ~Tool() = default;
  virtual ToolInfo info() const = 0;
  virtual void begin(EditContext& context, const ParameterValues& parameters, Scope scope) = 0;
  virtual void addPoint(EditContext& context, const StrokePoint& point) = 0;
  virtual void end(EditContext& context) = 0;
};

}  // namespace lwv
