// What the studio edits: one bundle, its local transfer functions with exact undo, the camera, and
// the session that records every operation (with a view entry whenever the camera moved between
// two), so that saving writes a session `lwv apply` replays to the same tables. Every operation
// goes through the kernel's editing group (kernel::EditingSession: apply, beginStroke), the same
// path as `lwv apply`.
//
// Threads: the public functions are for the GUI thread; renderFrame is for render workers, and a
// paint stroke runs on the stroke queue's worker. The edit state and the renderer are changed only
// under the engine lock; the GUI thread reads them (edits(), branches()) once the stroke queue
// has run everything handed to it (settle(), which edits() does first), render workers under the
// lock. So a panel never reads a table a stroke is writing.
#pragma once

#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include <lwv/image.hpp>
#include <lwv/renderer.hpp>

#include "bundle/bundle.hpp"
#include "editing/edit_document.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "session/editing_session.hpp"
#include "session/operation_report.hpp"
#include "session/session.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "model/feature_fields.hpp"
#include "model/latest_job_worker.hpp"
#include "model/render_worker.hpp"
#include "model/slice_geometry.hpp"
#include "model/stroke_queue.hpp"

namespace lwv::studio {

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  explicit StudioDocument(const kernel::PluginHost& host, QObject* parent = nullptr);
  ~StudioDocument() override;

  const kernel::PluginHost& host() const { return host_; }
  bool isOpen() const { return bundle_ != nullptr; }
  /// Starts a fresh document on `bundle` (the default transfer function, an empty session) with
  /// the named renderer, or the first available of cuda, cpu when empty. Throws InputError and
  /// keeps the current document when the renderer cannot start.
  void open(std::shared_ptr<const kernel::Bundle> bundle, const QString& bundlePath, const QString& renderer = {});
  const kernel::Bundle& bundle() const { return *bundle_; }
  /// The bundle, shared with a worker that reads it while another may be opened (histograms).
  std::shared_ptr<const kernel::Bundle> sharedBundle() const { return bundle_; }
  QString bundlePath() const { return bundlePath_; }
  /// The bundle's 2-D transfer-function properties (SUSAN, gradient), computed on demand by workers.
  std::shared_ptr<FeatureFields> featureFields() const { return fields_; }
  /// The edit state, once a paint stroke handed to the worker has been applied (settle()).
  const kernel::EditDocument& edits() {
    settle();
    return editing_->document();
  }
  /// The branches shown: the bundle's with the document's splits (the branch list, the TF plot).
  const lwv::BranchList& branches() const { return editing_->renderer().branches(); }
  /// The labels drawn: the bundle's with the document's splits (the slice views' overlay). Splits
  /// change only on the GUI thread, so the GUI thread reads them without the lock.
  lwv::LabelView labels() const { return editing_->renderer().labels(); }

  QString rendererName() const;
  /// Switches renderer; throws InputError (naming the renderer and why) and keeps the old one.
  void setRenderer(const QString& name);
  /// A further renderer on the same bundle (for a ghost-view window); throws InputError.
  std::unique_ptr<kernel::RendererSession> makeRenderer() const;

  const kernel::SessionView& view() const { return view_; }
  void setView(const kernel::SessionView& view);
  lwv::Camera camera() const;
  lwv::RenderSettings settings() const { return settings_; }
  void setSettings(const lwv::RenderSettings& settings);

  /// Renders the current view at `imageScale` of its size (coarse while the user drags the
  /// camera); annotations drawn. The image keeps the renderer's premultiplied RGBA. Waits for the
  /// engine (a frame in flight): for exports; views render through renderFrame on their worker.
  lwv::Image render(double imageScale = 1.0, lwv::RenderStats* stats = nullptr);
  /// A render worker's frame (any thread): the request's view and settings, under the engine
  /// lock, stopping early (an empty image) once `cancel` is raised. Throws InputError.
  lwv::Image renderFrame(const FrameRequest& request, const std::atomic<bool>* cancel, lwv::RenderStats* stats);
  /// The rays under pixels of the current view, at full quality.
  std::vector<lwv::RayTrace> trace(const std::vector<lwv::PixelPoint>& pixels);
  /// The rays under pixels of `view` at full quality, from any thread (a click's hit point, traced
  /// off the GUI thread): a full frame in flight gives way and is rendered again after.
  std::vector<lwv::RayTrace> traceView(const kernel::SessionView& view, const lwv::RenderSettings& settings,
                                       const std::vector<lwv::PixelPoint>& pixels);

  /// Applies one operation as one undo step and records it; returns what it changed (the
  /// report of `lwv apply --report`, without the changed pixels: no image is rendered for it).
  /// Throws InputError with nothing changed.
  kernel::OperationReport apply(const kernel::SessionOperation& operation);
  /// The key (kernel::propertyKey) of the property the renderer draws the 2-D widgets over; empty
  /// until a worker has computed the one the widgets need (they are drawn from then on).
  std::string widgetPropertyKey();
  /// The field the renderer reads the 2-D widgets over and its key (null until computed): for
  /// further renderers of the document (the ghost view), which keep the field while they use it.
  std::pair<std::shared_ptr<const kernel::FeatureField>, std::string> widgetProperty();
  /// What a pigtail of these points would remove, before it acts (sketch_operations.hpp).
  std::optional<kernel::PigtailRemoval> pigtailTarget(const std::vector<lwv::PixelPoint>& points);

  /// Interactive painting: a tool stroke fed point by point while the user drags. Each call
  /// returns at once: the stroke runs on the stroke queue's worker, the points that came while
  /// it was busy in one batch (strokeProgressed after each). An error ends the stroke with the
  /// document as before it (strokeFailed); finishing records it (changed).
  void beginToolStroke(const kernel::ToolOperation& tool);
  void addToolPoint(const lwv::PixelPoint& point);
  void finishToolStroke();
  void cancelToolStroke();
  bool toolStrokeInProgress() const { return strokeOpen_; }
  /// The overlay colours of the tables after the running stroke's last batch (empty when none has
  /// come): the slice views follow a stroke while it runs, without reading the tables (which would
  /// wait for the stroke).
  const std::vector<OverlayColour>& strokeOverlayColours() const { return strokeOverlay_; }
  /// Waits for the stroke worker to run what it was handed and takes its results (records a
  /// finished stroke, reports a failed one). Every reader and writer of the edit state calls it.
  void settle();
  /// Render workers rendering from this document: their full frames give way to a stroke's batch
  /// (RenderWorker::preempt). Registered by the views (GUI thread), until they stop.
  void addRenderWorker(RenderWorker* worker);
  void removeRenderWorker(RenderWorker* worker);
  /// How many batches the stroke worker took the points of the strokes in (tests).
  std::size_t strokeBatches() { return strokes_->batches(); }

  /// The session so far: {"version":1,"bundle":PATH,"operations":[...]}.
  std::string sessionText() const;
  /// Writes the session atomically (temp + rename); clears the modified flag and the autosave.
  void saveSession(const QString& path);
  /// Replays a session onto a fresh document of the open bundle; on any error, throws InputError
  /// and nothing changes.
  void loadSession(const QString& path);
  /// Replays a session text (the same as loadSession; for recovery).
  void replaySession(const std::string& text, const QString& what);

  /// A session replayed on a fresh document and renderer, not yet shown (prepareReplay).
  struct Replay {
    std::unique_ptr<kernel::EditingSession> editing;
    kernel::Session session;
  };
  /// Replays `text` on a fresh document: the slow part of loadSession and replaySession, safe to
  /// run on a worker thread (it reads only the bundle, the plugins and the view given), the open
  /// document untouched. `beforeOperation(i, count)` is called before each operation and may throw
  /// to stop. Throws InputError naming `what`.
  std::function<Replay(const std::function<void(std::size_t, std::size_t)>& beforeOperation)> replayJob(
      const std::string& text, const QString& what) const;
  /// Shows a replay made by replayJob (GUI thread): it becomes the document, unsaved.
  void adoptReplay(Replay replay);
  bool isModified() const { return modified_; }
  /// The document is the session file `path` (just loaded): saved, Save writes there.
  void markSaved(const QString& path);
  QString sessionPath() const { return sessionPath_; }

  /// Where the session is written after every operation, so a crash loses nothing:
  /// $LWV_STUDIO_AUTOSAVE_DIR, else the app's data folder, one file per bundle.
  QString autosavePath() const;
  void discardAutosave();

 signals:
  void opened();
  /// The tables, sets or annotations changed (re-render, refresh the panels).
  void changed();
  void viewChanged();
  void modifiedChanged(bool modified);
  void rendererChanged(const QString& name);
  /// A batch of a paint stroke's points was applied, `pointsApplied` of the stroke so far (the
  /// views render again; panels wait for changed).
  void strokeProgressed(int pointsApplied);
  /// The stroke stopped with this error; the document is as before it began.
  void strokeFailed(const QString& message);
  /// The 2-D widgets cannot be drawn (their property failed, or the renderer has no 2-D transfer
  /// functions): they stay in the document and the session, and the image shows none of them.
  void widgetsUnavailable(const QString& message);

 private:
  void syncView(double imageScale);
  void record(const kernel::SessionOperation& operation);
  void autosave();
  void setModified(bool modified);
  void syncViewOf(const kernel::SessionView& view, const lwv::RenderSettings& settings, double imageScale);
  // The stroke worker's side (engine lock held inside) and what it hands back to the GUI thread.
  void runStrokeBegin(const kernel::ToolOperation& tool);
  void runStrokeAdd(const StrokeQueue::Points& points);
  void runStrokeFinish();
  void runStrokeCancel();
  struct StrokeOutcome {
    enum class Kind { Progress, Failed, Finished, Cancelled } kind;
    QString message;                   // Failed
    kernel::ToolOperation stroke;        // Finished: what the session records
    std::size_t pointsApplied = 0;        // Progress
    std::vector<OverlayColour> overlay{};  // Progress: the tables' overlay colours after the batch
  };
  void post(StrokeOutcome outcome);
  void followWidgets2D();
  void attachProperty(const std::shared_ptr<FeatureFields>& fields, std::shared_ptr<const kernel::FeatureField> field,
                      const std::string& key);
  void takeStrokeOutcomes();

  const kernel::PluginHost& host_;
  std::shared_ptr<const kernel::Bundle> bundle_;
  std::shared_ptr<FeatureFields> fields_;
  std::shared_ptr<const kernel::FeatureField> property_;  // what the renderer reads the 2-D widgets over (engine lock)
  std::string propertyWanted_;  // GUI side: the key asked of the property worker last
  QString bundlePath_, sessionPath_;
  std::unique_ptr<kernel::EditingSession> editing_;  // the edit state and the renderer (engine lock); null until open
  std::unique_ptr<kernel::ToolStroke> stroke_;        // the stroke worker's, under the engine lock
  kernel::ToolOperation strokeOperation_;
  kernel::SessionView strokeView_;  // the view a stroke began in: its rays keep that sampling
  lwv::RenderSettings strokeSettings_;
  bool strokeOpen_ = false;         // GUI side: begun, its outcome not taken yet
  std::vector<OverlayColour> strokeOverlay_;  // GUI side: the last Progress's
  std::size_t strokePointsApplied_ = 0;  // the stroke worker's count
  kernel::SessionView view_;
  lwv::RenderSettings settings_;
  kernel::Session session_;
  std::optional<kernel::SessionView> recordedView_;
  bool modified_ = false;
  std::mutex engine_;  // editing_ (the document, the renderer and its view) and stroke_
  std::mutex outcomesMutex_;
  std::mutex workersMutex_;
  std::vector<RenderWorker*> workers_;
  /// The engine lock, a full frame in flight cancelled first (and rendered again after).
  std::unique_lock<std::mutex> lockEngineFirst();
  std::vector<StrokeOutcome> outcomes_;
  std::unique_ptr<StrokeQueue> strokes_;  // last: its worker stops before the rest goes
  std::unique_ptr<LatestJobWorker> propertyWorker_ = std::make_unique<LatestJobWorker>();  // (likewise)
};

}  // namespace lwv::studio
