// The operations of a session (../shared/CLI.md), one struct per kind holding only its own fields:
// a tool stroke, a sketch, an annotation, a split, a view, and each command. SessionOperation is
// the variant of them all. A command's struct names itself (kCommand, its "command" in the JSON);
// how it is read, applied and written is its entry in the command table (session_commands.cpp).
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include <lwv/camera.hpp>
#include <lwv/image.hpp>
#include <lwv/parameters.hpp>
#include <lwv/tool.hpp>
#include <lwv/volume.hpp>

#include "editing/slice_plane.hpp"
#include "render/session_view.hpp"
#include "render/transfer_function_2d_spec.hpp"
#include "render/styles/lit_sphere.hpp"

namespace lwv::kernel {

inline constexpr int kDefaultBrush = 12;  ///< pixels the seed region may grow around a stroke

/// {"tool":NAME,"points":[[x,y],...],"scope":..,"brush":..,"inference":..,...tool parameters}
struct ToolOperation {
  std::string tool;
  std::vector<lwv::PixelPoint> points;
  std::optional<lwv::Scope> scope;   ///< default: group if a group exists, else local
  lwv::ParameterValues parameters;   ///< checked against the tool's declared parameters
  int brush = kDefaultBrush;         ///< "brush" in pixels, 1–200
  bool relativeVisibility = false;   ///< "inference":"relative-visibility" (default "clusters")
  /// "slice":{"axis":"x"|"y"|"z","index":K}: a stroke painted in a slice view — its points in the
  /// plane's voxel coordinates (editing/slice_plane.hpp), "brush" the radius in voxels; it acts on
  /// the branches labelling the voxels it covers there (editing/slice_stroke.hpp).
  std::optional<SlicePlane> slice;
};

/// {"sketch":[[x,y],...],"color":[r,g,b]}, recognised as a gesture or drawn as a colored line. An
/// arrow may carry the two strokes of a style transfer: "source" and "destination".
struct SketchOperation {
  std::vector<lwv::PixelPoint> points;
  std::array<float, 3> color{1, 0, 0};
  /// The gesture it was recognised as when parsed (empty: a colored line). Not written: a session
  /// read back recognises it again. The report names it.
  std::string gesture;
  std::vector<lwv::PixelPoint> source, destination;  ///< both empty unless a style transfer
  bool transfersStyle() const { return !source.empty(); }
};

/// {"annotate":[[x,y],...],"text":"..."}: a note anchored at what the stroke covers.
struct AnnotateOperation {
  std::vector<lwv::PixelPoint> points;
  std::string text;
};

/// {"split":[[x,y],...]}: cuts the branch under the stroke in 3-D in two (splits/stroke_split.hpp).
struct SplitOperation {
  std::vector<lwv::PixelPoint> points;
};

/// {"view":{...}}: the camera and image size of the operations after it.
struct ViewOperation {
  SessionView view;
};

// --- the commands, {"command":NAME,...} ---------------------------------------------------------

struct UndoCommand {
  static constexpr const char* kCommand = "undo";
};
struct RedoCommand {
  static constexpr const char* kCommand = "redo";
};
/// The selection becomes one group (its branches leave other groups).
struct GroupCommand {
  static constexpr const char* kCommand = "group";
};
struct UngroupCommand {
  static constexpr const char* kCommand = "ungroup";
};
/// The selection is locked: no edit changes it.
struct LockCommand {
  static constexpr const char* kCommand = "lock";
};
struct UnlockCommand {
  static constexpr const char* kCommand = "unlock";
};
struct SelectNoneCommand {
  static constexpr const char* kCommand = "select-none";
};
/// The innermost drill-down undone.
struct RollUpCommand {
  static constexpr const char* kCommand = "roll-up";
};

/// {"command":"select","branches":[ids],"mode":"replace"|"add"|"remove"}: what the studio records
/// for clicks in its branch list.
struct SelectCommand {
  static constexpr const char* kCommand = "select";
  std::set<lwv::BranchId> branches;
  lwv::SelectionMode mode = lwv::SelectionMode::Replace;
};

/// {"command":"style-transfer","from":[ids],"to":[ids]}: "to" empty means the selection.
struct StyleTransferCommand {
  static constexpr const char* kCommand = "style-transfer";
  std::set<lwv::BranchId> from, to;
};

/// {"command":"style","style":{...}} gives the selected branches (locked ones excepted) a
/// lit-sphere style (styles/style_json.hpp); "style":null (no style) removes theirs.
struct StyleCommand {
  static constexpr const char* kCommand = "style";
  std::optional<LitSphereStyle> style;
};

/// {"command":"light","direction":[x,y,z]}: the one light of every style (eye space).
struct LightCommand {
  static constexpr const char* kCommand = "light";
  lwv::Vec3 direction{0, 0, 1};
};

/// {"command":"set-tf","points":[[v,r,g,b,a],...]}: every unlocked branch's table becomes this
/// transfer function (a design-gallery choice), one undo step. With "branches":[ids], only those
/// branches' (locked ones still excepted): the studio's TF panel.
struct SetTfCommand {
  static constexpr const char* kCommand = "set-tf";
  std::vector<std::array<float, 5>> points;
  std::set<lwv::BranchId> branches;  ///< empty: every branch
};

/// {"command":"set-tf2d","tf2d":{...}}: the 2-D widgets become these (the --tf2d file's form:
/// render/transfer_function_2d_spec.hpp), one undo step: the studio's 2-D histogram panel writes
/// one per edit (create, move, resize, delete, colour, opacity).
struct SetTf2dCommand {
  static constexpr const char* kCommand = "set-tf2d";
  TransferFunction2DSpec tf2d;
};

/// A command's struct: one that names its "command".
template <typename T>
concept SessionCommandType = requires { T::kCommand; };

using SessionOperation =
    std::variant<ToolOperation, SketchOperation, AnnotateOperation, SplitOperation, ViewOperation,  //
                 UndoCommand, RedoCommand, GroupCommand, UngroupCommand, LockCommand, UnlockCommand, SelectNoneCommand,
                 RollUpCommand, SelectCommand, StyleTransferCommand, StyleCommand, LightCommand, SetTfCommand, SetTf2dCommand>;

/// The "command" of a command operation; null for the other kinds.
inline const char* commandName(const SessionOperation& operation) {
  return std::visit(
      [](const auto& o) -> const char* {
        if constexpr (SessionCommandType<std::decay_t<decltype(o)>>) return std::decay_t<decltype(o)>::kCommand;
        else return nullptr;
      },
      operation);
}

}  // namespace lwv::kernel
