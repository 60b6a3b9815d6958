// Scripted sessions (../shared/CLI.md): {"version":1,"operations":[...]}, each operation a tool
// stroke in image pixels of the view, a sketch, or a command. An arrow sketch may carry the two
// strokes of a style transfer: {"sketch":ARROW,"source":[[x,y],...],"destination":[[x,y],...]}. A tool operation may choose its
// inference with "inference": "clusters" (default) or "relative-visibility". A session is checked whole before
// anything is applied: an unknown operation, tool or parameter, a malformed entry or a stroke
// outside the image is refused with the entry named, and nothing changes.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/parameters.hpp>
#include <lwv/tool.hpp>

#include "editing/edit_document.hpp"
#include "plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"

namespace lwv::kernel {

struct SessionOperation {
  enum class Kind { Tool, Sketch, Command, Annotate };
  Kind kind = Kind::Command;
  std::string name;                       ///< tool or command name
  std::vector<lwv::PixelPoint> points;    ///< tool and sketch strokes
  std::optional<lwv::Scope> scope;        ///< tools; default: group if a group exists, else local
  lwv::ParameterValues parameters;        ///< tools: checked against the tool's declared parameters
  std::array<float, 3> color{1, 0, 0};    ///< sketches
  /// An arrow sketch's two further strokes, "source" and "destination": a style transfer.
  std::vector<lwv::PixelPoint> sourcePoints, destinationPoints;
  bool relativeVisibility = false;        ///< tools: "inference":"relative-visibility" (default "clusters")
  std::string text;                       ///< annotations: {"annotate":[[x,y],...],"text":"..."}
  std::set<lwv::BranchId> styleSource, styleDestination;  ///< command "style-transfer"
};

struct Session {
  std::vector<SessionOperation> operations;
};

/// Parses and checks a session against the loaded tools and the image size. Throws InputError
/// naming `what` and the operation.
Session parseSession(const std::string& json, const std::string& what, const PluginHost& host, const lwv::Viewport& view);
Session readSession(const std::filesystem::path& file, const PluginHost& host, const lwv::Viewport& view);

/// Applies a checked session to the document, keeping the renderer's tables in step.
void runSession(const Session& session, const PluginHost& host, EditDocument& document, const lwv::BranchList& branches,
                RendererSession& renderer);

/// The tables as deterministic JSON text: {"bins":B,"branches":[{"id","style":{...},"rgba":[[r,g,b,a]...]}]}
/// with 6 significant digits, one branch per line.
std::string dumpTables(const lwv::TransferFunctionTable& table);

}  // namespace lwv::kernel
