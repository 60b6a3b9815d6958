// Scripted sessions (../shared/CLI.md): {"version":1,"operations":[...]} read, written and run.
// The operations, one struct per kind (tool stroke, sketch, annotation, split, view, each
// command), are session_operation.hpp's; the commands' table is session_commands.hpp. Strokes are
// in image pixels of the view. A session is checked whole before anything is applied: an unknown
// operation, tool or parameter, a malformed entry or a stroke outside the image is refused with
// the entry named, and nothing changes.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <lwv/image.hpp>

#include "editing/edit_document.hpp"
#include "editing/table_dump.hpp"
#include "editing/tool_stroke.hpp"
#include "plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "render/session_view.hpp"
#include "session/session_operation.hpp"

namespace lwv::kernel {

struct OperationReport;  // session/operation_report.hpp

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

/// What a session's tool operation says of a tool stroke (editing/tool_stroke.hpp): its tool,
/// parameters, scope, brush and inference mode; its points are fed by the caller.
ToolStrokeOptions strokeOptionsOf(const ToolOperation& operation);

}  // namespace lwv::kernel
