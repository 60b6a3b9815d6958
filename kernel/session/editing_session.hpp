// The group every edit acts through — the plugins, the bundle, the edit document (tables, branch
// sets, exact undo) and the renderer session showing them — made in one line and kept together,
// instead of four objects assembled by hand and passed along side by side.
//
//   kernel::EditingSession editing(host, bundle, "cpu", kernel::tableFrom(spec, bundle.branches.size()));
//   editing.renderer().setView(camera, viewport, settings);
//   editing.run(session);
#pragma once

#include <string>
#include <vector>

#include <lwv/transfer_function.hpp>

#include "bundle/bundle.hpp"
#include "editing/edit_document.hpp"
#include "plugins/plugin_host.hpp"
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
  EditingSession(const EditingSession&) = delete;
  EditingSession& operator=(const EditingSession&) = delete;

  const PluginHost& host() const { return host_; }
  const Bundle& bundle() const { return bundle_; }
  EditDocument& document() { return document_; }
  const EditDocument& document() const { return document_; }
  RendererSession& renderer() { return renderer_; }
  const RendererSession& renderer() const { return renderer_; }

  /// runSession on this group (session.hpp): errors name `what` and the operation.
  void run(const Session& session, const std::string& what = {}, std::vector<OperationReport>* report = nullptr);
  /// applyOperation on this group: one undo step.
  void apply(const SessionOperation& operation, const std::string& where);

 private:
  const PluginHost& host_;
  const Bundle& bundle_;
  EditDocument document_;
  RendererSession renderer_;
};

}  // namespace lwv::kernel
