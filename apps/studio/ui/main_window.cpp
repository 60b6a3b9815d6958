#include "ui/main_window.hpp"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QScrollArea>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSet>
#include <QSplitter>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolBar>
#include <QVBoxLayout>

#include <functional>

#include "core/common/input_error.hpp"
#include "core/image/png_writer.hpp"
#include "core/io/bounded_read.hpp"
#include "core/io/dicom/dicom_series.hpp"
#include "model/view_navigation.hpp"
#include "ui/annotation_panel.hpp"
#include "ui/branch_panel.hpp"
#include "ui/gallery_dialog.hpp"
#include "ui/histogram2d_panel.hpp"
#include "ui/style_panel.hpp"
#include "ui/ghost_window.hpp"
#include "ui/raw_volume_dialog.hpp"
#include "ui/series_dialog.hpp"
#include "ui/slice_view.hpp"
#include "ui/tf_editor.hpp"
#include "ui/tool_palette.hpp"

namespace lwv::studio {

MainWindow::MainWindow(const kernel::PluginHost& host, QWidget* parent) : QMainWindow(parent), document_(host) {
  setWindowTitle("lwv-studio[*]");
  view_ = new RenderView(document_, this);
  view_->setObjectName("render-view");
  buildSliceViews();
  setAcceptDrops(true);
  buildDocks();
  buildMenus();
  rendererLabel_ = new QLabel(this);
  frameLabel_ = new QLabel(this);
  gestureLabel_ = new QLabel(this);
  statusBar()->addPermanentWidget(gestureLabel_);
  statusBar()->addPermanentWidget(rendererLabel_);
  statusBar()->addPermanentWidget(frameLabel_);
  resize(1280, 800);

  view_->setToolOperation([this] { return palette_->currentOperation(); });
  for (SliceView* slice : slices_) {
    slice->setToolOperation([this] { return palette_->currentOperation(); });
    connect(slice, &SliceView::message, this, &MainWindow::showMessage);
  }
  view_->setSketchColor(palette_->sketchColor());
  connect(palette_, &ToolPalette::sketchColorChanged, view_, &RenderView::setSketchColor);
  connect(view_, &RenderView::message, this, &MainWindow::showMessage);
  connect(branches_, &BranchPanel::message, this, &MainWindow::showMessage);
  connect(view_, &RenderView::gestureRecognized, this, [this](const QString& g) { gestureLabel_->setText(tr("Gesture: %1").arg(g)); });
  connect(view_, &RenderView::frameRendered, this, [this](double ms, quint64 samples, double scale) {
    frameLabel_->setText(tr("%1 ms/frame · %2 M samples%3")
                             .arg(ms, 0, 'f', 1)
                             .arg(static_cast<double>(samples) / 1e6, 0, 'f', 2)
                             .arg(scale < 1 ? tr(" · coarse %1×").arg(scale, 0, 'f', 2) : QString()));
  });
  connect(&document_, &StudioDocument::rendererChanged, this, [this](const QString& name) {
    rendererLabel_->setText(tr("Renderer: %1").arg(name));
    fillRendererMenu();
  });
  connect(&document_, &StudioDocument::modifiedChanged, this, &QWidget::setWindowModified);
  connect(&document_, &StudioDocument::changed, this, [this] {
    updateActions();
    if (document_.isOpen() && !document_.edits().sets().ghostView.empty() && (!ghost_ || ghost_->isHidden())) {
      if (!ghost_) ghost_ = new GhostWindow(document_, this);
      ghost_->show();
      ghost_->refresh();
    }
  });

  connect(&loader_, &VolumeLoader::progress, this, [this](const QString& stage, double fraction) {
    if (!progress_) return;
    progress_->setLabelText(tr("Preprocessing %1: %2").arg(QFileInfo(openingPath_).fileName(), stage));
    progress_->setValue(static_cast<int>(100 * fraction));
  });
  connect(&loader_, &VolumeLoader::loaded, this,
          [this](std::shared_ptr<const kernel::Bundle> bundle, const QString& bundlePath, bool fromCache) {
            loading_ = false;
            closeProgress();
            try {
              document_.open(std::move(bundle), bundlePath, preferredRenderer_);
            } catch (const kernel::InputError& e) {  // e.g. the renderer's memory guard (issue 28): a dialog, as the loader's
              updateActions();
              failOpening(QString::fromStdString(e.what()));
              return;
            }
            setWindowTitle(tr("lwv-studio — %1[*]").arg(QFileInfo(openingPath_).fileName()));
            showMessage(fromCache ? tr("Opened %1 (preprocessed earlier: %2)").arg(openingPath_, bundlePath)
                                  : tr("Opened %1").arg(openingPath_));
            updateActions();
            if (offerRecovery_) offerRecovery();
          });
  // A failed or cancelled open leaves the document that was open fully usable: the actions the
  // load disabled come back (they stayed off, and Save, Export and most of Edit with them).
  connect(&loader_, &VolumeLoader::failed, this, [this](const QString& message) {
    loading_ = false;
    closeProgress();
    updateActions();
    failOpening(message);
  });
  connect(&loader_, &VolumeLoader::cancelled, this, [this] {
    loading_ = false;
    closeProgress();
    updateActions();
    lastError_ = tr("cancelled");
    showMessage(tr("Opening %1 cancelled").arg(openingPath_));
  });
  updateActions();
}

// The view's worker renders from the document, a member destroyed before the child widgets.
MainWindow::~MainWindow() { view_->stopRendering(); }

// The central widget: two rows of two (axial | 3-D over sagittal | coronal), the slices hidden
// until View ▸ Slice views: then the 3-D view has the whole centre, as before.
void MainWindow::buildSliceViews() {
  auto* rows = new QSplitter(Qt::Vertical, this);
  rows->setObjectName("slice-layout");
  auto* top = new QSplitter(Qt::Horizontal, rows);
  bottomRow_ = new QSplitter(Qt::Horizontal, rows);
  for (SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal})
    slices_[static_cast<std::size_t>(axis)] = new SliceView(document_, sliceState_, axis, this);
  top->addWidget(sliceView(SliceAxis::Axial));
  top->addWidget(view_);
  bottomRow_->addWidget(sliceView(SliceAxis::Sagittal));
  bottomRow_->addWidget(sliceView(SliceAxis::Coronal));
  rows->addWidget(top);
  rows->addWidget(bottomRow_);
  for (QSplitter* s : {top, bottomRow_, rows}) s->setChildrenCollapsible(false);
  sliceView(SliceAxis::Axial)->hide();
  bottomRow_->hide();
  setCentralWidget(rows);

  connect(&document_, &StudioDocument::opened, this, [this] {
    const auto& v = document_.bundle().volume;
    sliceState_.reset(v.dims, v.minValue, v.maxValue);
  });
  connect(&sliceState_, &SliceState::crosshairChanged, this, &MainWindow::followCrosshair);
  connect(view_, &RenderView::clicked, this, [this](const QPointF& p) {
    if (slicesShown_) picker_.pick(p.x(), p.y());
  });
  connect(&picker_, &CrosshairPicker::picked, this, [this](const std::array<int, 3>& voxel) { sliceState_.setCrosshair(voxel); });
  connect(&picker_, &CrosshairPicker::missed, this, [this](const QString& why) {
    showMessage(why.isEmpty() ? tr("Nothing visible under the click: the crosshair stays") : why);
  });
}

void MainWindow::followCrosshair() {
  view_->setCrosshairMarker(slicesShown_ && document_.isOpen() ? std::optional(sliceState_.crosshair()) : std::nullopt);
}

void MainWindow::setSliceViewsShown(bool shown) {
  slicesShown_ = shown;
  sliceView(SliceAxis::Axial)->setVisible(shown);
  bottomRow_->setVisible(shown);
  if (slicesAction_) slicesAction_->setChecked(shown);
  if (shown) {  // the four views the same size
    auto* rows = static_cast<QSplitter*>(centralWidget());
    rows->setSizes({rows->height() / 2, rows->height() / 2});
    for (QSplitter* row : {static_cast<QSplitter*>(view_->parentWidget()), bottomRow_}) row->setSizes({row->width() / 2, row->width() / 2});
  }
  followCrosshair();
}

void MainWindow::buildDocks() {
  auto dock = [this](const QString& title, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(title);
    d->setWidget(w);
    addDockWidget(area, d);
    docks_ << d;
    return d;
  };
  palette_ = new ToolPalette(document_.host(), this);
  dock(tr("Tools"), palette_, Qt::LeftDockWidgetArea);
  branches_ = new BranchPanel(document_, this);
  dock(tr("Branches"), branches_, Qt::RightDockWidgetArea);
  tfEditor_ = new TransferFunctionEditor(document_, this);
  QDockWidget* tf = dock(tr("Transfer function"), tfEditor_, Qt::RightDockWidgetArea);
  histogram2d_ = new Histogram2DPanel(document_, this);
  // A tab beside the 1-D panel: its histogram is counted only once it is shown (SUSAN takes seconds on a CT).
  tabifyDockWidget(tf, dock(tr("2-D histogram"), histogram2d_, Qt::RightDockWidgetArea));
  tf->raise();
  QDockWidget* notes = dock(tr("Annotations"), new AnnotationPanel(document_, this), Qt::RightDockWidgetArea);
  resizeDocks({tf, notes}, {420, 140}, Qt::Vertical);  // (the plots need the room, the notes list little)
  resizeDocks({tf}, {340}, Qt::Horizontal);
  stylePanel_ = new StylePanel(document_, this);
  auto* scroll = new QScrollArea(this);  // (its controls scroll: a small window stays small)
  scroll->setWidget(stylePanel_);
  scroll->setWidgetResizable(true);
  tabifyDockWidget(notes, dock(tr("Style"), scroll, Qt::RightDockWidgetArea));
  notes->raise();
}

void MainWindow::buildMenus() {
  auto add = [this](QMenu* menu, const QString& text, QKeySequence keys, auto slot, bool needsVolume = true) {
    QAction* a = menu->addAction(text);
    a->setShortcut(keys);
    connect(a, &QAction::triggered, this, slot);
    if (needsVolume) needsVolume_ << a;
    return a;
  };
  QMenu* file = menuBar()->addMenu(tr("&File"));
  add(file, tr("&Open…"), QKeySequence::Open, [this] { chooseFileToOpen(); }, false);
  add(file, tr("Open &DICOM folder…"), QKeySequence(tr("Ctrl+Shift+D")), [this] { chooseFolderToOpen(); }, false);
  add(file, tr("&Load session…"), QKeySequence(tr("Ctrl+Shift+O")), [this] { loadSessionFile(); });
  save_ = add(file, tr("&Save session"), QKeySequence::Save, [this] { saveSession(false); });
  add(file, tr("Save session &as…"), QKeySequence::SaveAs, [this] { saveSession(true); });
  add(file, tr("&Export PNG…"), QKeySequence(tr("Ctrl+E")), [this] { exportPng(); });
  file->addSeparator();
  add(file, tr("&Quit"), QKeySequence::Quit, [this] { close(); }, false);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  undo_ = add(edit, tr("&Undo"), QKeySequence(tr("Ctrl+Z")), [this] { command(kernel::UndoCommand{}); });
  redo_ = add(edit, tr("&Redo"), QKeySequence(tr("Ctrl+Shift+Z")), [this] { command(kernel::RedoCommand{}); });
  edit->addSeparator();
  QAction* group = add(edit, tr("&Group selection"), QKeySequence(tr("Ctrl+G")), [this] { command(kernel::GroupCommand{}); });
  QAction* ungroup = add(edit, tr("U&ngroup selection"), QKeySequence(tr("Ctrl+Shift+G")), [this] { command(kernel::UngroupCommand{}); });
  QAction* lock = add(edit, tr("&Lock selection"), QKeySequence(tr("Ctrl+L")), [this] { command(kernel::LockCommand{}); });
  QAction* unlock = add(edit, tr("Unloc&k selection"), QKeySequence(tr("Ctrl+Shift+L")), [this] { command(kernel::UnlockCommand{}); });
  add(edit, tr("Select &none"), QKeySequence(tr("Ctrl+Shift+A")), [this] { command(kernel::SelectNoneCommand{}); });
  add(edit, tr("Roll &up (undo drill-down / close ghost view)"), QKeySequence(tr("Ctrl+U")), [this] { command(kernel::RollUpCommand{}); });

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  add(viewMenu, tr("&Reset camera"), QKeySequence(tr("Home")), [this] {
    kernel::SessionView v = document_.view();
    const kernel::SessionView start;  // the command line's default view
    v.azimuth = start.azimuth, v.elevation = start.elevation, v.roll = start.roll, v.zoom = start.zoom, v.panX = start.panX,
    v.panY = start.panY;
    document_.setView(v);  // (the view answers: a coarse frame, the full one, the outline — on workers)
  });
  // The patient-orientation presets of lwv render --view: the same camera for the same bundle.
  QMenu* from = viewMenu->addMenu(tr("View &from"));
  const std::pair<QString, kernel::ViewPreset> presets[] = {
      {tr("&Anterior"), kernel::ViewPreset::Anterior}, {tr("&Posterior"), kernel::ViewPreset::Posterior},
      {tr("&Left"), kernel::ViewPreset::Left},         {tr("&Right"), kernel::ViewPreset::Right},
      {tr("&Superior"), kernel::ViewPreset::Superior}, {tr("&Inferior"), kernel::ViewPreset::Inferior}};
  int digit = 1;
  for (const auto& [label, preset] : presets) {
    const kernel::ViewPreset p = preset;
    QAction* a = add(from, label, QKeySequence(QString("Ctrl+%1").arg(digit++)), [this, p] { showPreset(p); });
    a->setObjectName(QString("view:") + kernel::toString(p));
    presets_ << a;
  }
  QAction* ortho = add(viewMenu, tr("&Orthographic"), QKeySequence(tr("O")), [this](bool on) {
    kernel::SessionView v = document_.view();
    v.orthographic = on;
    document_.setView(v);  // (the view answers: a coarse frame, the full one, the outline — on workers)
  });
  ortho->setCheckable(true);
  add(viewMenu, tr("Design &gallery…"), QKeySequence(tr("Ctrl+D")), [this] {
    GalleryDialog gallery(document_, this);
    gallery.exec();
  });
  slicesAction_ = add(viewMenu, tr("&Slice views (four-up)"), QKeySequence(tr("F6")), [this](bool on) { setSliceViewsShown(on); });
  slicesAction_->setCheckable(true);
  slicesAction_->setObjectName("view:slices");
  QAction* overlay = add(viewMenu, tr("&Label overlay in the slices"), QKeySequence(tr("Shift+F6")),
                         [this](bool on) { sliceState_.setOverlayOn(on); });
  overlay->setCheckable(true);
  overlay->setChecked(true);
  overlay->setObjectName("view:overlay");
  // Window/level presets of the volume (its full range; CT presets in Hounsfield units).
  QMenu* windows = viewMenu->addMenu(tr("&Window/level"));
  windows->setObjectName("window-level");
  connect(&sliceState_, &SliceState::volumeChanged, this, [this, windows] {
    windows->clear();
    int n = 0;
    for (const auto& preset : windowPresets(sliceState_.minValue(), sliceState_.maxValue())) {
      QAction* a = windows->addAction(tr("%1 (W %2, L %3)").arg(preset.name).arg(preset.windowLevel.window, 0, 'g', 5).arg(preset.windowLevel.level, 0, 'g', 5));
      if (n++ == 0) a->setShortcut(QKeySequence(tr("Ctrl+F6")));  // the reset
      const WindowLevel wl = preset.windowLevel;
      connect(a, &QAction::triggered, this, [this, wl] { sliceState_.setWindowLevel(wl); });
    }
  });
  rendererMenu_ = viewMenu->addMenu(tr("Re&nderer"));
  fillRendererMenu();
  // A closed panel comes back from here (before, only from a toolbar's context menu).
  QMenu* panels = viewMenu->addMenu(tr("&Panels"));
  panels->setObjectName("panels");
  for (QDockWidget* d : docks_) panels->addAction(d->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  add(help, tr("&Keyboard shortcuts"), QKeySequence(tr("F12")), [this] { showShortcuts(); }, false)->setObjectName("help:shortcuts");

  QToolBar* bar = addToolBar(tr("Modes"));
  bar->setObjectName("modes");
  modes_ = new QActionGroup(this);
  const std::pair<QString, EditMode> modes[] = {{tr("Navigate"), EditMode::Navigate},
                                                {tr("Paint"), EditMode::Paint},
                                                {tr("Sketch"), EditMode::Sketch},
                                                {tr("Annotate"), EditMode::Annotate},
                                                {tr("Split"), EditMode::Split}};
  int key = 1;
  for (const auto& [name, mode] : modes) {
    QAction* a = bar->addAction(name);
    a->setCheckable(true);
    a->setShortcut(QKeySequence(QString("F%1").arg(key++)));
    a->setToolTip(tr("%1 (%2)").arg(name, a->shortcut().toString()));
    a->setChecked(mode == view_->mode());
    a->setData(static_cast<int>(mode));
    modes_->addAction(a);
    const EditMode m = mode;
    connect(a, &QAction::triggered, this, [this, m] { setMode(m); });
  }
  bar->addSeparator();
  for (QAction* a : {group, ungroup, lock, unlock}) bar->addAction(a);
  bar->addSeparator();
  bar->addAction(undo_);
  bar->addAction(redo_);
}

QList<QPair<QString, QString>> MainWindow::keyboardShortcuts() const {
  QList<QPair<QString, QString>> rows;
  QSet<QAction*> seen;
  const auto addAction = [&](QAction* a) {
    if (seen.contains(a) || a->shortcut().isEmpty()) return;
    seen.insert(a);
    rows.append({a->text().remove('&').remove(QStringLiteral("…")), a->shortcut().toString(QKeySequence::NativeText)});
  };
  std::function<void(const QList<QAction*>&)> walk = [&](const QList<QAction*>& actions) {
    for (QAction* a : actions) {
      if (a->menu()) walk(a->menu()->actions());
      else addAction(a);
    }
  };
  walk(menuBar()->actions());
  for (QToolBar* bar : findChildren<QToolBar*>()) walk(bar->actions());
  for (const auto& [what, keys] : RenderView::viewKeys()) rows.append({what, keys});
  for (const auto& [what, keys] : SliceView::viewKeys()) rows.append({what, keys});
  return rows;
}

void MainWindow::showShortcuts() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Keyboard shortcuts"));
  auto* table = new QTableWidget(&dialog);
  table->setObjectName("shortcuts");
  const auto rows = keyboardShortcuts();
  table->setColumnCount(2);
  table->setRowCount(static_cast<int>(rows.size()));
  table->setHorizontalHeaderLabels({tr("Action"), tr("Keys")});
  for (int r = 0; r < rows.size(); ++r) {
    table->setItem(r, 0, new QTableWidgetItem(rows[r].first));
    table->setItem(r, 1, new QTableWidgetItem(rows[r].second));
  }
  table->resizeColumnsToContents();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(table);
  auto* close = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
  connect(close, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(close);
  dialog.resize(520, 560);
  dialog.exec();
}

void MainWindow::setMode(EditMode mode) {
  view_->setMode(mode);
  for (SliceView* slice : slices_) slice->setMode(mode);
  for (QAction* a : modes_->actions()) a->setChecked(a->data().toInt() == static_cast<int>(mode));
}

void MainWindow::fillRendererMenu() {
  if (!rendererMenu_) return;
  rendererMenu_->clear();
  auto* group = new QActionGroup(rendererMenu_);
  for (const auto& name : document_.host().names(lwv::PluginKind::Renderer)) {
    std::string why;
    try {
      why = document_.host().create<lwv::PluginKind::Renderer>(name)->unavailableReason();
    } catch (const std::exception& e) {
      why = e.what();
    }
    QAction* a = rendererMenu_->addAction(QString::fromStdString(why.empty() ? name : name + " — unavailable: " + why));
    a->setCheckable(true);
    a->setEnabled(why.empty());
    a->setToolTip(QString::fromStdString(why));
    a->setChecked(QString::fromStdString(name) == document_.rendererName());
    group->addAction(a);
    const QString n = QString::fromStdString(name);
    connect(a, &QAction::triggered, this, [this, n] {
      try {
        document_.setRenderer(n);
      } catch (const kernel::InputError& e) {
        showMessage(QString::fromStdString(e.what()));
        fillRendererMenu();
      }
    });
  }
}

void MainWindow::command(const kernel::SessionOperation& operation) {
  try {
    document_.apply(operation);
  } catch (const kernel::InputError& e) {
    showMessage(QString::fromStdString(e.what()));
  }
}

void MainWindow::updateActions() {
  const bool open = document_.isOpen();
  for (QAction* a : needsVolume_) a->setEnabled(open && !loading_);
  const bool patient = open && document_.bundle().volume.orientation.patient;
  for (QAction* a : presets_) {
    a->setEnabled(patient && !loading_);
    a->setToolTip(!open || patient ? QString()
                                   : tr("The volume has no patient orientation: raw and VTK image data files give none, "
                                        "nor NRRD files without a patient space (DICOM, NIfTI and MetaImage do)"));
  }
  if (open) {
    undo_->setEnabled(document_.edits().canUndo());
    redo_->setEnabled(document_.edits().canRedo());
  }
}

void MainWindow::showMessage(const QString& text) { statusBar()->showMessage(text, 8000); }

void MainWindow::closeProgress() { dismissProgress(progress_); }

void MainWindow::dismissProgress(QProgressDialog*& progress) {
  if (!progress) return;
  // A dialog that was shown (a load slower than its minimum duration) took the activation: hidden
  // now, the window takes it back, or no window is active and the shortcuts do nothing until a
  // click (offscreen, and window managers that do not pass it on).
  const bool shown = progress->isVisible();
  progress->hide();  // (once shown, its timer does not show it again)
  // Deleted, not only hidden: a hidden QProgressDialog that never showed would show itself later.
  progress->deleteLater();
  progress = nullptr;
  if (shown) activateWindow();
}

void MainWindow::chooseFileToOpen() {
  if (!maybeSave()) return;
  // DICOM files often have no extension: "All files" lists them; one file opens its series.
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open a volume or a bundle"), QString(),
      tr("Volumes and bundles (*.lwv *.raw *.raw.gz *.nrrd *.nhdr *.dcm *.dicom *.ima *.nii *.nii.gz *.hdr *.img *.mha *.mhd "
         "*.vti);;All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

void MainWindow::chooseFolderToOpen() {
  if (!maybeSave()) return;
  const QString path = QFileDialog::getExistingDirectory(this, tr("Open a folder of DICOM files"));
  if (!path.isEmpty()) openFile(path);
}

void MainWindow::failOpening(const QString& message) {
  lastError_ = message;
  showMessage(message);
  if (offerRecovery_) QMessageBox::warning(this, tr("Cannot open"), message);
}

bool MainWindow::chooseSeries(const QString& path, kernel::VolumeReadOptions& options) {
  kernel::dicom::DicomFolder folder;
  try {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    folder = kernel::dicom::scanDicom(path.toStdString(), path.toStdString());
    QApplication::restoreOverrideCursor();
  } catch (const kernel::InputError& e) {
    QApplication::restoreOverrideCursor();
    failOpening(QString::fromStdString(e.what()));
    return false;
  }
  if (folder.series.size() < 2) return true;
  SeriesDialog dialog(folder, this);
  if (dialog.exec() != QDialog::Accepted) return false;
  options.series = dialog.chosenUid();
  return true;
}

void MainWindow::openFile(const QString& path, std::optional<kernel::VolumeReadOptions> options) {
  LoadRequest request;
  request.path = path;
  lastError_.clear();
  bool asked = false;  // the raw dialog's spacing is what the user typed (it started at the override)
  if (options) {
    request.options = *options;
  } else if (QFileInfo(path).isDir()) {
    if (!chooseSeries(path, request.options)) return;
  } else if (isRawFile(path)) {
    RawVolumeDialog dialog(path, spacingOverride_, this);
    if (dialog.exec() != QDialog::Accepted) return;
    request.options = dialog.options();
    asked = true;
  }
  if (spacingOverride_ && !asked && !request.options.spacing) request.options.spacing = spacingOverride_;
  openingPath_ = path;
  loading_ = true;
  updateActions();
  if (!progress_) {
    progress_ = new QProgressDialog(this);
    progress_->setWindowTitle(tr("Opening"));
    progress_->setRange(0, 100);
    progress_->setMinimumDuration(300);
    progress_->setAutoClose(false);
    progress_->setAutoReset(false);
    connect(progress_, &QProgressDialog::canceled, &loader_, &VolumeLoader::cancel);
  }
  progress_->setLabelText(tr("Opening %1…").arg(QFileInfo(path).fileName()));
  progress_->setValue(0);
  loader_.start(request);
}

bool MainWindow::waitForLoad() {
  if (loading_) {
    QEventLoop loop;
    connect(&loader_, &VolumeLoader::loaded, &loop, &QEventLoop::quit, Qt::QueuedConnection);
    connect(&loader_, &VolumeLoader::failed, &loop, &QEventLoop::quit, Qt::QueuedConnection);
    connect(&loader_, &VolumeLoader::cancelled, &loop, &QEventLoop::quit, Qt::QueuedConnection);
    loop.exec();
  }
  return document_.isOpen() && lastError_.isEmpty();
}

void MainWindow::offerRecovery() {
  if (!QFile::exists(document_.autosavePath())) return;
  std::string text;
  try {
    text = kernel::readBoundedFile(document_.autosavePath().toStdString());
  } catch (const kernel::InputError&) {
    return;  // an autosave that cannot be read is no work to recover
  }
  const auto answer = QMessageBox::question(this, tr("Recover unsaved work?"),
                                            tr("lwv-studio found edits of this volume that were not saved (%1). Recover them?")
                                                .arg(document_.autosavePath()),
                                            QMessageBox::Yes | QMessageBox::No | QMessageBox::Discard, QMessageBox::Yes);
  if (answer == QMessageBox::Discard) document_.discardAutosave();
  if (answer == QMessageBox::Yes) recover(text);
}

void MainWindow::recover(const std::string& text) {
  try {
    startReplay(document_.replayJob(text, document_.autosavePath()), tr("the autosaved session"),
                [this] { showMessage(tr("Recovered the autosaved session")); });
  } catch (const kernel::InputError& e) {
    QMessageBox::warning(this, tr("Recovery failed"), QString::fromStdString(e.what()));
  }
}

void MainWindow::loadSessionFile() {
  if (!maybeSave()) return;
  const QString path = QFileDialog::getOpenFileName(this, tr("Load a session"), QString(), tr("Sessions (*.json)"));
  if (!path.isEmpty()) loadSession(path);
}

void MainWindow::loadSession(const QString& path) {
  try {
    // (A regular file of bounded size, read here: a FIFO never hangs the worker.)
    const std::string text = kernel::readBoundedFile(path.toStdString());
    startReplay(document_.replayJob(text, path), path, [this, path] {
      document_.markSaved(path);
      showMessage(tr("Loaded %1").arg(path));
    });
  } catch (const kernel::InputError& e) {
    QMessageBox::warning(this, tr("Cannot load the session"), QString::fromStdString(e.what()));
  }
}

void MainWindow::startReplay(ReplayTask::Job job, const QString& what, std::function<void()> done) {
  if (replay_.running()) return showMessage(tr("A session is still being replayed"));
  replayProgress_ = new QProgressDialog(tr("Replaying %1…").arg(what), tr("Cancel"), 0, 1, this);
  replayProgress_->setWindowTitle(tr("Loading the session"));
  replayProgress_->setWindowModality(Qt::WindowModal);  // no edits meanwhile: they would be lost
  replayProgress_->setMinimumDuration(0);
  replayProgress_->setAutoClose(false);
  replayProgress_->setAutoReset(false);
  connect(replayProgress_, &QProgressDialog::canceled, &replay_, &ReplayTask::cancel);
  auto finish = [this] {
    replay_.disconnect(this);
    dismissProgress(replayProgress_);
    updateActions();
  };
  connect(&replay_, &ReplayTask::progress, this, [this, what](int doneOps, int count) {
    if (!replayProgress_) return;
    replayProgress_->setMaximum(count);
    replayProgress_->setValue(doneOps);
    replayProgress_->setLabelText(tr("Replaying %1: operation %2 of %3").arg(what).arg(doneOps + 1).arg(count));
  });
  connect(&replay_, &ReplayTask::succeeded, this, [this, finish, done] {
    finish();
    document_.adoptReplay(replay_.takeResult());
    done();
  });
  connect(&replay_, &ReplayTask::failed, this, [this, finish](const QString& message) {
    finish();
    lastError_ = message;
    if (offerRecovery_) QMessageBox::warning(this, tr("Cannot load the session"), message);
    else showMessage(message);
  });
  connect(&replay_, &ReplayTask::cancelled, this, [this, finish, what] {
    finish();
    showMessage(tr("Replaying %1 cancelled: nothing changed").arg(what));
  });
  replay_.start(std::move(job));
  replayProgress_->show();
}

bool MainWindow::saveSession(bool askForPath) {
  QString path = document_.sessionPath();
  if (askForPath || path.isEmpty()) {
    path = QFileDialog::getSaveFileName(this, tr("Save the session"), QFileInfo(document_.bundlePath()).completeBaseName() + "-session.json",
                                        tr("Sessions (*.json)"));
    if (path.isEmpty()) return false;
  }
  try {
    document_.saveSession(path);
    showMessage(tr("Saved %1").arg(path));
    return true;
  } catch (const kernel::InputError& e) {
    QMessageBox::warning(this, tr("Cannot save"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::maybeSave() {
  if (document_.isOpen()) document_.settle();  // a stroke still on the worker counts as unsaved work
  if (!document_.isOpen() || !document_.isModified()) return true;
  const auto answer = QMessageBox::question(this, tr("Unsaved changes"), tr("Save the session before closing it?"),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return saveSession(false);
  document_.discardAutosave();
  return true;
}

void MainWindow::exportPng() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export PNG"), QFileInfo(document_.bundlePath()).completeBaseName() + ".png",
                                                    tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  try {
    kernel::writePng(document_.render(1.0), path.toStdString());
    showMessage(tr("Wrote %1").arg(path));
  } catch (const kernel::InputError& e) {
    QMessageBox::warning(this, tr("Cannot export"), QString::fromStdString(e.what()));
  }
}

void MainWindow::showPreset(kernel::ViewPreset preset) {
  if (!document_.isOpen()) return;
  try {
    const auto angles = kernel::presetAngles(document_.bundle().volume.orientation, preset, document_.bundlePath().toStdString());
    document_.setView(presetView(document_.view(), angles));  // (answered on the view's workers)
  } catch (const kernel::InputError& e) {
    showMessage(QString::fromStdString(e.what()));
  }
}

namespace {

/// The one local file or folder a drag carries, or "" (several, none, or not local).
QString droppedPath(const QMimeData* mime) {
  if (!mime || !mime->hasUrls() || mime->urls().size() != 1 || !mime->urls().front().isLocalFile()) return {};
  return mime->urls().front().toLocalFile();
}

}  // namespace

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppedPath(event->mimeData()).isEmpty() && !loading_) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = droppedPath(event->mimeData());
  if (path.isEmpty() || loading_) {
    showMessage(tr("Drop one file or folder to open it"));
    return;
  }
  event->acceptProposedAction();
  if (!maybeSave()) return;
  openFile(path);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (maybeSave()) {
    loader_.cancel();
    view_->stopRendering();  // the frame in flight is cancelled; the worker thread ends
    event->accept();
  } else {
    event->ignore();
  }
}

}  // namespace lwv::studio
