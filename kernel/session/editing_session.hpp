// The group every edit acts through — the plugins, the bundle, the edit document (tables, branch
// sets, exact undo) and the renderer session showing them — made in one line and kept together,
// instead of four objects assembled by hand and passed along side by side. Sessions run on it
// (run, apply); `lwv apply`, the studio and the test fixtures each hold one.
//
//   kernel::EditingSession editing(host, bundle, "cpu", kernel::tableFrom(spec, bundle.branches.size()));
//   editing.renderer().setView(camera, viewport, settings);
//   editing.run(session);
//
// Not thread-safe: a caller that shares it between threads locks around every use (the studio's
// engine lock).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <lwv/transfer_function.hpp>

#include "bundle/bundle.hpp"
#include "editing/edit_document.hpp"
#include "editing/tool_stroke.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "session/session.hpp"

namespace lwv::kernel {

struct OperationReport;  // session/operation_report.hpp

class EditingSession {
 public:
  /// The document starts from `initial` (one row per branch of the bundle) and the renderer
  /// `rendererName` shows it. `host` and `bundle` are the caller's and must outlive the session.
  /// Throws InputError for an unknown or unusable renderer.
  EditingSession(const PluginHost& host, const Bundle& bundle, const std::string& rendererName,
                 lwv::TransferFunctionTable initial);
  /// The same with a renderer session the caller started on `bundle` (the studio tries several
  /// renderers until one runs).
  EditingSession(const PluginHost& host, const Bundle& bundle, std::unique_ptr<RendererSession> renderer,
                 lwv::TransferFunctionTable initial);
  EditingSession(const EditingSession&) = delete;
  EditingSession& operator=(const EditingSession&) = delete;

  const PluginHost& host() const { return host_; }
  const Bundle& bundle() const { return bundle_; }
  EditDocument& document() { return document_; }
  const EditDocument& document() const { return document_; }
  RendererSession& renderer() { return *renderer_; }
  const RendererSession& renderer() const { return *renderer_; }

  /// Applies a checked session, keeping the renderer's tables and regions (the document's splits)
  /// in step. A "view" entry sets the renderer's camera and viewport (its other settings stay).
  /// Branch ids the session names are checked against the document first, counting the branches
  /// its splits add (InputError, nothing applied). Errors name `what` (the session's file, when
  /// given) and the operation by its 0-based index in the file. With `report`, each operation's
  /// OperationReport (session/operation_report.hpp) is appended. `beforeOperation(i, count)`, when
  /// given, is called before each operation (progress for a window; it may throw to stop the
  /// replay, which then leaves the document part-way).
  void run(const Session& session, const std::string& what = {}, std::vector<OperationReport>* report = nullptr,
           const std::function<void(std::size_t, std::size_t)>& beforeOperation = {});
  /// Applies one checked operation (each a single undo step); `where` names it in errors. Tool
  /// operations run through a ToolStroke, exactly as an interactive stroke does. The branches are
  /// the renderer's (the bundle's with the document's splits).
  void apply(const SessionOperation& operation, const std::string& where);
  /// An interactive tool stroke on this group, fed point by point (editing/tool_stroke.hpp): it
  /// uses the document and the renderer until it is destroyed.
  std::unique_ptr<ToolStroke> beginStroke(const ToolStrokeOptions& options);

  /// A renderer session of the renderer `name` showing this document (its regions, rows and
  /// styles), made without changing the group: a caller may make it outside its lock and hand it
  /// over under the lock (useRenderer). Throws InputError, the group unchanged.
  std::unique_ptr<RendererSession> makeRenderer(const std::string& name) const;
  /// The group's renderer from now on (one of makeRenderer's); the one before is destroyed, so no
  /// stroke of beginStroke may be alive (it holds the renderer it began with).
  void useRenderer(std::unique_ptr<RendererSession> renderer);

 private:
  const PluginHost& host_;
  const Bundle& bundle_;
  EditDocument document_;
  std::unique_ptr<RendererSession> renderer_;  // (a pointer: the studio switches renderers)
};

}  // namespace lwv::kernel
