// lwv-studio's widgets, driven like a user: real plugins, the neghip volume from data/, strokes sent
// through the render view as QTest mouse events, shortcuts, the branch list, sessions and the
// command line's --screenshot.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QImage>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QLineEdit>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QToolButton>

#include <map>

#include "../gestures/stroke_generator.hpp"
#include "bundle/bundle.hpp"
#include "editing/style_transfer.hpp"
#include "core/io/volume_reader.hpp"
#include "model/view_navigation.hpp"
#include "render/view_presets.hpp"
#include "run_command.hpp"
#include "session/session.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "temp_dir.hpp"
#include "ui/branch_panel.hpp"
#include "ui/gallery_dialog.hpp"
#include "ui/ghost_window.hpp"
#include "ui/main_window.hpp"
#include "ui/raw_volume_dialog.hpp"
#include "ui/selection_outline.hpp"
#include "ui/series_dialog.hpp"
#include "ui/tf_editor.hpp"
#include "ui/tool_palette.hpp"

using namespace lwv::studio;
using lwv::kernel::Bundle;

namespace {

const std::filesystem::path kNeghip = std::filesystem::path(LWV_PROJECT_DATA_DIR) / "neghip_64x64x64_uint8.raw.gz";

class Studio : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new lwv::test::TempDir;
    const Bundle bundle = lwv::kernel::makeBundle(lwv::kernel::readVolume(kNeghip), "neghip_64x64x64_uint8.raw.gz",
                                                  {8, 0.0, lwv::kernel::topology::Measure::Volume});
    lwv::kernel::writeBundle(bundle, *folder_ / "neghip.lwv");
  }
  static void TearDownTestSuite() { delete folder_; }

  void SetUp() override {
    qputenv("LWV_STUDIO_AUTOSAVE_DIR", QByteArray::fromStdString((*folder_ / "autosave").string()));
    host_.loadFrom({LWV_BUILD_PLUGIN_DIR});
    window_ = std::make_unique<MainWindow>(host_);
    window_->setOfferRecovery(false);
    window_->setPreferredRenderer("cpu");
    window_->resize(1000, 640);
    window_->show();
    window_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get())) << "shortcuts need the active window";
    window_->openFile(bundlePath());
    ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
    // A load slower than the progress dialog's minimum duration showed it; the window takes the
    // activation back from it when it closes, asynchronously: shortcuts need it.
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get())) << "the window is active after the load";
    view()->refine();
  }
  void TearDown() override {
    if (window_) window_->document().discardAutosave();
    window_.reset();  // no closeEvent: nothing asks about unsaved changes
  }

  static QString bundlePath() { return QString::fromStdString((*folder_ / "neghip.lwv").string()); }
  RenderView* view() const { return window_->renderView(); }
  StudioDocument& document() const { return window_->document(); }
  const lwv::TransferFunctionTable& table() const { return document().edits().table(); }

  // For each branch other than the root that dominates some pixel: the pixel where it is most
  // visible; the most visible lobes first.
  std::vector<std::pair<lwv::BranchId, QPoint>> lobes() {
    std::vector<lwv::PixelPoint> grid;
    for (int y = 4; y < view()->height(); y += 6)
      for (int x = 4; x < view()->width(); x += 6) grid.push_back({x + 0.5, y + 0.5});
    const auto traces = document().trace(grid);
    std::map<lwv::BranchId, std::pair<float, QPoint>> best;
    for (std::size_t i = 0; i < traces.size(); ++i) {
      std::map<lwv::BranchId, float> visibility;
      for (const auto& s : traces[i].samples) visibility[s.branch] += s.visibility;
      lwv::BranchId dominant = 0;
      float most = 0.f;
      for (auto [b, v] : visibility)
        if (v > most) dominant = b, most = v;
      if (dominant == 0 || most < 0.6f) continue;
      if (!best.count(dominant) || most > best[dominant].first)
        best[dominant] = {most, QPoint(static_cast<int>(grid[i].x), static_cast<int>(grid[i].y))};
    }
    std::vector<std::pair<float, std::pair<lwv::BranchId, QPoint>>> ranked;
    for (const auto& [b, vp] : best) ranked.push_back({vp.first, {b, vp.second}});
    std::sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    std::vector<std::pair<lwv::BranchId, QPoint>> out;
    for (const auto& r : ranked) out.push_back(r.second);
    return out;
  }
  void drag(const std::vector<QPoint>& points, Qt::KeyboardModifiers modifiers = {}) {
    QTest::mousePress(view(), Qt::LeftButton, modifiers, points.front());
    for (std::size_t i = 1; i < points.size(); ++i) QTest::mouseMove(view(), points[i]);
    QTest::mouseRelease(view(), Qt::LeftButton, modifiers, points.back());
    document().settle();  // a paint stroke runs on the stroke worker: what the user waits for
  }
  static std::vector<QPoint> line(QPoint centre, int halfLength = 6) {
    std::vector<QPoint> out;
    for (int d = -halfLength; d <= halfLength; ++d) out.emplace_back(centre.x() + d, centre.y() + d / 3);
    return out;
  }
  static std::vector<QPoint> shape(const std::string& name, QPoint centre, double scale) {
    lwv::test::StrokeStyle s;
    s.cx = centre.x(), s.cy = centre.y(), s.scale = scale, s.density = 0.5;
    std::vector<QPoint> out;
    for (const auto& p : lwv::test::makeStroke(name, s).points) {
      const QPoint q(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
      if (out.empty() || out.back() != q) out.push_back(q);
    }
    return out;
  }
  bool rowChanged(const lwv::TransferFunctionTable& before, lwv::BranchId b) const {
    for (std::size_t i = 0; i < before.bins(); ++i)
      if (!(table().at(b, i) == before.at(b, i))) return true;
    return !(table().style(b) == before.style(b));
  }
  void paintBlue(QPoint where) {
    view()->setMode(EditMode::Paint);
    window_->palette()->selectTool("colorize");
    ASSERT_TRUE(window_->palette()->setParameter("color", std::array<float, 3>{0.1f, 0.2f, 1.f}));
    ASSERT_TRUE(window_->palette()->setParameter("strength", 1.0));
    drag(line(where));
  }

  static lwv::test::TempDir* folder_;
  lwv::kernel::PluginHost host_;
  std::unique_ptr<MainWindow> window_;
};

lwv::test::TempDir* Studio::folder_ = nullptr;

}  // namespace

TEST_F(Studio, APaintStrokeThroughTheViewChangesTheBranchUnderItAndCtrlZUndoesItExactly) {
  const auto found = lobes();
  ASSERT_GE(found.size(), 2u) << "the neghip lobes are visible";
  const auto [branch, where] = *found.begin();
  const auto before = table();
  paintBlue(where);
  EXPECT_TRUE(rowChanged(before, branch)) << "branch " << branch << " under the stroke changed";
  std::size_t changed = 0;
  for (lwv::BranchId b = 0; b < before.rows(); ++b) changed += rowChanged(before, b);
  EXPECT_LT(changed, before.rows()) << "a local stroke, not a global one";
  EXPECT_TRUE(window_->isWindowModified());
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(table() == before) << "Ctrl+Z restores the tables bit for bit";
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_TRUE(rowChanged(before, branch)) << "Ctrl+Shift+Z redoes it";
}

TEST_F(Studio, APigtailSketchedOverALobeIsNamedAndRemovesIt) {
  const auto [branch, where] = *lobes().begin();
  view()->setMode(EditMode::Sketch);
  QSignalSpy named(view(), &RenderView::gestureRecognized);
  drag(shape("pigtail", where, 0.5));
  ASSERT_EQ(named.count(), 1);
  EXPECT_EQ(named.takeFirst().at(0).toString(), "pigtail");
  for (std::size_t i = 0; i < table().bins(); ++i) ASSERT_EQ(table().at(branch, i).a, 0.f) << "bin " << i;
}

TEST_F(Studio, APigtailSaysWhatItRemovedAndAsksBeforeRemovingWhatFillsMostOfTheView) {
  view()->setMode(EditMode::Sketch);
  QStringList asked;
  bool answer = false;
  view()->setConfirmation([&](const QString& question) {
    asked << question;
    return answer;
  });
  QSignalSpy messages(view(), &RenderView::message);
  // A small loop on one lobe: no question; the status bar names the branch removed.
  const auto [lobe, where] = *lobes().begin();
  drag(shape("pigtail", where, 0.5));
  EXPECT_TRUE(asked.isEmpty()) << "a lobe is not most of the view";
  ASSERT_GE(messages.count(), 1);
  EXPECT_TRUE(messages.last().at(0).toString().startsWith(QString("pigtail: branch %1 (recognised as pigtail").arg(lobe)))
      << messages.last().at(0).toString().toStdString();
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);

  // A loop around the whole volume marks what fills most of the view: asked first.
  // A lead-in, a loop of radius R around the view's centre that crosses it, and a tail.
  const double cx = view()->width() / 2.0, cy = view()->height() / 2.0, r = 0.42 * std::min(cx, cy) * 2;
  const double u = r / 12, line = std::min(0.15 * 2 * M_PI * r, cx - 3 * u - 4);
  std::vector<QPoint> wide;
  const auto add = [&](double x, double y) {
    const QPoint q(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
    if (wide.empty() || wide.back() != q) wide.push_back(q);
  };
  for (int i = 0; i <= 100; ++i) add(cx - 3 * u - line + line * i / 100, cy + r);
  for (int i = 0; i <= 400; ++i) {
    const double a = -M_PI / 2 + 2 * M_PI * i / 400.0;
    add(cx - 3 * u + r * std::cos(a) + 6 * u * i / 400.0, cy - r * std::sin(a));
  }
  for (int i = 0; i <= 100; ++i) add(cx + 3 * u + line * i / 100, cy + r);
  std::vector<lwv::PixelPoint> points;
  for (const QPoint& p : wide) points.push_back({p.x() + 0.5, p.y() + 0.5});
  const auto target = document().pigtailTarget(points);
  ASSERT_TRUE(target.has_value());
  ASSERT_GE(target->viewShare, 0.5) << "branch " << target->marked << " fills " << target->viewShare << " of the view";
  const auto before = table();
  QSignalSpy named(view(), &RenderView::gestureRecognized);
  drag(wide);
  ASSERT_EQ(named.count(), 1);
  ASSERT_EQ(named.takeFirst().at(0).toString(), "pigtail");
  ASSERT_EQ(asked.size(), 1) << messages.last().at(0).toString().toStdString();
  EXPECT_TRUE(asked.first().contains(QString("branch %1").arg(target->marked))) << asked.first().toStdString();
  EXPECT_TRUE(table() == before) << "no: nothing removed";
  EXPECT_TRUE(messages.last().at(0).toString().startsWith("Pigtail cancelled"));
  answer = true;
  drag(wide);
  ASSERT_EQ(asked.size(), 2);
  for (std::size_t i = 0; i < table().bins(); ++i) ASSERT_EQ(table().at(target->marked, i).a, 0.f) << "yes: removed; bin " << i;
}

TEST_F(Studio, AnArrowWithNothingSelectedWaitsForSourceAndDestinationThenTransfersTheStyle) {
  const auto found = lobes();
  ASSERT_GE(found.size(), 2u);
  const auto source = *found.begin(), destination = *std::next(found.begin());
  paintBlue(source.second);
  const auto painted = table();
  view()->setMode(EditMode::Sketch);
  drag(shape("arrow", QPoint(view()->width() / 2, view()->height() - 60), 0.6));
  ASSERT_TRUE(view()->styleTransferPending()) << "nothing selected: the arrow starts a style transfer";
  drag(line(source.second, 4));
  EXPECT_TRUE(view()->styleTransferPending()) << "waiting for the destination";
  drag(line(destination.second, 4));
  EXPECT_FALSE(view()->styleTransferPending());
  EXPECT_TRUE(rowChanged(painted, destination.first));
  const auto a = lwv::kernel::colourStatistics(table(), {source.first});
  const auto b = lwv::kernel::colourStatistics(table(), {destination.first});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.mean[k], b.mean[k], 0.05) << "channel " << k;
}

TEST_F(Studio, ClickingABranchInTheListSelectsItAndTheViewOutlinesIt) {
  const auto [branch, where] = *lobes().begin();
  QTableWidget* list = window_->branchPanel()->table();
  ASSERT_EQ(list->rowCount(), static_cast<int>(document().bundle().branches.size()));
  const QRect cell = list->visualItemRect(list->item(static_cast<int>(branch), 0));
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, cell.center());
  EXPECT_EQ(document().edits().sets().selection, (std::set<lwv::BranchId>{branch}));
  EXPECT_TRUE(list->item(static_cast<int>(branch), 4)->text().contains("selected"));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !view()->outline().empty(); }, 30000)) << "the view outlines the selection";
  const auto outline = view()->outline();
  EXPECT_EQ(outline, selectionOutline(document(), document().edits().sets().selection)) << "the selection's outline in this view";
  ASSERT_FALSE(outline.empty()) << "marching ants around the selected lobe";
  QRectF box(outline.front().p1(), outline.front().p2());  // the outline surrounds where the lobe shows most
  for (const auto& l : outline) box = box.united(QRectF(l.p1(), l.p2()).normalized());
  EXPECT_TRUE(box.contains(where)) << where.x() << "," << where.y();
  EXPECT_LT(box.width() * box.height(), 0.5 * view()->width() * view()->height()) << "around one lobe, not the whole view";
}

TEST_F(Studio, GroupAndLockFromTheMenusWorkOnTheSelection) {
  const auto found = lobes();
  ASSERT_GE(found.size(), 2u);
  lwv::kernel::SelectCommand select;
  select.branches = {found.begin()->first, std::next(found.begin())->first};
  document().apply(select);
  QTest::keyClick(window_.get(), Qt::Key_G, Qt::ControlModifier);
  ASSERT_EQ(document().edits().sets().groups.size(), 1u);
  EXPECT_EQ(document().edits().sets().groups[0], select.branches);
  QTest::keyClick(window_.get(), Qt::Key_L, Qt::ControlModifier);
  EXPECT_EQ(document().edits().sets().locks, select.branches);
}

TEST_F(Studio, ASavedSessionReplaysInLwvApplyToTheSameTables) {
  const auto found = lobes();
  ASSERT_GE(found.size(), 2u);
  paintBlue(found.begin()->second);
  // The camera moves between two operations: the session records the new view.
  QTest::keyClick(view(), Qt::Key_Left);
  view()->refine();
  view()->setMode(EditMode::Sketch);
  const auto moved = lobes();
  ASSERT_FALSE(moved.empty());
  drag(shape("pigtail", std::prev(moved.end())->second, 0.25));
  const QString session = QString::fromStdString((*folder_ / "replay.json").string());
  document().saveSession(session);
  EXPECT_FALSE(window_->isWindowModified());
  EXPECT_FALSE(QFile::exists(document().autosavePath())) << "saving removes the autosave";
  const auto dump = *folder_ / "replay-tf.json";
  const auto r = lwv::test::runCommand(std::string(LWV_EXE) + " apply " + bundlePath().toStdString() + " --session " +
                                       session.toStdString() + " -o " + (*folder_ / "replay.png").string() + " --dump-tf " + dump.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(lwv::test::readFile(dump), lwv::kernel::dumpTables(table())) << "lwv apply replays the studio's session exactly";
}

TEST_F(Studio, EveryOperationIsAutosavedAndTheAutosaveRecoversTheWork) {
  paintBlue(lobes().begin()->second);
  QFile autosave(document().autosavePath());
  ASSERT_TRUE(autosave.open(QIODevice::ReadOnly)) << document().autosavePath().toStdString();
  const std::string text = autosave.readAll().toStdString();
  const auto edited = table();
  StudioDocument recovered(host_);
  recovered.open(std::make_shared<const Bundle>(lwv::kernel::readBundle(bundlePath().toStdString())), bundlePath(), "cpu");
  recovered.replaySession(text, "autosave");
  EXPECT_TRUE(recovered.edits().table() == edited);
  recovered.discardAutosave();
}

TEST_F(Studio, ClosingWithUnsavedChangesAsksAndCancelKeepsTheWindow) {
  paintBlue(lobes().begin()->second);
  auto answer = [](QMessageBox::StandardButton button) {
    QTimer::singleShot(50, [button] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) box->button(button)->click();
    });
  };
  answer(QMessageBox::Cancel);
  EXPECT_FALSE(window_->close()) << "cancelled: the window stays";
  EXPECT_TRUE(window_->isVisible());
  EXPECT_TRUE(QFile::exists(document().autosavePath()));
  answer(QMessageBox::Discard);
  EXPECT_TRUE(window_->close());
  EXPECT_FALSE(QFile::exists(document().autosavePath())) << "discarded on purpose";
}

TEST_F(Studio, TheRendererMenuOffersEachRendererAndDisablesOnesThatCannotRunWithTheirReason) {
  QMenu* rendererMenu = nullptr;
  for (QAction* a : window_->menuBar()->actions())
    for (QAction* b : a->menu() ? a->menu()->actions() : QList<QAction*>{})
      if (b->menu() && b->text().contains("nderer")) rendererMenu = b->menu();
  ASSERT_NE(rendererMenu, nullptr);
  bool cpu = false;
  for (QAction* a : rendererMenu->actions()) {
    if (a->text() == "cpu") cpu = a->isEnabled() && a->isChecked();
    if (a->text().startsWith("cuda") && !a->isEnabled()) {
      EXPECT_TRUE(a->text().contains("unavailable: ")) << a->text().toStdString();
    }
  }
  EXPECT_TRUE(cpu) << "the CPU renderer is offered, enabled and in use";
}

TEST_F(Studio, OpeningARawVolumePreprocessesInTheBackgroundCachesTheBundleAndReusesIt) {
  const auto copy = *folder_ / "neghip_64x64x64_uint8.raw.gz";
  std::filesystem::copy_file(kNeghip, copy, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(copy.string() + ".lwv");
  window_->document().discardAutosave();
  window_->openFile(QString::fromStdString(copy.string()), lwv::kernel::VolumeReadOptions{});
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  const auto cache = std::filesystem::path(copy.string() + ".lwv");
  ASSERT_TRUE(std::filesystem::exists(cache)) << "the bundle is cached beside the volume";
  EXPECT_TRUE(document().bundle().params == lwv::kernel::topology::SimplifyParams{}) << "the defaults";
  EXPECT_LE(document().bundle().branches.size(), 128u);
  const auto written = std::filesystem::last_write_time(cache);
  window_->openFile(QString::fromStdString(copy.string()), lwv::kernel::VolumeReadOptions{});
  ASSERT_TRUE(window_->waitForLoad());
  EXPECT_EQ(std::filesystem::last_write_time(cache), written) << "reused, not recomputed";
  EXPECT_EQ(document().bundlePath().toStdString(), std::filesystem::absolute(cache).string());
}

TEST_F(Studio, ACancelledOpenKeepsTheOpenDocument) {
  const QString before = document().bundlePath();
  window_->openFile(QString::fromStdString(kNeghip.string()) + ".does-not-exist.raw", lwv::kernel::VolumeReadOptions{});
  EXPECT_FALSE(window_->waitForLoad());
  EXPECT_NE(window_->lastError().toStdString().find("does-not-exist"), std::string::npos) << window_->lastError().toStdString();
  EXPECT_EQ(document().bundlePath(), before) << "a failed open leaves the document as it was";
  // Issue 27: and fully usable: the menus a load disabled are enabled again (Save, Export, Load
  // session, the edits), after a failed and after a cancelled open alike.
  const auto expectUsable = [&](const char* after) {
    for (const char* name : {"Save session", "Export PNG…", "Load session…", "Group selection", "Select none"}) {
      QAction* found = nullptr;
      for (QAction* a : window_->findChildren<QAction*>())
        if (a->text().remove('&') == name) found = a;
      ASSERT_NE(found, nullptr) << name;
      EXPECT_TRUE(found->isEnabled()) << name << " after " << after;
    }
  };
  expectUsable("a failed open");
  window_->openFile(bundlePath());
  if (auto* progress = window_->findChild<QProgressDialog*>()) progress->cancel();
  window_->waitForLoad();
  EXPECT_EQ(document().bundlePath(), before);
  expectUsable("a cancelled open");
}

TEST(StudioCommandLine, ScreenshotWritesTheWindowAndBadFilesFailWithOneLine) {
  lwv::test::TempDir dir;
  const auto bundle = dir / "n.lwv";
  lwv::kernel::writeBundle(lwv::kernel::makeBundle(lwv::kernel::readVolume(kNeghip), "neghip", {8, 0.0, lwv::kernel::topology::Measure::Volume}),
                           bundle);
  const auto shot = dir / "shot.png";
  const std::string env = "QT_QPA_PLATFORM=offscreen LWV_STUDIO_AUTOSAVE_DIR=" + (dir / "autosave").string() + " ";
  auto r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + bundle.string() + " --screenshot " + shot.string() + " --size 800x500");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  QImage image(QString::fromStdString(shot.string()));
  EXPECT_EQ(image.size(), QSize(800, 500));
  r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + (dir / "missing.lwv").string() + " --screenshot " + shot.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("lwv-studio: "), std::string::npos);
  EXPECT_NE(r.err.find("missing.lwv"), std::string::npos) << r.err;
}

TEST(StudioCommandLine, HostileOptionsFailWithOneLineNotACrash) {
  lwv::test::TempDir dir;
  const auto bundle = dir / "n.lwv";
  lwv::kernel::writeBundle(lwv::kernel::makeBundle(lwv::kernel::readVolume(kNeghip), "neghip", {8, 0.0, lwv::kernel::topology::Measure::Volume}),
                           bundle);
  const std::string env = "QT_QPA_PLATFORM=offscreen LWV_STUDIO_AUTOSAVE_DIR=" + (dir / "autosave").string() + " timeout 120 ";
  const std::string shot = " --screenshot " + (dir / "shot.png").string();
  // --size 100000x100000 crashed the studio (SIGSEGV); a FIFO as --load-session hung it.
  for (const std::string size : {"100000x100000", "800x99999999999", "x", "-5x-5"}) {
    const auto r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + bundle.string() + shot + " --size " + size);
    EXPECT_EQ(r.signal, 0) << size;
    EXPECT_EQ(r.exitCode, 1) << size << "\n" << r.err;
    EXPECT_NE(r.err.find("lwv-studio: --size must be WxH"), std::string::npos) << r.err;
  }
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const auto r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + bundle.string() + shot + " --load-session " + (dir / "fifo").string());
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find((dir / "fifo").string() + ": not a regular file"), std::string::npos) << r.err;
  // One line, the file named once, no Qt notes; operations numbered from 0 as lwv apply numbers them.
  const auto missing = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + (dir / "missing.lwv").string() + shot);
  EXPECT_EQ(missing.err, "lwv-studio: " + (dir / "missing.lwv").string() + ": no such file\n");
  lwv::test::writeFile(dir / "s.json", R"({"version":1,"operations":[{"command":"select","branches":[0]},{"command":"select","branches":[999]}]})");
  const auto bad = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + bundle.string() + shot + " --load-session " + (dir / "s.json").string());
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_EQ(bad.err, "lwv-studio: " + (dir / "s.json").string() + ": operation 1: branch 999 does not exist (the bundle has " +
                         std::to_string(lwv::kernel::readBundle(bundle).branches.size()) + " branches, ids 0 to " +
                         std::to_string(lwv::kernel::readBundle(bundle).branches.size() - 1) + ")\n");
}

TEST(StudioOutOfTree, ATutorialToolBuiltOutOfTreeAppearsInThePalette) {
  lwv::kernel::PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR, LWV_OUT_OF_TREE_TOOL_DIR});
  ToolPalette palette(host);
  EXPECT_TRUE(palette.toolNames().contains("desaturate")) << palette.toolNames().join(", ").toStdString();
  auto* button = palette.findChild<QToolButton*>("tool:desaturate");
  ASSERT_NE(button, nullptr);
  button->click();
  EXPECT_EQ(palette.currentTool(), "desaturate");
  EXPECT_EQ(palette.currentOperation().tool, "desaturate");
}

TEST_F(Studio, TheDesignGalleryShowsSixThumbnailsIteratesOnAClickAndAppliesTheChoice) {
  GalleryDialog reveal(document());
  ASSERT_TRUE(QTest::qWaitFor([&] { return reveal.ready(); }, 60000)) << "made on the gallery's worker";
  ASSERT_FALSE(reveal.candidates().empty());
  for (const auto& candidate : reveal.candidates())
    for (const auto& bump : candidate)
      if (bump.background) {
        EXPECT_DOUBLE_EQ(bump.height, 0.0) << "the background starts transparent";
      }
  GalleryDialog gallery(document(), nullptr, lwv::kernel::GalleryMethod::Vpt);
  ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.ready(); }, 60000));
  ASSERT_EQ(gallery.candidates().size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_FALSE(gallery.button(i)->icon().isNull()) << "thumbnail " << i;
  QTest::mouseClick(gallery.button(2), Qt::LeftButton);
  EXPECT_EQ(gallery.iteration(), 1);
  ASSERT_EQ(gallery.candidates().size(), 6u);
  ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.ready(); }, 60000)) << "the refined thumbnails come from the worker";
  for (int i = 0; i < 6; ++i) EXPECT_FALSE(gallery.button(i)->icon().isNull()) << "refined thumbnail " << i;
  EXPECT_DOUBLE_EQ(gallery.candidates()[5][0].height, 0.0) << "six heights of the first bump";
  EXPECT_DOUBLE_EQ(gallery.candidates()[5][2].height, 0.3) << "candidate 2 of the first iteration lowered bump 2";
  const auto before = table();
  gallery.applyChosen();
  EXPECT_FALSE(table() == before);
  EXPECT_TRUE(document().edits().canUndo()) << "applied as one undoable operation";
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(table() == before);
}

TEST_F(Studio, AfterALoadWhoseProgressShowedTheWindowIsActiveAgainAndCtrlZUndoes) {
  // Issue 27: under load, opening took longer than the progress dialog's 300 ms; the dialog took
  // the activation and, once it was gone, no window was active, so Ctrl+Z did nothing (the design
  // gallery's test failed in a full run). The dialog is shown here as a slow load shows it.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);  // the fixture's load's dialog
  window_->openFile(bundlePath());
  auto* progress = window_->findChild<QProgressDialog*>();
  ASSERT_NE(progress, nullptr);
  progress->show();
  ASSERT_TRUE(QTest::qWaitForWindowActive(progress));
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get())) << "the window took the activation back";
  lwv::kernel::SetTfCommand edit;
  edit.points = {{0, 0.5f, 0.5f, 0.5f, 0.5f}};
  document().apply(edit);
  ASSERT_TRUE(document().edits().canUndo());
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(document().edits().canUndo()) << "the shortcut reached the window";
}

TEST_F(Studio, ASplitStrokeAcrossALobeAddsABranchToTheListAndCtrlZTakesItBack) {
  const auto [branch, where] = *lobes().begin();
  const std::size_t branches = document().branches().size();
  QTableWidget* list = window_->branchPanel()->table();
  view()->setMode(EditMode::Split);
  std::vector<QPoint> across;
  for (int d = -25; d <= 25; ++d) across.emplace_back(where.x() + d / 4, where.y() + d);
  drag(across);
  ASSERT_EQ(document().branches().size(), branches + 1) << "the lobe under the stroke is cut in two";
  EXPECT_EQ(table().rows(), branches + 1);
  EXPECT_EQ(list->rowCount(), static_cast<int>(branches + 1));
  EXPECT_EQ(document().branches().back().parent, branch);
  EXPECT_NE(document().sessionText().find("\"split\""), std::string::npos) << "the session records it";
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(document().branches().size(), branches);
  EXPECT_EQ(table().rows(), branches);
  EXPECT_EQ(list->rowCount(), static_cast<int>(branches));
}

TEST_F(Studio, OpensWithTheCommandLinesDefaultViewAndHomeGoesBackToIt) {
  // Issue 24: 30°/20° in the studio against 0°/0° in the CLI, so pixel positions read off one did
  // not carry to the other. The camera is lwv render's default (../shared/CLI.md).
  const auto& v = document().bundle().volume;
  auto sameCamera = [&] {
    const lwv::Camera a = document().camera(), b = lwv::framingCamera(v.dims, v.spacing, 0, 0, 1, false);
    return a.azimuth == b.azimuth && a.elevation == b.elevation && a.distance == b.distance && a.target == b.target &&
           a.orthographic == b.orthographic && a.fovY == b.fovY;
  };
  EXPECT_TRUE(sameCamera());
  QTest::mousePress(view(), Qt::RightButton, {}, QPoint(100, 100));
  QTest::mouseMove(view(), QPoint(160, 130));
  QTest::mouseRelease(view(), Qt::RightButton, {}, QPoint(160, 130));
  EXPECT_FALSE(sameCamera()) << "the drag turned the camera";
  QTest::keyClick(window_.get(), Qt::Key_Home);
  EXPECT_TRUE(sameCamera());
}

// ---- issue 25: patient-orientation presets, DICOM folders, drops, unsupported formats ----

namespace {

/// neghip with a sagittal patient orientation (index x along P, y along I, z along R), as a
/// sagittal DICOM series has: the presets turn and roll the camera.
std::filesystem::path sagittalBundle(const lwv::test::TempDir& dir) {
  lwv::kernel::Volume v = lwv::kernel::readVolume(kNeghip);
  v.orientation.direction = {0, 1, 0, 0, 0, -1, -1, 0, 0};
  v.orientation.patient = true;
  const auto path = dir / "sagittal.lwv";
  lwv::kernel::writeBundle(lwv::kernel::makeBundle(std::move(v), "sagittal", {8, 0.0, lwv::kernel::topology::Measure::Volume}), path);
  return path;
}

void expectSameBasis(const lwv::Camera& a, const lwv::Camera& b, const std::string& what) {
  const lwv::CameraBasis x = lwv::basisOf(a), y = lwv::basisOf(b);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(x.eye[i], y.eye[i], 1e-9) << what;
    EXPECT_NEAR(x.forward[i], y.forward[i], 1e-12) << what;
    EXPECT_NEAR(x.up[i], y.up[i], 1e-12) << what;
  }
}

/// Runs `act` on the next modal dialog (the series or raw dialog an open asks with), once shown.
void onNextDialog(std::function<void(QDialog*)> act) {
  QTimer::singleShot(0, [act] {
    for (int tries = 0; tries < 200 && !QApplication::activeModalWidget(); ++tries) QTest::qWait(10);
    auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    if (dialog) act(dialog);
  });
}

constexpr const char* kPython = "/usr/bin/python3";

bool havePydicom() { return lwv::test::runCommand(std::string(kPython) + " -c 'import pydicom, numpy'").exitCode == 0; }

/// Two series written by pydicom (tests/formats/write_dicom_series.py) into dir/dcm: "thin"
/// 20×18×12 (the largest) and "scout" 16×14×6.
void writeTwoSeries(const lwv::test::TempDir& dir) {
  lwv::test::writeFile(dir / "spec.json",
                       R"({"stray":true,"series":[{"uid":"1.2.25.60.1","description":"scout","dims":[16,14,6],"bits":8},)"
                       R"({"uid":"1.2.25.60.2","description":"thin","dims":[20,18,12],"signed":true,"intercept":-1024}]})");
  const auto r = lwv::test::runCommand(std::string(kPython) + " " + lwv::test::quoted(LWV_DICOM_WRITER) + " " +
                                       lwv::test::quoted(dir / "dcm") + " " + lwv::test::quoted(dir / "spec.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
}

}  // namespace

TEST_F(Studio, TheViewMenusPresetsShowThePatientFromEachSideAsLwvRenderDoes) {
  ASSERT_EQ(window_->presetActions().size(), 6);
  for (QAction* a : window_->presetActions()) {
    EXPECT_FALSE(a->isEnabled()) << "neghip (raw) has no patient orientation";
    EXPECT_TRUE(a->toolTip().contains("no patient orientation")) << a->toolTip().toStdString();
  }
  lwv::test::TempDir dir;
  window_->openFile(QString::fromStdString(sagittalBundle(dir).string()));
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  const auto& v = document().bundle().volume;
  const lwv::kernel::ViewPreset order[] = {lwv::kernel::ViewPreset::Anterior, lwv::kernel::ViewPreset::Posterior,
                                           lwv::kernel::ViewPreset::Left,     lwv::kernel::ViewPreset::Right,
                                           lwv::kernel::ViewPreset::Superior, lwv::kernel::ViewPreset::Inferior};
  for (int i = 0; i < 6; ++i) {
    QAction* a = window_->presetActions()[i];
    ASSERT_TRUE(a->isEnabled());
    EXPECT_EQ(a->objectName().toStdString(), std::string("view:") + lwv::kernel::toString(order[i]));
    // From a turned and zoomed view: the preset frames the volume as lwv render --view does.
    document().setView(zoomed(orbited(document().view(), 40, 10), 2.0));
    QTest::keyClick(window_.get(), static_cast<Qt::Key>(Qt::Key_1 + i), Qt::ControlModifier);  // Ctrl+1 … Ctrl+6
    const auto angles = lwv::kernel::presetAngles(v.orientation, order[i], "sagittal");
    lwv::Camera expected = lwv::framingCamera(v.dims, v.spacing, angles.azimuth, angles.elevation, 1, false);
    expected.roll = angles.roll;
    expectSameBasis(document().camera(), expected, a->objectName().toStdString());
  }
  window_->presetActions()[2]->trigger();  // left: superior (−y of the grid) at the top of the image
  EXPECT_NE(document().view().roll, 0.0) << "a lateral view of this grid needs the roll";
  const lwv::CameraBasis left = lwv::basisOf(document().camera());
  EXPECT_NEAR(left.up[1], -1.0, 1e-12);
  QTest::keyClick(window_.get(), Qt::Key_Home);
  EXPECT_EQ(document().view().roll, 0.0) << "Home is the command line's default view again";
}

TEST(StudioNavigation, DraggingARolledViewTurnsItAboutTheImagesOwnAxes) {
  // A preset's roll: a horizontal drag turns about the image's up axis (the head turns, the top
  // stays on top), a vertical one about its right axis.
  lwv::kernel::SessionView v;
  v.azimuth = -90, v.elevation = 0, v.roll = 90;
  auto basis = [](const lwv::kernel::SessionView& s) {
    lwv::Camera c;
    c.azimuth = s.azimuth, c.elevation = s.elevation, c.roll = s.roll;
    return lwv::basisOf(c);
  };
  const lwv::CameraBasis before = basis(v);
  const lwv::CameraBasis across = basis(orbited(v, 10, 0));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(across.up[i], before.up[i], 1e-9) << "the top stays on top";
  EXPECT_NEAR(lwv::dot(across.forward, before.forward), std::cos(10 * lwv::kDegToRad), 1e-9);
  const lwv::CameraBasis down = basis(orbited(v, 0, 10));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(down.right[i], before.right[i], 1e-9) << "a vertical drag keeps the right axis";
  EXPECT_NEAR(lwv::dot(down.forward, before.forward), std::cos(10 * lwv::kDegToRad), 1e-9);
  // Unrolled views orbit as before (a turntable about +y).
  lwv::kernel::SessionView plain;
  const auto turned = orbited(plain, 10, 5);
  EXPECT_EQ(turned.azimuth, 10.0);
  EXPECT_EQ(turned.elevation, 5.0);
  EXPECT_EQ(turned.roll, 0.0);
}

TEST_F(Studio, AFolderOfSeveralDicomSeriesAsksWhichOneAndOpensTheChoice) {
  if (!havePydicom()) GTEST_SKIP() << "python3-pydicom is not installed (scripts/install-deps.sh)";
  lwv::test::TempDir dir;
  writeTwoSeries(dir);
  const QString folder = QString::fromStdString((dir / "dcm").string());
  int rows = -1;
  std::string preselected;
  onNextDialog([&](QDialog* d) {
    auto* series = qobject_cast<SeriesDialog*>(d);
    if (!series) return d->reject();
    rows = series->table()->rowCount();
    preselected = series->chosenUid();
    series->table()->selectRow(1);  // the scout
    series->accept();
  });
  window_->openFile(folder);
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  EXPECT_EQ(rows, 2);
  EXPECT_EQ(preselected, "1.2.25.60.2") << "the largest, as lwv info reads without --series";
  EXPECT_EQ(document().bundle().volume.dims, (lwv::Dims{16, 14, 6}));
  EXPECT_TRUE(document().bundlePath().contains("dcm-series-1.2.25.60.1")) << document().bundlePath().toStdString();
  EXPECT_TRUE(window_->presetActions()[0]->isEnabled()) << "DICOM gives the patient orientation";
  // Cancelling the chooser opens nothing and keeps the open document.
  onNextDialog([](QDialog* d) { d->reject(); });
  window_->openFile(folder);
  EXPECT_EQ(document().bundle().volume.dims, (lwv::Dims{16, 14, 6}));
}

TEST_F(Studio, DroppingAFileOrAFolderOnTheWindowOpensIt) {
  auto drop = [this](const QList<QUrl>& urls) {
    QMimeData mime;
    mime.setUrls(urls);
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    if (!enter.isAccepted()) return false;
    QDropEvent dropped(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &dropped);
    return true;
  };
  lwv::test::TempDir dir;
  const auto sagittal = sagittalBundle(dir);
  EXPECT_FALSE(drop({QUrl::fromLocalFile(QString::fromStdString(sagittal.string())), QUrl::fromLocalFile(bundlePath())}))
      << "two files at once are not taken";
  EXPECT_FALSE(drop({QUrl("https://example.org/volume.nii")})) << "nor a remote one";
  ASSERT_TRUE(drop({QUrl::fromLocalFile(QString::fromStdString(sagittal.string()))}));
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  EXPECT_EQ(document().bundlePath().toStdString(), std::filesystem::absolute(sagittal).string());
  if (!havePydicom()) GTEST_SKIP() << "python3-pydicom is not installed: the folder drop is not tried";
  onNextDialog([](QDialog* d) { d->accept(); });  // the chooser's choice: the largest
  writeTwoSeries(dir);
  ASSERT_TRUE(drop({QUrl::fromLocalFile(QString::fromStdString((dir / "dcm").string()))}));
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  EXPECT_EQ(document().bundle().volume.dims, (lwv::Dims{20, 18, 12}));
}

TEST_F(Studio, AnUnsupportedFormatIsNamedAsSuchAndAFileOfNoKnownFormatAsksForItsGrid) {
  lwv::test::TempDir dir;
  const auto tif = dir / "stack.tif";
  lwv::test::writeFile(tif, std::string("II*\0", 4));
  const QString before = document().bundlePath();
  window_->openFile(QString::fromStdString(tif.string()));
  EXPECT_FALSE(window_->waitForLoad());
  const std::string error = window_->lastError().toStdString();
  EXPECT_NE(error.find("unsupported format: TIFF"), std::string::npos) << error;
  EXPECT_EQ(error.find(tif.string()), error.rfind(tif.string())) << "the path once: " << error;
  EXPECT_EQ(document().bundlePath(), before);
  // A name of no format lwv knows is read as raw: the studio asks for the grid (the command line's
  // "give --dims" would mean nothing here).
  lwv::test::writeFile(dir / "volume.dat", std::string(64, '\1'));
  bool askedForTheGrid = false;
  onNextDialog([&](QDialog* d) {
    askedForTheGrid = qobject_cast<RawVolumeDialog*>(d) != nullptr;
    d->reject();
  });
  window_->openFile(QString::fromStdString((dir / "volume.dat").string()));
  EXPECT_TRUE(askedForTheGrid);
  // The batch studio says it in one line, as lwv does.
  const std::string env = "QT_QPA_PLATFORM=offscreen LWV_STUDIO_AUTOSAVE_DIR=" + (dir / "autosave").string() + " ";
  const auto r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + tif.string() + " --screenshot " + (dir / "shot.png").string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.rfind("lwv-studio: " + tif.string() + ": unsupported format: TIFF (lwv reads ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(StudioSeriesDialog, ListsEverySeriesPreselectsTheLargestReadableAndRefusesABrokenOne) {
  lwv::kernel::dicom::DicomFolder folder;
  folder.folder = "/scans/ct";
  folder.skippedFiles = 2;
  lwv::kernel::dicom::DicomSeries broken, thin, scout;
  broken.uid = "1.2.3", broken.description = "tilted", broken.modality = "CT", broken.problem = "gantry tilt";
  broken.files.resize(40);
  thin.uid = "1.2.4", thin.description = "thin", thin.modality = "CT", thin.dims = {512, 512, 300};
  thin.files.resize(300);
  scout.uid = "1.2.5", scout.modality = "CT", scout.dims = {512, 512, 3};
  scout.files.resize(3);
  folder.series = {broken, thin, scout};  // as scanDicom orders them when the broken one came first
  SeriesDialog dialog(folder);
  ASSERT_EQ(dialog.table()->rowCount(), 3);
  EXPECT_EQ(dialog.chosenUid(), "1.2.4") << "the largest series that can be read";
  EXPECT_EQ(dialog.table()->item(1, 2)->text().toStdString(), "512 × 512 × 300");
  EXPECT_EQ(dialog.table()->item(1, 3)->text().toStdString(), "300");
  EXPECT_TRUE(dialog.table()->item(0, 0)->text().contains("cannot be opened: gantry tilt"));
  EXPECT_TRUE(dialog.table()->item(2, 0)->text().contains("no description"));
  QPushButton* open = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Open);
  EXPECT_TRUE(open->isEnabled());
  dialog.table()->selectRow(0);
  EXPECT_FALSE(open->isEnabled()) << "a series that cannot be read cannot be chosen";
  dialog.table()->selectRow(2);
  EXPECT_TRUE(open->isEnabled());
  EXPECT_EQ(dialog.chosenUid(), "1.2.5");
}

TEST_F(Studio, AStrokeInAPresetIsSavedWithItsRollAndReplaysInLwvApplyToTheSameTables) {
  lwv::test::TempDir dir;
  const auto sagittal = sagittalBundle(dir);
  window_->openFile(QString::fromStdString(sagittal.string()));
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  window_->presetActions()[2]->trigger();  // left: rolled
  ASSERT_NE(document().view().roll, 0.0);
  view()->refine();
  const auto found = lobes();
  ASSERT_FALSE(found.empty());
  paintBlue(found.begin()->second);
  const auto session = dir / "preset.json";
  document().saveSession(QString::fromStdString(session.string()));
  EXPECT_NE(lwv::test::readFile(session).find("\"roll\""), std::string::npos) << "the view entry keeps the roll";
  const auto dump = dir / "preset-tf.json";
  const auto r = lwv::test::runCommand(std::string(LWV_EXE) + " apply " + lwv::test::quoted(sagittal) + " --session " +
                                       lwv::test::quoted(session) + " -o " + lwv::test::quoted(dir / "preset.png") +
                                       " --dump-tf " + lwv::test::quoted(dump));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(lwv::test::readFile(dump), lwv::kernel::dumpTables(table())) << "the stroke lands where it did in the studio";
}

TEST(StudioCache, ASeriesUidFromAHostileFileStaysInTheCachesFileName) {
  const QString path = cachedBundlePath("/scans/dcm", {}, std::string("1.2/../../etc/x"));
  EXPECT_EQ(QFileInfo(path).fileName().toStdString(), "dcm-series-1.2_.._.._etc_x.lwv");
  EXPECT_EQ(cachedBundlePath("/scans/dcm", {}, std::string("1.2.840.5")).endsWith("dcm-series-1.2.840.5.lwv"), true);
}

// Issue 27 item 4: editor basics.
TEST_F(Studio, NavigateIsTheDefaultModeSoAStrayClickEditsNothing) {
  MainWindow fresh(host_);
  EXPECT_EQ(fresh.renderView()->mode(), EditMode::Navigate);
  EXPECT_EQ(view()->mode(), EditMode::Navigate) << "the fixture's window, opened without --mode";
  const auto before = table();
  const auto [branch, where] = *lobes().begin();
  QTest::mouseClick(view(), Qt::LeftButton, {}, where);
  EXPECT_TRUE(table() == before) << "a click on lobe " << branch << " in the default mode";
  EXPECT_FALSE(window_->isWindowModified());
}

TEST_F(Studio, ASpacingFromTheCommandLineIsTheOpenedVolumesAndTheRawDialogKeepsEveryDigit) {
  lwv::test::TempDir dir;  // the bundle is cached beside the volume: not in the repository's data
  const auto copy = dir / kNeghip.filename();
  std::filesystem::copy_file(kNeghip, copy);
  const QString path = QString::fromStdString(copy.string());
  window_->openFile(path, lwv::kernel::VolumeReadOptions{});  // named: no dialog
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  EXPECT_EQ(document().bundle().volume.spacing, (std::array<double, 3>{1, 1, 1}));
  window_->setSpacingOverride(std::array<double, 3>{0.5, 0.5, 1.40625});
  window_->openFile(path, lwv::kernel::VolumeReadOptions{});
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  EXPECT_EQ(document().bundle().volume.spacing, (std::array<double, 3>{0.5, 0.5, 1.40625})) << "not the bundle cached without it";
  window_->setSpacingOverride(std::nullopt);
  window_->openFile(path, lwv::kernel::VolumeReadOptions{});
  ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
  EXPECT_EQ(document().bundle().volume.spacing, (std::array<double, 3>{1, 1, 1})) << "nor the other way round";
  RawVolumeDialog dialog("volume.raw", std::array<double, 3>{1.0, 1.0, 1.40625});
  EXPECT_EQ(dialog.options().spacing->at(2), 1.40625) << "4 decimals made it 1.4062";
}

TEST_F(Studio, HelpListsTheShortcutsAndViewPanelsBringsAClosedPanelBack) {
  const auto rows = window_->keyboardShortcuts();
  const auto has = [&](const QString& action, const QString& keys) {
    for (const auto& [a, k] : rows)
      if (a == action && k == keys) return true;
    return false;
  };
  EXPECT_TRUE(has("Undo", QKeySequence(QKeySequence::fromString("Ctrl+Z")).toString(QKeySequence::NativeText)));
  EXPECT_TRUE(has("Keyboard shortcuts", "F12"));
  EXPECT_TRUE(has("Navigate", "F1")) << "the modes' toolbar too";
  EXPECT_TRUE(has("Zoom in / out", "+ / − or the mouse wheel")) << "and the view's own keys";
  QDockWidget* branches = nullptr;
  for (auto* d : window_->findChildren<QDockWidget*>())
    if (d->windowTitle() == "Branches") branches = d;
  ASSERT_NE(branches, nullptr);
  branches->close();
  ASSERT_FALSE(branches->isVisible());
  QMenu* panels = window_->menuBar()->findChild<QMenu*>("panels");
  ASSERT_NE(panels, nullptr);
  QAction* toggle = nullptr;
  for (QAction* a : panels->actions())
    if (a->text() == "Branches") toggle = a;
  ASSERT_NE(toggle, nullptr);
  toggle->trigger();
  EXPECT_TRUE(branches->isVisible());
}

TEST(StudioCommandLine, SpacingTakesThreePositiveNumbersOrIsAUsageError) {
  lwv::test::TempDir dir;
  const std::string env = "QT_QPA_PLATFORM=offscreen LWV_STUDIO_AUTOSAVE_DIR=" + (dir / "autosave").string() + " timeout 120 ";
  const std::string shot = " --screenshot " + (dir / "shot.png").string();
  const auto copy = dir / kNeghip.filename();  // the bundle is cached beside the volume: not in the repository's data
  std::filesystem::copy_file(kNeghip, copy);
  auto r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + copy.string() + " --spacing 1 1 1.40625" + shot);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  for (const std::string bad : {"1 1", "1 0 1", "1 nan 1", "1 1 x", "1 1 -2", "1 1 1e9", "1 1 1 --spacing 2 2 2", "=1"}) {
    r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + copy.string() + shot + (bad[0] == '=' ? " --spacing" : " --spacing ") + bad);
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("lwv-studio: --spacing"), std::string::npos) << r.err;
  }
}

// Issue 27 item 5: the transfer-function panel edits the selection's curve.
TEST_F(Studio, ATransferFunctionPointDraggedInThePanelIsOneUndoStepAndReplaysInLwvApplyToTheSameTables) {
  const lwv::BranchId branch = lobes().begin()->first;
  document().apply(lwv::kernel::SelectCommand{{branch}});
  TransferFunctionEditor* editor = window_->transferFunctionEditor();
  ASSERT_TRUE(QTest::qWaitFor([&] { return editor->hasHistogram(); })) << "the histograms come from their worker";
  ASSERT_EQ(editor->editedBranches(), (std::set<lwv::BranchId>{branch}));
  const std::size_t count = editor->points().points.size();
  ASSERT_GE(count, 2u);
  const std::size_t middle = count / 2;
  const QPoint from = editor->pointPosition(middle).toPoint();
  const QPoint to(from.x(), std::max(30, from.y() - 25));  // more opaque
  ASSERT_NE(from, to);
  const auto before = table();
  QTest::mousePress(editor, Qt::LeftButton, {}, from);
  QTest::mouseMove(editor, QPoint(from.x(), (from.y() + to.y()) / 2));
  EXPECT_TRUE(table() == before) << "dragging repaints the panel only";
  QTest::mouseMove(editor, to);
  QTest::mouseRelease(editor, Qt::LeftButton, {}, to);
  EXPECT_TRUE(rowChanged(before, branch));
  for (lwv::BranchId b = 0; b < before.rows(); ++b) {
    if (b != branch) {
      EXPECT_FALSE(rowChanged(before, b)) << "branch " << b << " is not selected";
    }
  }
  EXPECT_NEAR(editor->pointPosition(middle).y(), to.y(), 1.0) << "the point stays where it was dropped";
  EXPECT_NE(document().sessionText().find("\"set-tf\""), std::string::npos);
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(table() == before) << "one undo step";
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  const auto dragged = table();
  EXPECT_FALSE(dragged == before) << "redone";

  // A double-click adds a point, a right-click on it removes it: one operation each.
  const QRect plot = editor->rect().adjusted(40, 30, -20, -40);
  QPoint empty;
  for (int x = plot.left(); x < plot.right() && empty.isNull(); x += 7)
    for (int y = plot.top(); y < plot.bottom(); y += 7) {
      bool near = false;
      for (std::size_t i = 0; i < editor->points().points.size(); ++i)
        near = near || (editor->pointPosition(i) - QPointF(x, y)).manhattanLength() < 20;
      if (!near) {
        empty = QPoint(x, y);
        break;
      }
    }
  ASSERT_FALSE(empty.isNull());
  const std::size_t points = editor->points().points.size();
  QTest::mouseDClick(editor, Qt::LeftButton, {}, empty);
  ASSERT_EQ(editor->points().points.size(), points + 1);
  std::size_t added = 0;
  for (std::size_t i = 0; i < editor->points().points.size(); ++i)
    if ((editor->pointPosition(i) - QPointF(empty)).manhattanLength() < 3) added = i;
  QTest::mouseClick(editor, Qt::RightButton, {}, editor->pointPosition(added).toPoint());
  EXPECT_EQ(editor->points().points.size(), points);

  lwv::test::TempDir dir;
  const auto session = dir / "tf.json";
  document().saveSession(QString::fromStdString(session.string()));
  const auto dump = dir / "tf-tables.json";
  const auto r = lwv::test::runCommand(std::string(LWV_EXE) + " apply " + lwv::test::quoted(bundlePath().toStdString()) + " --session " +
                                       lwv::test::quoted(session) + " -o " + lwv::test::quoted(dir / "tf.png") + " --dump-tf " +
                                       lwv::test::quoted(dump));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(lwv::test::readFile(dump), lwv::kernel::dumpTables(table())) << "lwv apply gives the panel's tables";
}

// ---- issue 22: Export PNG, the recovery offer, the ghost-view window, --load-session, --mode ----

namespace {

// Answers the next modal dialog, once it shows (polled: a static dialog function opens it
// later): a file dialog with `path`, a message box with `button`.
void answerNextDialog(const QString& path, QMessageBox::StandardButton button = QMessageBox::NoButton, int tries = 100) {
  QTimer::singleShot(50, [path, button, tries] {
    QWidget* modal = QApplication::activeModalWidget();
    if (auto* files = qobject_cast<QFileDialog*>(modal)) {
      files->selectFile(path);  // the name field is what accept() reads: selectFile alone may not reach it yet
      if (auto* name = files->findChild<QLineEdit*>("fileNameEdit")) name->setText(path);
      QMetaObject::invokeMethod(files, "accept", Qt::DirectConnection);  // protected: through the slot
    } else if (auto* box = qobject_cast<QMessageBox*>(modal); box && box->button(button)) {
      box->button(button)->click();
    } else if (tries > 0) {
      answerNextDialog(path, button, tries - 1);
    }
  });
}

QAction* actionNamed(QWidget* window, const QString& name) {
  for (QAction* a : window->findChildren<QAction*>())
    if (a->text().remove('&') == name) return a;
  return nullptr;
}

}  // namespace

// Export PNG writes the view as `lwv render` draws the bundle with the same view (the studio opens
// with the command line's default camera): the same picture from another program, to within the
// 8-bit rounding of two renders. Fails when Export writes nothing, another size or another view.
TEST_F(Studio, ExportPngWritesTheViewAsLwvRenderDrawsIt) {
  const QString path = QString::fromStdString((*folder_ / "export.png").string());
  QFile::remove(path);
  QAction* exportPng = actionNamed(window_.get(), "Export PNG…");
  ASSERT_NE(exportPng, nullptr);
  answerNextDialog(path);
  exportPng->trigger();
  ASSERT_TRUE(QFile::exists(path)) << "the dialog's file is written";
  const QImage exported = QImage(path).convertToFormat(QImage::Format_RGBA8888);
  ASSERT_EQ(exported.size(), view()->size()) << "the view's size";
  const auto cli = *folder_ / "export-cli.png";
  const auto r = lwv::test::runCommand(std::string(LWV_EXE) + " render " + bundlePath().toStdString() + " -o " + cli.string() +
                                       " --width " + std::to_string(view()->width()) + " --height " + std::to_string(view()->height()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QImage rendered = QImage(QString::fromStdString(cli.string())).convertToFormat(QImage::Format_RGBA8888);
  ASSERT_EQ(rendered.size(), exported.size());
  int covered = 0, far = 0;
  for (int y = 0; y < exported.height(); ++y)
    for (int x = 0; x < exported.width(); ++x) {
      const QRgb a = exported.pixel(x, y), b = rendered.pixel(x, y);
      covered += qAlpha(a) > 0;
      far += std::abs(qAlpha(a) - qAlpha(b)) > 2 || std::abs(qGreen(a) - qGreen(b)) > 2;
    }
  EXPECT_GT(covered, 1000) << "neghip is in view";
  EXPECT_LE(far, exported.width() * exported.height() / 1000) << "the same picture as lwv render";
  EXPECT_EQ(qAlpha(exported.pixel(0, 0)), 0) << "transparent where nothing is, as lwv render";
}

// Work autosaved by a session that did not close (a crash) is offered on reopening: Yes replays it
// to the very tables the edit made, Discard drops the autosave and opens the volume as it is.
// Fails when nothing is offered (the window opened with the offer on) or the answer is ignored.
TEST_F(Studio, ReopeningOffersTheAutosavedWorkAndYesRecoversItWhileDiscardDropsIt) {
  const auto original = table();
  paintBlue(lobes().begin()->second);
  const auto edited = table();
  ASSERT_FALSE(edited == original);
  ASSERT_TRUE(QFile::exists(document().autosavePath()));
  const QString autosave = document().autosavePath();
  window_.reset();  // gone without saving, as after a crash: the autosave stays
  ASSERT_TRUE(QFile::exists(autosave));
  const auto reopen = [&](QMessageBox::StandardButton answer) {
    auto w = std::make_unique<MainWindow>(host_);
    w->setOfferRecovery(true);
    w->setPreferredRenderer("cpu");
    w->resize(1000, 640);
    w->show();
    answerNextDialog({}, answer);
    w->openFile(bundlePath());
    EXPECT_TRUE(w->waitForLoad());
    EXPECT_TRUE(QTest::qWaitFor([&] { return !w->replayTask().running() && !QApplication::activeModalWidget(); }, 60000));
    w->document().settle();
    return w;
  };
  window_ = reopen(QMessageBox::Yes);
  EXPECT_TRUE(table() == edited) << "Yes: the autosaved stroke is back";
  window_.reset();
  ASSERT_TRUE(QFile::exists(autosave)) << "recovered work is still unsaved";
  window_ = reopen(QMessageBox::Discard);
  EXPECT_TRUE(table() == original) << "Discard: the volume as it is";
  EXPECT_FALSE(QFile::exists(autosave)) << "Discard removes the autosave";
}

// An arrow over the selected lobe opens the ghost-view window: the lobe alone (the other lobes and
// the root hidden there, so its pixels are the lobe's), while the main view ghosts it; a roll-up
// closes it. Fails when the window does not open, shows everything, or stays after the roll-up.
TEST_F(Studio, AnArrowOverTheSelectionOpensTheGhostWindowWithThatLobeAloneAndRollUpClosesIt) {
  const auto found = lobes();
  ASSERT_GE(found.size(), 2u);
  const auto [lobe, where] = *found.begin();
  document().apply(lwv::kernel::SelectCommand{{lobe}});
  view()->setMode(EditMode::Sketch);
  drag(shape("arrow", where, 0.6));
  ASSERT_EQ(document().edits().sets().ghostView, (std::set<lwv::BranchId>{lobe}));
  GhostWindow* ghost = window_->ghostWindow();
  ASSERT_NE(ghost, nullptr);
  EXPECT_TRUE(QTest::qWaitFor([&] { return ghost->isVisible() && !ghost->image().isNull(); }, 10000)) << "the ghost view opens";
  // What the ghost window draws is the lobe alone: the table it renders hides everything else.
  const auto ghostTable = lwv::kernel::ghostViewTable(document().edits(), "ghost");
  for (lwv::BranchId b = 0; b < ghostTable.rows(); ++b) EXPECT_EQ(ghostTable.style(b).hidden, b != lobe) << b;
  int shown = 0;
  const QImage image = ghost->image().convertToFormat(QImage::Format_RGBA8888);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) shown += qAlpha(image.pixel(x, y)) > 0;
  EXPECT_GT(shown, 100) << "the lobe is in the ghost view";
  EXPECT_LT(shown, image.width() * image.height() / 2) << "and only the lobe, framed: not the whole volume";
  document().apply(lwv::kernel::RollUpCommand{});
  EXPECT_TRUE(QTest::qWaitFor([&] { return !ghost->isVisible(); }, 10000)) << "roll-up closes the ghost view";
  EXPECT_TRUE(document().edits().sets().ghostView.empty());
}

// The ghost view draws the 2-D widgets too, once the main view has their property (issue 26 item 3).
TEST_F(Studio, TheGhostWindowDrawsTheTwoDimensionalWidgetsOnceTheirPropertyIsComputed) {
  const auto found = lobes();
  ASSERT_FALSE(found.empty());
  const auto [lobe, where] = *found.begin();
  document().apply(lwv::kernel::SelectCommand{{lobe}});
  view()->setMode(EditMode::Sketch);
  drag(shape("arrow", where, 0.6));
  GhostWindow* ghost = window_->ghostWindow();
  ASSERT_NE(ghost, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return ghost->isVisible() && !ghost->image().isNull(); }, 10000));
  const QImage plain = ghost->image();
  lwv::kernel::SetTf2dCommand widgets;
  widgets.tf2d.property = "gradient";
  lwv::TransferWidget2D w;  // everything, opaque green: no pixel of the lobe keeps its colour
  w.color = {0.f, 1.f, 0.f};
  w.opacity = 0.9f;
  widgets.tf2d.function.widgets = {w};
  document().apply(widgets);
  ASSERT_TRUE(QTest::qWaitFor([&] { return document().widgetPropertyKey() == "gradient"; }, 30000));
  EXPECT_TRUE(QTest::qWaitFor([&] { return ghost->image() != plain; }, 10000)) << "the ghost view shows the widget";
  const QImage green = ghost->image().convertToFormat(QImage::Format_RGBA8888);
  int greener = 0, drawn = 0;
  for (int y = 0; y < green.height(); ++y)
    for (int x = 0; x < green.width(); ++x)
      if (qAlpha(green.pixel(x, y)) > 128) ++drawn, greener += qGreen(green.pixel(x, y)) > qRed(green.pixel(x, y)) + 40;
  EXPECT_GT(drawn, 100);
  EXPECT_GT(greener, drawn / 2) << "in the widget's colour";
}

// --mode's names (lwv-studio --mode NAME): each its own mode, and the toolbar shows it.
TEST_F(Studio, EachModeNameOfTheCommandLineStartsItsOwnModeAndTheToolbarShowsIt) {
  const std::pair<const char*, EditMode> names[] = {{"navigate", EditMode::Navigate}, {"paint", EditMode::Paint},
                                                    {"sketch", EditMode::Sketch},     {"annotate", EditMode::Annotate},
                                                    {"split", EditMode::Split}};
  for (const auto& [name, mode] : names) {
    const auto named = editModeNamed(name);
    ASSERT_TRUE(named.has_value()) << name;
    EXPECT_EQ(*named, mode) << name;
    window_->setMode(*named);
    EXPECT_EQ(view()->mode(), mode) << name;
    int checked = 0;
    for (QAction* a : window_->findChildren<QAction*>())
      if (a->isCheckable() && a->isChecked() && a->text().compare(QString(name), Qt::CaseInsensitive) == 0) ++checked;
    EXPECT_EQ(checked, 1) << name << ": its toolbar button is the checked one";
  }
  for (const char* other : {"Paint", "draw", "", "navigate "}) EXPECT_FALSE(editModeNamed(other).has_value()) << "'" << other << "'";
}

// lwv-studio --load-session replays the session before the screenshot: a set-tf that makes every
// branch opaque pure green turns the view green (none of neghip's default colours is). --mode
// takes the five names and refuses others in one line.
TEST(StudioCommandLine, LoadSessionReplaysBeforeTheScreenshotAndModeTakesTheFiveNames) {
  lwv::test::TempDir dir;
  const auto bundle = dir / "n.lwv";
  lwv::kernel::writeBundle(lwv::kernel::makeBundle(lwv::kernel::readVolume(kNeghip), "neghip", {8, 0.0, lwv::kernel::topology::Measure::Volume}),
                           bundle);
  lwv::test::writeFile(dir / "green.json", R"({"version":1,"operations":[{"command":"set-tf","points":[[0,0,1,0,1],[1,0,1,0,1]]}]})");
  const std::string env = "QT_QPA_PLATFORM=offscreen LWV_STUDIO_AUTOSAVE_DIR=" + (dir / "autosave").string() + " timeout 120 ";
  const auto greenPixels = [&](const std::string& flags) {
    const auto shot = dir / "shot.png";
    std::filesystem::remove(shot);
    const auto r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + bundle.string() + " --screenshot " + shot.string() + " --size 800x500 " + flags);
    EXPECT_EQ(r.exitCode, 0) << flags << "\n" << r.err;
    const QImage image = QImage(QString::fromStdString(shot.string())).convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QRgb p = image.pixel(x, y);
        n += qGreen(p) > 60 && qRed(p) * 4 < qGreen(p) && qBlue(p) * 4 < qGreen(p);
      }
    return n;
  };
  const int before = greenPixels("");
  const int after = greenPixels("--load-session " + (dir / "green.json").string());
  EXPECT_GT(after, before + 5000) << "the session's green fills the view (" << before << " green pixels without it)";
  for (const char* mode : {"navigate", "paint", "sketch", "annotate", "split"}) {
    const auto r = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + bundle.string() + " --screenshot " + (dir / "m.png").string() +
                                         " --mode " + mode);
    EXPECT_EQ(r.exitCode, 0) << mode << ": " << r.err;
  }
  const auto bad = lwv::test::runCommand(env + LWV_STUDIO_EXE + " " + bundle.string() + " --screenshot " + (dir / "m.png").string() + " --mode draw");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_EQ(bad.err, "lwv-studio: --mode must be navigate, paint, sketch, annotate or split\n");
}
