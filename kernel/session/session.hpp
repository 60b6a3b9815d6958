// Scripted sessions (../shared/CLI.md), {"version":1,"operations":[...]}: the format, read and
// written here; a session runs on an EditingSession (session/editing_session.hpp). The
// operations, one struct per kind (tool stroke, sketch, annotation, split, view, each
// command), are session_operation.hpp's; the commands' table is session_commands.hpp. Strokes are
// in image pixels of the view. A session is checked whole before anything is applied: an unknown
// operation, tool or parameter, a malformed entry or a stroke outside the image is refused with
// the entry named, and nothing changes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <lwv/image.hpp>

#include "editing/edit_document.hpp"
#include "editing/table_dump.hpp"
#include "editing/tool_stroke.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "render/session_view.hpp"
#include "session/session_operation.hpp"

namespace lwv::kernel {

struct Session {
  std::vector<SessionOperation> operations;
};

/// Parses and checks a session against the loaded tools and the image size (the viewport given,
/// then that of each "view" entry). Throws InputError naming `what` and the operation.
Session parseSession(const std::string& json, const std::string& what, const PluginHost& host, const lwv::Viewport& view);

/// The session as JSON text that parseSession reads back to the same operations (one per line).
std::string writeSession(const Session& session);
Session readSession(const std::filesystem::path& file, const PluginHost& host, const lwv::Viewport& view);

/// What a session's tool operation says of a tool stroke (editing/tool_stroke.hpp): its tool,
/// parameters, scope, brush and inference mode; its points are fed by the caller.
ToolStrokeOptions strokeOptionsOf(const ToolOperation& operation);

}  // namespace lwv::kernel
