// The render view: shows the document's image, turns the mouse into camera moves (right-drag
// rotate, middle-drag or Shift+drag pan, wheel zoom; left-drag too in Navigate mode) and, in the
// editing modes, into tool strokes (Paint: fed point by point while dragging), sketches (Sketch:
// recognised when the stroke ends; an arrow drawn with nothing selected waits for two more strokes,
// source then destination, for a style transfer) and annotations. Coarse while the camera moves,
// refined when still; the selection is outlined with marching ants.
//
// Nothing slow runs on the GUI thread while the hand moves: frames are rendered by the view's
// RenderWorker (the newest request wins), a paint stroke's points go to the document's stroke
// queue, and every move is recorded, with its timestamp, the moment it arrives (handPath()): the
// brush and the stroke's trace follow the hand whatever the renderer is doing.
#pragma once

#include <QImage>
#include <QTimer>
#include <QWidget>

#include <atomic>
#include <functional>
#include <memory>
#include <set>
#include <optional>
#include <vector>

#include "model/hand_path.hpp"
#include "model/latest_job_worker.hpp"
#include "model/render_worker.hpp"
#include "model/studio_document.hpp"

class QPainter;

namespace lwv::studio {

enum class EditMode { Navigate, Paint, Sketch, Annotate, Split };

/// The mode lwv-studio --mode names: navigate, paint, sketch, annotate or split; none for another word.
std::optional<EditMode> editModeNamed(const QString& name);

class RenderView : public QWidget {
  Q_OBJECT

 public:
  explicit RenderView(StudioDocument& document, QWidget* parent = nullptr);

  void setMode(EditMode mode);
  EditMode mode() const { return mode_; }
  /// The tool operation a paint stroke starts (tool, parameters, scope, brush), from the palette.
  void setToolOperation(std::function<kernel::ToolOperation()> provider) { toolOperation_ = std::move(provider); }
  /// The colour of colored lines (sketch mode), components in [0,1].
  void setSketchColor(const std::array<float, 3>& color) { sketchColor_ = color; }
  /// Asks for an annotation's text (default: a dialog); an empty answer cancels.
  void setTextProvider(std::function<QString()> provider) { textProvider_ = std::move(provider); }
  /// Asks whether to go on with a large removal, the branch to remove outlined meanwhile
  /// (default: a dialog); false cancels it.
  void setConfirmation(std::function<bool(const QString&)> confirm) { confirm_ = std::move(confirm); }

  /// Renders now at full quality and updates the outline, waiting for the frame (screenshots,
  /// tests, a preset's first view); the view itself refines on its worker (refineSoon).
  void refine();
  /// Waits for the outline being traced, and shows it (tests, refine()).
  void waitForOutline();
  /// The selection's outline on screen (cell edges in view pixels).
  const std::vector<QLineF>& outline() const { return outline_; }
  /// The moves of the last paint or sketch stroke, as they arrived (positions and timestamps).
  const HandPath& handPath() const { return hand_; }
  /// Where the brush is drawn: the last position the mouse was seen at.
  QPointF brushCentre() const { return cursor_; }
  /// Stops the render and outline workers (the window closes): the frame in flight is cancelled,
  /// none follows.
  void stopRendering();
  RenderWorker& renderWorker() { return *worker_; }
  /// The id of the frame on screen (RenderWorker::request's).
  quint64 shownFrameId() const { return shownId_; }
  /// The last image shown, composited over the view's background.
  QImage frame();
  /// The keys the view itself answers (not menu shortcuts): for Help ▸ Keyboard shortcuts.
  static std::vector<std::pair<QString, QString>> viewKeys();
  /// Cancels a pending style transfer or a stroke in progress.
  void cancelPending();
  bool styleTransferPending() const { return pendingTransfer_ != 0; }
  /// The slice views' crosshair (a voxel), drawn as a small cross where it lies in the view; none
  /// while the slice views are hidden.
  void setCrosshairMarker(std::optional<std::array<int, 3>> voxel);

 signals:
  void frameRendered(double milliseconds, quint64 samples, double imageScale);
  /// The name of what a sketch was recognised as ("pigtail", "colored line", ...).
  void gestureRecognized(const QString& name);
  /// Hints and refusals for the status bar.
  void message(const QString& text);
  /// A left click in Navigate mode (pressed and released without dragging): the slice views'
  /// crosshair goes to the point it hit.
  void clicked(const QPointF& position);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void drawOrientationMarker(QPainter& painter) const;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  enum class Drag { None, Rotate, Pan, Paint, Sketch };
  /// Asks the worker for a frame of the current view; returns its id (0: none, nothing open).
  quint64 requestRender(double imageScale, bool interactive);
  /// After a discrete change (an edit, a key, a stroke's batch): a coarse first frame, then the full one.
  quint64 requestProgressive();
  /// The coarse image scale whose frame takes about `targetMs`, from the last full frame's time.
  double coarseScaleFor(double targetMs) const;
  void refineSoon();
  void showFrame(quint64 id, const QImage& image, double milliseconds, quint64 samples, double imageScale);
  void updateOutline();
  void setOutline(std::vector<QLineF> lines);
  void interacted();
  void finishSketch();
  void finishAnnotation();
  void finishSplit();
  void applyOrReport(const kernel::SessionOperation& operation);
  bool confirmPigtail(const std::vector<lwv::PixelPoint>& points);
  void rotate(double degreesAzimuth, double degreesElevation);
  void pan(double dx, double dy);
  void zoomBy(double factor);
  bool inside(const QPointF& p) const;
  std::vector<lwv::PixelPoint> strokePoints() const;

  StudioDocument& document_;
  EditMode mode_ = EditMode::Navigate;  // a stray click must not edit: painting is chosen
  std::function<kernel::ToolOperation()> toolOperation_;
  std::function<QString()> textProvider_;
  std::function<bool(const QString&)> confirm_;
  std::array<float, 3> sketchColor_{1.f, 0.3f, 0.1f};

  QImage image_;  // straight RGBA, the renderer's image
  double pendingScale_ = 1.0;
  double lastFullMs_ = 0.0;
  bool fullFrameValid_ = false;  // the image is a full-quality frame of the current view and tables
  std::unique_ptr<RenderWorker> worker_;
  quint64 shownId_ = 0;       // the newest frame shown: older ones arriving later are dropped
  quint64 refineId_ = 0;      // the full frame refineSoon asked for: its arrival brings the outline
  quint64 lastRequestId_ = 0; // the newest request: only its full frame is the current view
  double shownScale_ = 1.0;   // of the frame on screen: below 1, the view says it is refining
  bool stopped_ = false;
  HandPath hand_;
  QTimer refineTimer_, antsTimer_, labelTimer_;

  Drag drag_ = Drag::None;
  QPointF last_, cursor_, pressed_;
  bool dragged_ = false;  // the left button moved the camera since the press: no click
  std::optional<std::array<int, 3>> crosshair_;
  std::vector<QPointF> stroke_;
  QString label_;
  int antsOffset_ = 0;
  std::vector<QLineF> outline_;

  // An arrow with nothing selected: 1 = waiting for the source stroke, 2 = for the destination.
  int pendingTransfer_ = 0;
  std::vector<lwv::PixelPoint> arrow_, source_;
  std::atomic<quint64> outlineGeneration_{0};  // the outline request whose result is wanted (read by the worker)
  std::unique_ptr<LatestJobWorker> outlineWorker_ = std::make_unique<LatestJobWorker>();  // last: stops first
};

}  // namespace lwv::studio
