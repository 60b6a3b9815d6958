// Scripted sessions (../shared/CLI.md): {"version":1,"operations":[...]}, each operation a tool
// stroke in image pixels of the view, a sketch, a command (including "select", which the studio
// records for clicks in its branch list), an annotation, or a view. An arrow sketch may carry the two
// strokes of a style transfer: {"sketch":ARROW,"source":[[x,y],...],"destination":[[x,y],...]}. A split,
// {"split":[[x,y],...]}, cuts the branch under its stroke in 3-D in two (splits/stroke_split.hpp). A tool operation may choose its
// inference with "inference": "clusters" (default) or "relative-visibility". A session is checked whole before
// anything is applied: an unknown operation, tool or parameter, a malformed entry or a stroke
// outside the image is refused with the entry named, and nothing changes.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/parameters.hpp>
#include <lwv/tool.hpp>

#include "editing/edit_document.hpp"
#include "editing/table_dump.hpp"
#include "editing/tool_stroke.hpp"
#include "plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "render/session_view.hpp"

namespace lwv::kernel {

struct OperationReport;  // session/operation_report.hpp

inline constexpr int kDefaultBrush = 12;  ///< pixels the seed region may grow around a stroke

struct SessionOperation {
  enum class Kind { Tool, Sketch, Command, Annotate, View, Split };
  Kind kind = Kind::Command;
  std::string name;                       ///< tool or command name
  std::vector<lwv::PixelPoint> points;    ///< tool, sketch, annotation and split strokes
  std::optional<lwv::Scope> scope;        ///< tools; default: group if a group exists, else local
  lwv::ParameterValues parameters;        ///< tools: checked against the tool's declared parameters
  int brush = kDefaultBrush;              ///< tools: "brush" in pixels, 1–200
  std::array<float, 3> color{1, 0, 0};    ///< sketches
  /// An arrow sketch's two further strokes, "source" and "destination": a style transfer.
  std::vector<lwv::PixelPoint> sourcePoints, destinationPoints;
  bool relativeVisibility = false;        ///< tools: "inference":"relative-visibility" (default "clusters")
  std::string text;                       ///< annotations: {"annotate":[[x,y],...],"text":"..."}
  std::set<lwv::BranchId> styleSource, styleDestination;  ///< command "style-transfer"
  /// command "select": {"command":"select","branches":[ids],"mode":"replace"|"add"|"remove"}
  std::set<lwv::BranchId> selectBranches;
  lwv::SelectionMode selectMode = lwv::SelectionMode::Replace;
  /// command "set-tf": {"command":"set-tf","points":[[v,r,g,b,a],...]} — every unlocked branch's
  /// table becomes this transfer function (a design-gallery choice), one undo step. With
  /// "branches":[ids], only those branches' (locked ones still excepted): the studio's TF panel.
  std::vector<std::array<float, 5>> tfPoints;
  std::set<lwv::BranchId> tfBranches;  ///< empty: every branch
  /// command "style": {"command":"style","style":{...}} gives the selected branches (locked ones
  /// excepted) a lit-sphere style (styles/style_json.hpp); "style":null removes theirs.
  std::optional<LitSphereStyle> litSphere;
  /// command "set-tf2d": {"command":"set-tf2d","tf2d":{...}} — the 2-D widgets become these (the
  /// --tf2d file's form: render/transfer_function_2d_spec.hpp), one undo step: the studio's 2-D
  /// histogram panel writes one per edit (create, move, resize, delete, colour, opacity).
  TransferFunction2DSpec tf2d;
  /// command "light": {"command":"light","direction":[x,y,z]} — the one light of every style (eye space).
  lwv::Vec3 light{0, 0, 1};
  SessionView view;                        ///< Kind::View
};

struct Session {
  std::vector<SessionOperation> operations;
};

/// Parses and checks a session against the loaded tools and the image size (the viewport given,
/// then that of each "view" entry). Throws InputError naming `what` and the operation.
Session parseSession(const std::string& json, const std::string& what, const PluginHost& host, const lwv::Viewport& view);

/// The session as JSON text that parseSession reads back to the same operations (one per line).
std::string writeSession(const Session& session);
Session readSession(const std::filesystem::path& file, const PluginHost& host, const lwv::Viewport& view);

/// Applies a checked session to the document, keeping the renderer's tables and regions (the
/// document's splits) in step. A "view" entry sets the renderer's camera and viewport (its other
/// settings stay). Branch ids the session names are checked against the document first, counting
/// the branches its splits add (InputError, nothing applied). Errors name `what` (the session's
/// file, when given) and the operation by its 0-based index in the file.
/// With `report`, each operation's OperationReport (session/operation_report.hpp) is appended.
/// `beforeOperation(i, count)`, when given, is called before each operation (progress for a
/// window; it may throw to stop the replay, which then leaves the document part-way).
void runSession(const Session& session, const PluginHost& host, EditDocument& document, RendererSession& renderer,
                const std::string& what = {}, std::vector<OperationReport>* report = nullptr,
                const std::function<void(std::size_t, std::size_t)>& beforeOperation = {});

/// Applies one checked operation (each a single undo step); `where` names it in errors. Tool
/// operations run through a ToolStroke, exactly as an interactive stroke does. The branches are
/// the renderer's (the bundle's with the document's splits).
void applyOperation(const SessionOperation& operation, const PluginHost& host, EditDocument& document, RendererSession& renderer,
                    const std::string& where);

/// What a session operation says of a tool stroke (editing/tool_stroke.hpp): its tool,
/// parameters, scope, brush and inference mode; its points are fed by the caller.
ToolStrokeOptions strokeOptionsOf(const SessionOperation& operation);

}  // namespace lwv::kernel
