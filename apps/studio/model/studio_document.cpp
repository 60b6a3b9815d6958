#include "model/studio_document.hpp"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <utility>

#include "core/common/input_error.hpp"
#include "editing/annotations.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/bounded_read.hpp"
#include "render/transfer_function_spec.hpp"
#include "editing/sketch/sketch_operations.hpp"

namespace lwv::studio {

namespace {

lwv::TransferFunctionTable defaultTable(const kernel::Bundle& bundle) {
  return kernel::tableFrom(kernel::defaultTransferFunction(bundle.volume.view()), bundle.branches.size());
}

// The view's full frames are kept: a stroke, a sketch or an annotation begins on the frame the
// view shows, which the render worker has just rendered.
std::unique_ptr<kernel::RendererSession> rememberingFullFrames(std::unique_ptr<kernel::RendererSession> renderer) {
  renderer->rememberFullFrames(true);
  return renderer;
}

// The renderer a newcomer wants: the GPU one when it can run here, else the CPU reference.
std::unique_ptr<kernel::RendererSession> startRenderer(const kernel::PluginHost& host, const kernel::Bundle& bundle,
                                                       const std::string& requested) {
  if (!requested.empty()) return rememberingFullFrames(std::make_unique<kernel::RendererSession>(host, requested, bundle));
  std::vector<std::string> order{"cuda", "cpu"};
  for (const auto& n : host.names(lwv::PluginKind::Renderer))
    if (n != "cuda" && n != "cpu") order.push_back(n);
  std::string reasons;
  for (const auto& name : order) {
    if (!host.find(lwv::PluginKind::Renderer, name)) continue;
    try {
      return rememberingFullFrames(std::make_unique<kernel::RendererSession>(host, name, bundle));
    } catch (const kernel::InputError& e) {
      reasons += std::string(reasons.empty() ? "" : "; ") + e.what();
    }
  }
  throw kernel::InputError("lwv-studio", "no renderer can run here" + (reasons.empty() ? std::string(" (none loaded)") : ": " + reasons));
}

}  // namespace

// The view starts as the command line's (kernel::SessionView's defaults, ../shared/CLI.md): pixel
// positions read off one carry to the other.
StudioDocument::StudioDocument(const kernel::PluginHost& host, QObject* parent) : QObject(parent), host_(host) {
  strokes_ = std::make_unique<StrokeQueue>(StrokeQueue::Handlers{
      [this](const kernel::ToolOperation& tool) { runStrokeBegin(tool); },
      [this](const StrokeQueue::Points& points) { runStrokeAdd(points); },
      [this] { runStrokeFinish(); },
      [this] { runStrokeCancel(); },
  });
}

StudioDocument::~StudioDocument() {  // the workers use the rest
  propertyWorker_.reset();
  strokes_.reset();
}

void StudioDocument::open(std::shared_ptr<const kernel::Bundle> bundle, const QString& bundlePath, const QString& renderer) {
  auto editing = std::make_unique<kernel::EditingSession>(host_, *bundle, startRenderer(host_, *bundle, renderer.toStdString()),
                                                          defaultTable(*bundle));
  if (strokeOpen_) cancelToolStroke();
  settle();
  {
    auto lock = lockEngineFirst();  // (signals are emitted after: their slots may wait for a frame)
    stroke_.reset();
    editing_ = std::move(editing);  // (before the bundle goes: the group it replaces reads the old one)
    bundle_ = std::move(bundle);
    fields_ = std::make_shared<FeatureFields>(bundle_);
    property_.reset();  // (after the renderer that read it)
  }
  propertyWanted_.clear();
  bundlePath_ = QFileInfo(bundlePath).absoluteFilePath();
  sessionPath_.clear();
  session_ = {};
  recordedView_.reset();
  setModified(false);
  emit opened();
  emit rendererChanged(rendererName());
  emit changed();
}

QString StudioDocument::rendererName() const {
  return editing_ ? QString::fromStdString(editing_->renderer().name()) : QString();
}

void StudioDocument::setRenderer(const QString& name) {
  if (!isOpen()) return;
  if (strokeOpen_) cancelToolStroke();  // a stroke holds the renderer it began with: it ends first
  settle();
  auto renderer = rememberingFullFrames(editing_->makeRenderer(name.toStdString()));  // the same regions, rows and styles, made outside the lock
  {
    auto lock = lockEngineFirst();
    stroke_.reset();
    editing_->useRenderer(std::move(renderer));
  }
  propertyWanted_.clear();
  followWidgets2D();  // (a property computed before is handed over at once)
  emit rendererChanged(rendererName());
  emit changed();
}

std::unique_ptr<kernel::RendererSession> StudioDocument::makeRenderer() const {
  // (GUI thread: only the GUI thread changes the splits, under the lock; reading them needs none.)
  auto renderer = std::make_unique<kernel::RendererSession>(host_, editing_->renderer().name(), *bundle_);
  renderer->setSplits(editing_->document().splits());  // the regions the main view shows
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

// (Engine lock held.)
void StudioDocument::syncViewOf(const kernel::SessionView& view, const lwv::RenderSettings& settings, double imageScale) {
  lwv::RenderSettings s = settings;
  s.imageScale = imageScale;
  editing_->renderer().setView(kernel::sessionCamera(view, bundle_->volume.dims, bundle_->volume.spacing), view.viewport(), s);
}

void StudioDocument::syncView(double imageScale) { syncViewOf(view_, settings_, imageScale); }

lwv::Image StudioDocument::render(double imageScale, lwv::RenderStats* stats) {
  if (!isOpen()) return {};
  FrameRequest request;
  request.view = view_;
  request.settings = settings_;
  request.settings.imageScale = imageScale;
  return renderFrame(request, nullptr, stats);
}

lwv::Image StudioDocument::renderFrame(const FrameRequest& request, const std::atomic<bool>* cancel, lwv::RenderStats* stats) {
  std::lock_guard lock(engine_);
  if (!editing_) return {};
  // (A stroke's own rays keep the sampling of the image it began on: the stroke worker sets its
  // view again before each batch, so the views may show coarse frames meanwhile.)
  syncViewOf(request.view, request.settings, request.settings.imageScale);
  kernel::RendererSession& renderer = editing_->renderer();
  renderer.setCancelFlag(cancel);
  lwv::Image image;
  try {
    image = renderer.render(stats);
  } catch (...) {
    renderer.setCancelFlag(nullptr);
    throw;
  }
  renderer.setCancelFlag(nullptr);
  if (image.width == 0) return image;  // cancelled
  const lwv::Camera camera = kernel::sessionCamera(request.view, bundle_->volume.dims, bundle_->volume.spacing);
  kernel::drawAnnotations(image, editing_->document().annotations(), camera, request.view.viewport(), bundle_->volume.spacing);
  return image;
}

std::vector<lwv::RayTrace> StudioDocument::trace(const std::vector<lwv::PixelPoint>& pixels) {
  settle();
  auto lock = lockEngineFirst();
  syncView(1.0);
  return editing_->renderer().trace(pixels);
}

std::vector<lwv::RayTrace> StudioDocument::traceView(const kernel::SessionView& view, const lwv::RenderSettings& settings,
                                                     const std::vector<lwv::PixelPoint>& pixels) {
  auto lock = lockEngineFirst();
  if (!editing_) return {};
  syncViewOf(view, settings, 1.0);
  return editing_->renderer().trace(pixels);
}

kernel::OperationReport StudioDocument::apply(const kernel::SessionOperation& operation) {
  if (!isOpen()) throw kernel::InputError("lwv-studio", "open a volume first");
  settle();
  if (strokeOpen_) throw kernel::InputError("lwv-studio", "a tool stroke is still in progress");
  auto lock = lockEngineFirst();  // a full frame in flight gives way (and is rendered again after)
  syncView(1.0);
  const kernel::OperationBefore before = kernel::captureBefore(editing_->document(), {});
  editing_->apply(operation, "the operation");
  record(operation);
  auto report = kernel::reportOperation(session_.operations.size() - 1, operation, before, editing_->document(), editing_->renderer(),
                                        host_, {});
  lock.unlock();  // the views render again on their workers
  followWidgets2D();
  emit changed();
  return report;
}

std::optional<kernel::PigtailRemoval> StudioDocument::pigtailTarget(const std::vector<lwv::PixelPoint>& points) {
  if (!isOpen()) return std::nullopt;
  settle();
  auto lock = lockEngineFirst();
  syncView(1.0);
  return kernel::pigtailRemoval(editing_->document(), editing_->renderer(), kernel::strokeThrough(points));
}

void StudioDocument::beginToolStroke(const kernel::ToolOperation& tool) {
  if (!isOpen()) throw kernel::InputError("lwv-studio", "open a volume first");
  if (strokeOpen_) {  // a stroke not yet ended (a press without its release): it goes first
    cancelToolStroke();
    settle();
  }
  strokeOpen_ = true;
  strokeView_ = view_, strokeSettings_ = settings_;  // read by the worker, after this
  strokes_->begin(tool);
}

void StudioDocument::addToolPoint(const lwv::PixelPoint& point) {
  if (strokeOpen_) strokes_->add(point);
}

void StudioDocument::finishToolStroke() {
  if (strokeOpen_) strokes_->finish();
}

void StudioDocument::cancelToolStroke() {
  if (strokeOpen_) strokes_->cancel();
}

void StudioDocument::settle() {
  strokes_->waitUntilIdle();
  takeStrokeOutcomes();
}

// The stroke worker's side. Each job holds the engine lock while it runs: render workers wait for
// it, and it for them. An error ends the stroke (ToolStroke restored the document); the jobs after
// it until the next begin find no stroke and do nothing.

void StudioDocument::addRenderWorker(RenderWorker* worker) {
  std::lock_guard lock(workersMutex_);
  workers_.push_back(worker);
}

void StudioDocument::removeRenderWorker(RenderWorker* worker) {
  std::lock_guard lock(workersMutex_);
  workers_.erase(std::remove(workers_.begin(), workers_.end(), worker), workers_.end());
}

std::unique_lock<std::mutex> StudioDocument::lockEngineFirst() {
  {
    std::lock_guard lock(workersMutex_);
    for (RenderWorker* w : workers_) w->preempt();
  }
  return std::unique_lock(engine_);
}

void StudioDocument::runStrokeBegin(const kernel::ToolOperation& tool) {
  auto lock = lockEngineFirst();
  stroke_.reset();
  strokeOperation_ = tool;
  strokePointsApplied_ = 0;
  try {
    syncViewOf(strokeView_, strokeSettings_, 1.0);  // strokes start on a full-quality frame
    stroke_ = editing_->beginStroke(kernel::strokeOptionsOf(tool));
  } catch (const std::exception& e) {
    stroke_.reset();
    post({StrokeOutcome::Kind::Failed, QString::fromStdString(e.what()), {}});
  }
}

void StudioDocument::runStrokeAdd(const StrokeQueue::Points& points) {
  auto lock = lockEngineFirst();  // the user waits for the stroke, not for a frame of before it
  if (!stroke_) return;
  try {
    syncViewOf(strokeView_, strokeSettings_, 1.0);  // a frame may have set another view meanwhile
    for (const auto& p : points) stroke_->add(p);
    strokePointsApplied_ += points.size();
  } catch (const std::exception& e) {
    stroke_.reset();  // the stroke cancelled itself: the document is as before it began
    post({StrokeOutcome::Kind::Failed, QString::fromStdString(e.what()), {}});
    return;
  }
  post({StrokeOutcome::Kind::Progress, {}, {}, strokePointsApplied_, overlayColours(editing_->document().table())});
}

void StudioDocument::runStrokeFinish() {
  auto lock = lockEngineFirst();
  if (!stroke_) return;
  kernel::ToolOperation op = strokeOperation_;
  op.points = stroke_->points();
  try {
    syncViewOf(strokeView_, strokeSettings_, 1.0);
    stroke_->finish();
  } catch (const std::exception& e) {
    stroke_.reset();
    post({StrokeOutcome::Kind::Failed, QString::fromStdString(e.what()), {}});
    return;
  }
  stroke_.reset();
  post({StrokeOutcome::Kind::Finished, {}, op});
}

void StudioDocument::runStrokeCancel() {
  std::lock_guard lock(engine_);
  if (!stroke_) return;
  stroke_.reset();  // ToolStroke's destructor restores the document exactly
  post({StrokeOutcome::Kind::Cancelled, {}, {}});
}

void StudioDocument::post(StrokeOutcome outcome) {
  {
    std::lock_guard lock(outcomesMutex_);
    outcomes_.push_back(std::move(outcome));
  }
  QMetaObject::invokeMethod(this, &StudioDocument::takeStrokeOutcomes, Qt::QueuedConnection);
}

// GUI thread: the worker's results, in order. Taken out first, so that a slot that reads the
// document (and settles again) finds nothing left to take twice.
void StudioDocument::takeStrokeOutcomes() {
  std::vector<StrokeOutcome> outcomes;
  {
    std::lock_guard lock(outcomesMutex_);
    outcomes.swap(outcomes_);
  }
  for (auto& outcome : outcomes) {
    switch (outcome.kind) {
      case StrokeOutcome::Kind::Progress:
        strokeOverlay_ = std::move(outcome.overlay);
        emit strokeProgressed(static_cast<int>(outcome.pointsApplied));
        break;
      case StrokeOutcome::Kind::Failed:
        strokeOpen_ = false;
        strokeOverlay_.clear();
        emit strokeFailed(outcome.message);
        emit changed();
        break;
      case StrokeOutcome::Kind::Cancelled:
        strokeOpen_ = false;
        strokeOverlay_.clear();
        emit changed();
        break;
      case StrokeOutcome::Kind::Finished:
        strokeOpen_ = false;
        strokeOverlay_.clear();
        if (!outcome.stroke.points.empty()) record(outcome.stroke);
        emit changed();
        break;
    }
  }
}

// The renderer draws the 2-D widgets over their own property, handed to it on a worker: the field
// is computed there the first time (SUSAN takes seconds on a CT), and the renderer takes the scene
// again with it under the engine lock, as a stroke's batch does (a CT's scene takes longer than
// the GUI thread may wait). Until then the image shows the widgets' absence, never a wait.
void StudioDocument::followWidgets2D() {
  const kernel::TransferFunction2DSpec& widgets = editing_->document().widgets2D();
  if (widgets.function.empty()) return;  // (a property set stays: nothing reads it without widgets)
  const std::string key = kernel::propertyKey(widgets);
  if (key == propertyWanted_) return;
  propertyWanted_ = key;
  propertyWorker_->post([this, fields = fields_, property = widgets.property, susan = widgets.susan, key] {
    QString error;
    try {
      attachProperty(fields, fields->get(property, susan), key);
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(this, [this, error] {
      if (!error.isEmpty()) emit widgetsUnavailable(error);
      emit changed();  // (the views render again, with the widgets)
    }, Qt::QueuedConnection);
  });
}

// (The property worker.) Nothing is done for another bundle, other widgets, or twice.
void StudioDocument::attachProperty(const std::shared_ptr<FeatureFields>& fields, std::shared_ptr<const kernel::FeatureField> field,
                                    const std::string& key) {
  auto lock = lockEngineFirst();
  const kernel::EditDocument& document = editing_->document();
  kernel::RendererSession& renderer = editing_->renderer();
  if (fields != fields_ || kernel::propertyKey(document.widgets2D()) != key || renderer.propertyKey() == key) return;
  const auto previous = std::exchange(property_, std::move(field));  // released once the renderer reads the new one
  try {
    renderer.setProperty(property_->values.data(), key);
  } catch (...) {
    property_ = previous;
    throw;
  }
  renderer.setTables(document.table());  // (a new scene needs its table)
  renderer.setLitSpheres(document.litSpheres().styles, document.litSpheres().light);
}

std::pair<std::shared_ptr<const kernel::FeatureField>, std::string> StudioDocument::widgetProperty() {
  std::lock_guard lock(engine_);
  if (!editing_ || editing_->renderer().propertyKey().empty()) return {};
  return {property_, editing_->renderer().propertyKey()};
}

std::string StudioDocument::widgetPropertyKey() {
  std::lock_guard lock(engine_);
  return editing_ ? editing_->renderer().propertyKey() : std::string();
}

void StudioDocument::record(const kernel::SessionOperation& operation) {
  if (!recordedView_ || *recordedView_ != view_) {
    session_.operations.push_back(kernel::ViewOperation{view_});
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
  settle();  // a stroke still on the worker is part of what is saved
  writeAtomically(path, sessionText());
  sessionPath_ = path;
  setModified(false);
  discardAutosave();
}

void StudioDocument::loadSession(const QString& path) {
  replaySession(kernel::readBoundedFile(path.toStdString()), path);  // a regular file of bounded size: a FIFO never hangs
  markSaved(path);
}

void StudioDocument::markSaved(const QString& path) {
  sessionPath_ = path;
  setModified(false);
}

void StudioDocument::replaySession(const std::string& text, const QString& what) {
  adoptReplay(replayJob(text, what)({}));
}

std::function<StudioDocument::Replay(const std::function<void(std::size_t, std::size_t)>&)> StudioDocument::replayJob(
    const std::string& text, const QString& what) const {
  if (!isOpen()) throw kernel::InputError(what.toStdString(), "open a volume before loading a session");
  // What the job needs, copied now: it runs while the user may move the camera or open another file.
  return [&host = host_, bundle = bundle_, rendererName = editing_->renderer().name(), view = view_, settings = settings_, text,
          what = what.toStdString()](const std::function<void(std::size_t, std::size_t)>& beforeOperation) {
    kernel::Session session = kernel::parseSession(text, what, host, view.viewport());
    // Replayed on a fresh document and renderer: the current ones stay untouched until it succeeds.
    Replay replay;
    replay.editing = std::make_unique<kernel::EditingSession>(host, *bundle, rendererName, defaultTable(*bundle));  // no splits yet
    replay.editing->renderer().setView(kernel::sessionCamera(view, bundle->volume.dims, bundle->volume.spacing), view.viewport(),
                                       settings);
    // Run as the file has it, so that errors number its operations as lwv apply does (from 0).
    replay.editing->run(session, what, nullptr, beforeOperation);
    if (session.operations.empty() || !std::holds_alternative<kernel::ViewOperation>(session.operations.front()))
      session.operations.insert(session.operations.begin(), kernel::ViewOperation{view});  // the view it replayed in, so that the saved session says so
    replay.session = std::move(session);
    return replay;
  };
}

void StudioDocument::adoptReplay(Replay replay) {
  if (strokeOpen_) cancelToolStroke();
  settle();
  {
    auto lock = lockEngineFirst();
    stroke_.reset();
    editing_ = std::move(replay.editing);
    editing_->renderer().rememberFullFrames(true);  // (the replay's renderer was made off the GUI thread, plainly)
  }
  propertyWanted_.clear();
  followWidgets2D();
  session_ = std::move(replay.session);
  for (const auto& op : session_.operations)
    if (const auto* v = std::get_if<kernel::ViewOperation>(&op)) recordedView_ = v->view;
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
