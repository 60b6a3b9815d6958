#include "model/studio_document.hpp"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include <nlohmann/json.hpp>

#include "common/input_error.hpp"
#include "editing/annotations.hpp"
#include "io/atomic_file.hpp"
#include "io/bounded_read.hpp"
#include "render/transfer_function_spec.hpp"
#include "sketch/sketch_operations.hpp"

namespace lwv::studio {

namespace {

lwv::TransferFunctionTable defaultTable(const kernel::Bundle& bundle) {
  return kernel::tableFrom(kernel::defaultTransferFunction(bundle.volume.view()), bundle.branches.size());
}

// The renderer a newcomer wants: the GPU one when it can run here, else the CPU reference.
std::unique_ptr<kernel::RendererSession> startRenderer(const kernel::PluginHost& host, const kernel::Bundle& bundle,
                                                       const std::string& requested) {
  if (!requested.empty()) return std::make_unique<kernel::RendererSession>(host, requested, bundle);
  std::vector<std::string> order{"cuda", "cpu"};
  for (const auto& n : host.names(lwv::PluginKind::Renderer))
    if (n != "cuda" && n != "cpu") order.push_back(n);
  std::string reasons;
  for (const auto& name : order) {
    if (!host.find(lwv::PluginKind::Renderer, name)) continue;
    try {
      return std::make_unique<kernel::RendererSession>(host, name, bundle);
    } catch (const kernel::InputError& e) {
      reasons += std::string(reasons.empty() ? "" : "; ") + e.what();
    }
  }
  throw kernel::InputError("lwv-studio", "no renderer can run here" + (reasons.empty() ? std::string(" (none loaded)") : ": " + reasons));
}

}  // namespace

// The view starts as the command line's (kernel::SessionView's defaults, ../shared/CLI.md): pixel
// positions read off one carry to the other.
StudioDocument::StudioDocument(const kernel::PluginHost& host, QObject* parent) : QObject(parent), host_(host) {}

StudioDocument::~StudioDocument() = default;

void StudioDocument::open(std::shared_ptr<const kernel::Bundle> bundle, const QString& bundlePath, const QString& renderer) {
  auto edits = std::make_unique<kernel::EditDocument>(defaultTable(*bundle));
  auto session = startRenderer(host_, *bundle, renderer.toStdString());
  session->setTables(edits->table());
  stroke_.reset();
  bundle_ = std::move(bundle);
  bundlePath_ = QFileInfo(bundlePath).absoluteFilePath();
  sessionPath_.clear();
  edits_ = std::move(edits);
  renderer_ = std::move(session);
  session_ = {};
  recordedView_.reset();
  setModified(false);
  emit opened();
  emit rendererChanged(rendererName());
  emit changed();
}

QString StudioDocument::rendererName() const { return renderer_ ? QString::fromStdString(renderer_->name()) : QString(); }

void StudioDocument::setRenderer(const QString& name) {
  if (!isOpen()) return;
  auto session = std::make_unique<kernel::RendererSession>(host_, name.toStdString(), *bundle_);
  session->setSplits(edits_->splits());  // the same regions, rows and styles on the new renderer
  session->setTables(edits_->table());
  session->setLitSpheres(edits_->litSpheres().styles, edits_->litSpheres().light);
  renderer_ = std::move(session);
  emit rendererChanged(rendererName());
  emit changed();
}

std::unique_ptr<kernel::RendererSession> StudioDocument::makeRenderer() const {
  auto renderer = std::make_unique<kernel::RendererSession>(host_, renderer_->name(), *bundle_);
  renderer->setSplits(edits_->splits());  // the regions the main view shows
  return renderer;
}

void StudioDocument::setView(const kernel::SessionView& view) {
  if (view == view_) return;
  view_ = view;
  emit viewChanged();
}

lwv::Camera StudioDocument::camera() const {
  return isOpen() ? kernel::sessionCamera(view_, bundle_->volume.dims, bundle_->volume.spacing) : lwv::Camera{};
}

void StudioDocument::setSettings(const lwv::RenderSettings& settings) {
  settings_ = settings;
  emit viewChanged();
}

void StudioDocument::syncView(double imageScale) {
  lwv::RenderSettings s = settings_;
  s.imageScale = imageScale;
  renderer_->setView(camera(), view_.viewport(), s);
}

lwv::Image StudioDocument::render(double imageScale, lwv::RenderStats* stats) {
  if (!isOpen()) return {};
  // While a stroke paints, its rays must keep the sampling of the image it started on.
  syncView(stroke_ ? 1.0 : imageScale);
  lwv::Image image = renderer_->render(stats);
  kernel::drawAnnotations(image, edits_->annotations(), camera(), view_.viewport(), bundle_->volume.spacing);
  return image;
}

std::vector<lwv::RayTrace> StudioDocument::trace(const std::vector<lwv::PixelPoint>& pixels) {
  syncView(1.0);
  return renderer_->trace(pixels);
}

kernel::OperationReport StudioDocument::apply(const kernel::SessionOperation& operation) {
  if (!isOpen()) throw kernel::InputError("lwv-studio", "open a volume first");
  if (stroke_) throw kernel::InputError("lwv-studio", "a tool stroke is still in progress");
  syncView(1.0);
  const kernel::OperationBefore before = kernel::captureBefore(*edits_, {});
  kernel::applyOperation(operation, host_, *edits_, *renderer_, "the operation");
  record(operation);
  emit changed();
  return kernel::reportOperation(session_.operations.size() - 1, operation, before, *edits_, *renderer_, host_, {});
}

std::optional<kernel::PigtailRemoval> StudioDocument::pigtailTarget(const std::vector<lwv::PixelPoint>& points) {
  if (!isOpen()) return std::nullopt;
  syncView(1.0);
  return kernel::pigtailRemoval(*edits_, *renderer_, kernel::strokeThrough(points));
}

void StudioDocument::beginToolStroke(const kernel::SessionOperation& tool) {
  if (!isOpen()) throw kernel::InputError("lwv-studio", "open a volume first");
  stroke_.reset();
  syncView(1.0);
  stroke_ = std::make_unique<kernel::ToolStroke>(tool, host_, *edits_, *renderer_);
  strokeOperation_ = tool;
}

void StudioDocument::addToolPoint(const lwv::PixelPoint& point) {
  if (!stroke_) return;
  try {
    stroke_->add(point);
  } catch (...) {
    stroke_.reset();  // the stroke cancelled itself: the document is as before it began
    emit changed();
    throw;
  }
  emit changed();
}

void StudioDocument::finishToolStroke() {
  if (!stroke_) return;
  kernel::SessionOperation op = strokeOperation_;
  op.points = stroke_->points();
  try {
    stroke_->finish();
  } catch (...) {
    stroke_.reset();
    emit changed();
    throw;
  }
  stroke_.reset();
  if (!op.points.empty()) record(op);
  emit changed();
}

void StudioDocument::cancelToolStroke() {
  if (!stroke_) return;
  stroke_.reset();  // ToolStroke's destructor restores the document exactly
  emit changed();
}

void StudioDocument::record(const kernel::SessionOperation& operation) {
  if (!recordedView_ || *recordedView_ != view_) {
    kernel::SessionOperation view;
    view.kind = kernel::SessionOperation::Kind::View;
    view.view = view_;
    session_.operations.push_back(view);
    recordedView_ = view_;
  }
  session_.operations.push_back(operation);
  setModified(true);
  autosave();
}

std::string StudioDocument::sessionText() const {
  // The session, plus the bundle it was made on (parseSession ignores other top-level keys).
  const std::string text = kernel::writeSession(session_);
  const std::string head = "{\"version\":1,";
  return head + "\"bundle\":" + nlohmann::json(bundlePath_.toStdString()).dump() + "," + text.substr(head.size());
}

namespace {

// The one writer of every output (io/atomic_file.hpp): a file is replaced atomically, a link
// followed, a device written in place.
void writeAtomically(const QString& path, const std::string& text) { kernel::writeOutputFile(path.toStdString(), text); }

}  // namespace

void StudioDocument::saveSession(const QString& path) {
  writeAtomically(path, sessionText());
  sessionPath_ = path;
  setModified(false);
  discardAutosave();
}

void StudioDocument::loadSession(const QString& path) {
  replaySession(kernel::readBoundedFile(path.toStdString()), path);  // a regular file of bounded size: a FIFO never hangs
  sessionPath_ = path;
  setModified(false);
}

void StudioDocument::replaySession(const std::string& text, const QString& what) {
  if (!isOpen()) throw kernel::InputError(what.toStdString(), "open a volume before loading a session");
  kernel::Session session = kernel::parseSession(text, what.toStdString(), host_, view_.viewport());
  // Replayed on a fresh document and renderer: the current ones stay untouched until it succeeds.
  auto edits = std::make_unique<kernel::EditDocument>(defaultTable(*bundle_));
  auto renderer = std::make_unique<kernel::RendererSession>(host_, renderer_->name(), *bundle_);  // the bundle's regions: no splits yet
  renderer->setTables(edits->table());
  renderer->setView(camera(), view_.viewport(), settings_);
  // Run as the file has it, so that errors number its operations as lwv apply does (from 0).
  kernel::runSession(session, host_, *edits, *renderer, what.toStdString());
  if (session.operations.empty() || session.operations.front().kind != kernel::SessionOperation::Kind::View) {
    kernel::SessionOperation start;  // the view it replayed in, so that the saved session says so
    start.kind = kernel::SessionOperation::Kind::View;
    start.view = view_;
    session.operations.insert(session.operations.begin(), start);
  }
  stroke_.reset();
  edits_ = std::move(edits);
  renderer_ = std::move(renderer);
  session_ = std::move(session);
  for (const auto& op : session_.operations)
    if (op.kind == kernel::SessionOperation::Kind::View) recordedView_ = op.view;
  kernel::SessionView v = *recordedView_;
  v.width = view_.width, v.height = view_.height;  // the camera of the session, the size of this window
  view_ = v;
  setModified(true);
  autosave();
  emit viewChanged();
  emit changed();
}

QString StudioDocument::autosavePath() const {
  const QByteArray dir = qgetenv("LWV_STUDIO_AUTOSAVE_DIR");
  const QString folder = !dir.isEmpty() ? QString::fromLocal8Bit(dir)
                                        : QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/autosave";
  const QByteArray key = QCryptographicHash::hash(bundlePath_.toUtf8(), QCryptographicHash::Sha1).toHex().left(16);
  return folder + "/" + QFileInfo(bundlePath_).completeBaseName() + "-" + QString::fromLatin1(key) + ".json";
}

void StudioDocument::autosave() {
  const QString path = autosavePath();
  QDir().mkpath(QFileInfo(path).absolutePath());
  try {
    writeAtomically(path, sessionText());
  } catch (const kernel::InputError&) {
    // Autosave is a safety net; failing to write it must not stop the edit (the title shows unsaved).
  }
}

void StudioDocument::discardAutosave() {
  if (isOpen()) QFile::remove(autosavePath());
}

void StudioDocument::setModified(bool modified) {
  if (modified == modified_) return;
  modified_ = modified;
  emit modifiedChanged(modified);
}

}  // namespace lwv::studio
