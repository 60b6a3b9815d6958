#include "session/editing_session.hpp"

#include <optional>
#include <set>
#include <utility>

#include "core/common/input_error.hpp"
#include "core/common/overloaded.hpp"
#include "editing/inference/seed_pixels.hpp"
#include "session/operation_report.hpp"
#include "session/session_commands.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "editing/splits/stroke_split.hpp"

namespace lwv::kernel {

namespace {

// --- one function per kind of operation; the commands have theirs in session_commands.cpp ------

/// Cuts the branch under the stroke in two, as one undo step, and shows the new regions.
void applySplit(const SplitOperation& op, EditDocument& doc, RendererSession& renderer, const std::string& where) {
  auto split = splitUnderStroke(op.points, renderer, doc.table(), where + " (split)");
  doc.beginEdit("split");
  doc.addSplit(std::move(split));
  doc.takeChangedRows();
  try {  // shown before it becomes an undo step: a renderer that fails leaves no split behind
    renderer.setSplits(doc.splits());
    renderer.setTables(doc.table());
  } catch (...) {
    doc.cancelEdit();
    doc.takeChangedRows();
    try {  // the renderer back to the document's regions and rows, as far as it will go
      renderer.setSplits(doc.splits());
      renderer.setTables(doc.table());
    } catch (...) {
    }
    throw;
  }
  doc.endEdit();
}

/// The camera and viewport change; the renderer's other settings stay.
void applyView(const ViewOperation& op, RendererSession& renderer) {
  renderer.setView(sessionCamera(op.view, renderer.bundle().volume.dims, renderer.bundle().volume.spacing), op.view.viewport(),
                   renderer.settings());
}

void applyAnnotation(const AnnotateOperation& op, EditDocument& doc, RendererSession& renderer, const std::string& where) {
  const lwv::Image image = renderer.recallOrRender();
  const auto anchor = anchorUnder(renderer.trace(strokePixels(image, op.points)));
  if (!anchor) throw InputError(where + " (annotate)", "nothing visible under the stroke to anchor the annotation to");
  doc.beginEdit("annotate");
  doc.mutableAnnotations().push_back({*anchor, op.text});
  doc.endEdit();
}

void applySketchOperation(const SketchOperation& op, const PluginHost& host, EditDocument& doc, RendererSession& renderer,
                          const std::string& where) {
  if (op.transfersStyle())
    applyStyleTransferSketch(strokeThrough(op.source), strokeThrough(op.destination), doc, renderer.branches(), renderer,
                             where + " (style transfer)");
  else  // (recognised again: a studio's operation need not name its gesture)
    applySketch(recognizeSketch(host, strokeThrough(op.points), where), op.color, doc, renderer.branches(), renderer,
                where + " (sketch)");
}

/// Through a ToolStroke, exactly as an interactive stroke.
void applyTool(const ToolOperation& op, const PluginHost& host, EditDocument& doc, RendererSession& renderer, const std::string& where) {
  try {
    ToolStroke stroke(strokeOptionsOf(op), host, doc, renderer);
    for (const auto& p : op.points) stroke.add(p);
    stroke.finish();
  } catch (const InputError& e) {
    throw InputError(where + " (tool '" + op.tool + "')", e.reason());
  }
}

void applyOperationToDocument(const SessionOperation& op, const PluginHost& host, EditDocument& doc, RendererSession& renderer,
                              const std::string& where) {
  std::visit(Overloaded{
                 [&](const ToolOperation& tool) { applyTool(tool, host, doc, renderer, where); },
                 [&](const SketchOperation& sketch) { applySketchOperation(sketch, host, doc, renderer, where); },
                 [&](const AnnotateOperation& annotation) { applyAnnotation(annotation, doc, renderer, where); },
                 [&](const SplitOperation& split) { applySplit(split, doc, renderer, where); },
                 [&](const ViewOperation& view) { applyView(view, renderer); },
                 [&](const SessionCommandType auto&) { commandOf(op)->apply(op, doc, renderer, where); },
             },
             op);
}

/// Branch ids a command names must exist in this bundle, or be made by a split before it; checked
/// before any operation applies (parseSession cannot: it knows no bundle). Out-of-range ids used to
/// be skipped silently.
void checkBranchIds(const Session& session, std::size_t branches, const std::string& prefix) {
  std::size_t splits = 0;
  for (std::size_t i = 0; i < session.operations.size(); ++i) {
    const auto& op = session.operations[i];
    if (std::holds_alternative<SplitOperation>(op)) ++branches, ++splits;  // (at most: a split that fails stops the session)
    const SessionCommand* command = commandOf(op);
    if (!command) continue;
    for (const std::set<lwv::BranchId>& ids : command->branchesNamed(op))
      if (!ids.empty() && *ids.rbegin() >= branches)
        throw InputError(prefix + "operation " + std::to_string(i),
                         "branch " + std::to_string(*ids.rbegin()) + " does not exist (the bundle has " + std::to_string(branches) +
                             " branches" + (splits ? " with the session's splits before it" : "") + ", ids 0 to " +
                             std::to_string(branches - 1) + ")");
  }
}

}  // namespace

EditingSession::EditingSession(const PluginHost& host, const Bundle& bundle, const std::string& rendererName,
                               lwv::TransferFunctionTable initial)
    : EditingSession(host, bundle, std::make_unique<RendererSession>(host, rendererName, bundle), std::move(initial)) {}

EditingSession::EditingSession(const PluginHost& host, const Bundle& bundle, std::unique_ptr<RendererSession> renderer,
                               lwv::TransferFunctionTable initial)
    : host_(host), bundle_(bundle), document_(std::move(initial)), renderer_(std::move(renderer)) {
  renderer_->setTables(document_.table());
}

void EditingSession::apply(const SessionOperation& op, const std::string& where) {
  applyOperationToDocument(op, host_, document_, *renderer_, where);
  if (renderer_->setSplits(document_.splits())) renderer_->setTables(document_.table());  // (a path that changed the regions unseen)
  // Styles follow the document (a style or light command, undo, redo, a style transfer); the
  // renderer session sends them only when they changed.
  renderer_->setLitSpheres(document_.litSpheres().styles, document_.litSpheres().light);
  renderer_->showWidgets2D(document_.widgets2D());  // (drawn once the renderer has their property: setProperty)
}

void EditingSession::run(const Session& session, const std::string& what, std::vector<OperationReport>* report,
                         const std::function<void(std::size_t, std::size_t)>& beforeOperation) {
  const std::string prefix = what.empty() ? "" : what + ": ";
  checkBranchIds(session, document_.table().rows(), prefix);
  lwv::Image image;  // with a report: the view after the operation before (one render per operation)
  if (report) image = renderer_->render();
  for (std::size_t i = 0; i < session.operations.size(); ++i) {
    if (beforeOperation) beforeOperation(i, session.operations.size());
    std::optional<OperationBefore> before;
    if (report) before = captureBefore(document_, std::move(image));
    apply(session.operations[i], prefix + "operation " + std::to_string(i));
    if (!report) continue;
    image = renderer_->render();
    report->push_back(reportOperation(i, session.operations[i], *before, document_, *renderer_, host_, image));
  }
}

std::unique_ptr<ToolStroke> EditingSession::beginStroke(const ToolStrokeOptions& options) {
  return std::make_unique<ToolStroke>(options, host_, document_, *renderer_);
}

std::unique_ptr<RendererSession> EditingSession::makeRenderer(const std::string& name) const {
  auto renderer = std::make_unique<RendererSession>(host_, name, bundle_);
  renderer->setSplits(document_.splits());  // the same regions, rows and styles on the new renderer
  renderer->setTables(document_.table());
  renderer->setLitSpheres(document_.litSpheres().styles, document_.litSpheres().light);
  return renderer;
}

void EditingSession::useRenderer(std::unique_ptr<RendererSession> renderer) { renderer_ = std::move(renderer); }

}  // namespace lwv::kernel
