// The studio's main window: the render view in the middle; docks for the tool palette, the branch
// list, the selected branch's transfer function and the annotations; File / Edit / View menus; a
// toolbar with the modes and the triggering tools (group, ungroup, lock, unlock); a status bar with
// the renderer, ms per frame and samples; View ▸ Panels brings closed docks back and Help ▸
// Keyboard shortcuts lists every shortcut. Unsaved work is never lost silently: closing asks, and
// every operation is autosaved so a crash can be recovered on the next open.
#pragma once

#include <QList>
#include <QMainWindow>
#include <QPair>

#include <array>
#include <optional>

#include "model/crosshair_picker.hpp"
#include "model/slice_state.hpp"
#include "model/studio_document.hpp"
#include "render/view_presets.hpp"
#include "model/replay_task.hpp"
#include "model/volume_loader.hpp"
#include "ui/render_view.hpp"

class QActionGroup;
class QDockWidget;
class QLabel;
class QProgressDialog;
class QSplitter;

namespace lwv::studio {

class BranchPanel;
class TransferFunctionEditor;
class Histogram2DPanel;
class StylePanel;
class GhostWindow;
class ToolPalette;
class SliceView;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(const kernel::PluginHost& host, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Opens a bundle or a volume: a file, or a folder of DICOM files. Raw files ask for their grid
  /// and a folder of several series for the series unless `options` gives them (dims and type,
  /// series). Loading runs in the background; waitForLoad blocks until it ends.
  void openFile(const QString& path, std::optional<kernel::VolumeReadOptions> options = std::nullopt);
  /// True when a file is open at the end (false: failed or cancelled, see lastError()).
  bool waitForLoad();
  QString lastError() const { return lastError_; }
  /// Autosaved work found on opening is offered back unless this is off (scripts, tests).
  void setOfferRecovery(bool offer) { offerRecovery_ = offer; }
  /// The renderer a newly opened file starts with (empty: CUDA if it runs here, else CPU).
  void setPreferredRenderer(const QString& name) { preferredRenderer_ = name; }

  /// The spacing every volume opened from now on takes instead of its own (lwv-studio --spacing);
  /// a raw file's dialog starts at it (what the user types there wins). A bundle (.lwv) keeps the
  /// spacing it was made with.
  void setSpacingOverride(std::optional<std::array<double, 3>> spacing) { spacingOverride_ = spacing; }
  /// Help ▸ Keyboard shortcuts: every menu and toolbar action that has one, and the view's keys.
  QList<QPair<QString, QString>> keyboardShortcuts() const;

  /// Switches the view's mode and the toolbar with it.
  void setMode(EditMode mode);

  StudioDocument& document() { return document_; }
  RenderView* renderView() const { return view_; }
  ToolPalette* palette() const { return palette_; }
  BranchPanel* branchPanel() const { return branches_; }
  TransferFunctionEditor* transferFunctionEditor() const { return tfEditor_; }
  Histogram2DPanel* histogram2dPanel() const { return histogram2d_; }
  StylePanel* stylePanel() const { return stylePanel_; }
  GhostWindow* ghostWindow() const { return ghost_; }
  /// Replays the session file on a worker with a progress dialog and Cancel (File ▸ Load session
  /// after its file dialog); the window stays live, and the document changes only when the whole
  /// session replayed. Returns at once.
  void loadSession(const QString& path);
  /// Replays autosaved work the same way (the answer Yes to the recovery question).
  void recover(const std::string& text);
  ReplayTask& replayTask() { return replay_; }
  /// View ▸ View from: anterior, posterior, left, right, superior, inferior (kernel::ViewPreset order).
  const QList<QAction*>& presetActions() const { return presets_; }

  /// View ▸ Slice views (F6): the four-up layout — axial top left, the 3-D view top right, sagittal
  /// bottom left, coronal bottom right (Slicer's) — or the 3-D view alone.
  void setSliceViewsShown(bool shown);
  bool sliceViewsShown() const { return slicesShown_; }
  SliceView* sliceView(SliceAxis axis) const { return slices_[static_cast<std::size_t>(axis)]; }
  SliceState& sliceState() { return sliceState_; }
  CrosshairPicker& crosshairPicker() { return picker_; }

 protected:
  void closeEvent(QCloseEvent* event) override;
  /// A file or a folder dropped on the window opens as File ▸ Open would open it.
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildMenus();
  void buildDocks();
  void command(const kernel::SessionOperation& operation);
  void chooseFileToOpen();
  void chooseFolderToOpen();
  /// Sets `options.series` for the DICOM folder `path`, asking when it holds several series.
  /// False when cancelled, or when the folder holds no DICOM image (said as a failed open is).
  bool chooseSeries(const QString& path, kernel::VolumeReadOptions& options);
  void failOpening(const QString& message);
  void showPreset(kernel::ViewPreset preset);
  void loadSessionFile();
  bool saveSession(bool askForPath);
  bool maybeSave();
  void exportPng();
  void offerRecovery();
  /// Runs `job` on the replay task with a progress dialog; `done` runs once the replay became the
  /// document. `what` names it in messages.
  void startReplay(ReplayTask::Job job, const QString& what, std::function<void()> done);
  void updateActions();
  void showMessage(const QString& text);
  void closeProgress();
  /// Closes a progress dialog and gives the window back the activation it took.
  void dismissProgress(QProgressDialog*& progress);
  void fillRendererMenu();
  void showShortcuts();

  StudioDocument document_;
  SliceState sliceState_;
  CrosshairPicker picker_{document_};  // (after the document: its worker stops first)
  VolumeLoader loader_;
  ReplayTask replay_;
  QProgressDialog* replayProgress_ = nullptr;
  RenderView* view_;
  std::array<SliceView*, 3> slices_{};  // axial, coronal, sagittal (SliceAxis order)
  QSplitter* bottomRow_ = nullptr;
  QAction* slicesAction_ = nullptr;
  bool slicesShown_ = false;
  void buildSliceViews();
  void followCrosshair();
  ToolPalette* palette_ = nullptr;
  BranchPanel* branches_ = nullptr;
  TransferFunctionEditor* tfEditor_ = nullptr;
  Histogram2DPanel* histogram2d_ = nullptr;
  StylePanel* stylePanel_ = nullptr;
  GhostWindow* ghost_ = nullptr;
  QProgressDialog* progress_ = nullptr;
  QMenu* rendererMenu_ = nullptr;
  QActionGroup* modes_ = nullptr;
  QAction *undo_ = nullptr, *redo_ = nullptr, *save_ = nullptr;
  QList<QAction*> needsVolume_, presets_;
  QLabel *rendererLabel_, *frameLabel_, *gestureLabel_;
  QString lastError_, preferredRenderer_, openingPath_;
  bool loading_ = false, offerRecovery_ = true;
  std::optional<std::array<double, 3>> spacingOverride_;
  QList<QDockWidget*> docks_;
};

}  // namespace lwv::studio
