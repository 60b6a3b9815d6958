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
  /// Relative-visibility mode (Luo, Maji & Dingliana): the smoothed relative visibility H_G per
  /// table bin, in [−1,1]; blend() then weights its change by it instead of by `ranges`. Empty in
  /// the default (clustering) mode.
  std::vector<float> binWeights;
  bool empty() const { return branches.empty(); }
};

/// How a selection change combines with the current selection.
enum class SelectionMode { Replace, Add, Remove };

/// Implemented by the kernel; valid only during the call that received it. Every change made
/// through it between a tool's begin() and end() is one undo step.
class EditContext {
 public:
  virtual ~EditContext() = default;

  virtual const TransferFunctionTable& table() const = 0;
  virtual const BranchList& branches() const = 0;

  /// Feature inference (Guo & Yuan §6.2) for stroke points in image pixels of the current view:
  /// seed pixels grown from the points by a graph cut on the rendered image, their rays, the
  /// working branch (highest mean visibility among unlocked branches), the working set widened
  /// by `scope`, and per branch the value ranges its visible samples cluster in. Empty when the
  /// stroke hits nothing visible or every candidate is locked.
  virtual Inference infer(const Stroke& stroke, Scope scope) = 0;

  /// T'_b = T_b ⊕ rate·ΔT_b on the inferred value ranges of every branch in `where` (locked
  /// branches excepted): colour moved toward `color` in CIE L*a*b* (any component < 0 leaves colour
  /// alone), opacity moved toward `opacity` (< 0 leaves it alone). rate in [0,1] is the time-rate
  /// constant λ; the change fades out over a few bins at the ranges' edges.
  virtual void blend(const Inference& where, const std::array<float, 3>& color, double opacity, double rate) = 0;

  /// Replaces one branch's parameters (brightness, silhouette, hidden, ghost). Ignored for a
  /// locked branch.
  virtual void setStyle(BranchId branch, const BranchStyle& style) = 0;

  virtual void select(const std::vector<BranchId>& branches, SelectionMode mode) = 0;
  virtual std::vector<BranchId> selection() const = 0;
  virtual bool locked(BranchId branch) const = 0;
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
