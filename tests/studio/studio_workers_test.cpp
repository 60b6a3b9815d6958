// lwv-studio's work off the GUI thread (issue 27 items 1 and 2), against the "slow" test renderer
// (tests/fixtures/plugins/slow_renderer.cpp: the CPU renderer after a sleep, logging on which
// thread each call ran). The assertions are on what was recorded and in which order — the points
// of a stroke, which thread rendered, which frame was dropped — never on how long anything took.
#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QProgressDialog>
#include <QPushButton>
#include <QTest>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <thread>
#include <mutex>
#include <condition_variable>
#include <sstream>

#include "bundle/bundle.hpp"
#include "editing/table_dump.hpp"
#include "core/io/volume_reader.hpp"
#include "model/render_worker.hpp"
#include "model/view_navigation.hpp"
#include "session/session.hpp"
#include "temp_dir.hpp"
#include "ui/image_convert.hpp"
#include "ui/main_window.hpp"
#include "ui/tool_palette.hpp"

using namespace lwv::studio;

namespace {

const std::filesystem::path kNeghip = std::filesystem::path(LWV_PROJECT_DATA_DIR) / "neghip_64x64x64_uint8.raw.gz";

class StudioWorkers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new lwv::test::TempDir;
    const auto bundle = lwv::kernel::makeBundle(lwv::kernel::readVolume(kNeghip), "neghip_64x64x64_uint8.raw.gz",
                                                {8, 0.0, lwv::kernel::topology::Measure::Volume});
    lwv::kernel::writeBundle(bundle, *folder_ / "neghip.lwv");
  }
  static void TearDownTestSuite() { delete folder_; }

  void SetUp() override {
    slow(0);
    log_ = *folder_ / ("calls-" + std::to_string(++serial_) + ".log");
    qputenv("LWV_SLOW_RENDERER_LOG", QByteArray::fromStdString(log_.string()));
    qputenv("LWV_STUDIO_AUTOSAVE_DIR", QByteArray::fromStdString((*folder_ / "autosave").string()));
    host_.loadFrom({LWV_BUILD_PLUGIN_DIR, LWV_SLOW_RENDERER_DIR});
    window_ = std::make_unique<MainWindow>(host_);
    window_->setOfferRecovery(false);
    window_->setPreferredRenderer("slow");
    window_->resize(1000, 640);
    window_->show();
    window_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get())) << "shortcuts need the active window";
    window_->openFile(QString::fromStdString((*folder_ / "neghip.lwv").string()));
    ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
    ASSERT_EQ(document().rendererName(), "slow");
    view()->refine();
  }
  void TearDown() override {
    slow(0);
    if (window_) window_->document().discardAutosave();
    window_.reset();
  }

  static void slow(int milliseconds) { qputenv("LWV_SLOW_RENDERER_MS", QByteArray::number(milliseconds)); }
  RenderView* view() const { return window_->renderView(); }
  StudioDocument& document() const { return window_->document(); }

  /// The renderer's calls logged since the test began: "render worker done", "trace main done"...
  std::vector<std::string> calls() const {
    std::vector<std::string> out;
    std::ifstream in(log_);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
  void clearCalls() const { std::ofstream(log_, std::ios::trunc); }
  static bool onGuiThread(const std::string& call) { return call.find(" main ") != std::string::npos; }

  /// A 10-pixel colorize stroke from `start` on this view's full frame (refined first): the first
  /// renderer call logged once its first points were applied, if any. The stroke is finished.
  std::optional<std::string> firstRendererCallOfAStrokeAt(const QPoint& start) {
    window_->setMode(EditMode::Paint);
    window_->palette()->selectTool("colorize");
    view()->refine();  // this view's full frame on screen
    clearCalls();
    QTest::mousePress(view(), Qt::LeftButton, {}, start, 5);
    QTest::mouseMove(view(), start + QPoint(10, 0), 5);
    document().settle();
    const auto log = calls();
    QTest::mouseRelease(view(), Qt::LeftButton, {}, start + QPoint(10, 0), 5);
    document().settle();
    if (log.empty()) return std::nullopt;
    return log.front();
  }

  /// The pixel where a branch other than the root is most visible.
  QPoint lobe() {
    std::vector<lwv::PixelPoint> grid;
    for (int y = 8; y < view()->height(); y += 8)
      for (int x = 8; x < view()->width(); x += 8) grid.push_back({x + 0.5, y + 0.5});
    const auto traces = document().trace(grid);
    float best = 0.f;
    QPoint where;
    for (std::size_t i = 0; i < traces.size(); ++i) {
      std::map<lwv::BranchId, float> visibility;
      for (const auto& s : traces[i].samples) visibility[s.branch] += s.visibility;
      for (auto [b, v] : visibility)
        if (b != 0 && v > best) best = v, where = QPoint(static_cast<int>(grid[i].x), static_cast<int>(grid[i].y));
    }
    return where;
  }

  static lwv::test::TempDir* folder_;
  static int serial_;
  std::filesystem::path log_;
  lwv::kernel::PluginHost host_;
  std::unique_ptr<MainWindow> window_;
};

lwv::test::TempDir* StudioWorkers::folder_ = nullptr;
int StudioWorkers::serial_ = 0;

}  // namespace

// Item 1: the path is what the hand drew. Moves 5 ms apart while every renderer call sleeps: each
// move is recorded the moment it comes (position and timestamp), the brush is where the hand is,
// the GUI thread hands the points over without calling the renderer, and the stroke the session
// records has every point. (The old studio fed each point to the tool on the GUI thread: its
// traces and frames ran there while the moves waited.)
TEST_F(StudioWorkers, AStrokeAt5msPerMoveWhileTheRendererSleepsKeepsEveryPointOffTheGuiThread) {
  const QPoint start = lobe();
  ASSERT_FALSE(start.isNull()) << "a lobe is visible";
  window_->setMode(EditMode::Paint);
  window_->palette()->selectTool("colorize");
  std::vector<QPoint> hand;
  const int left = std::clamp(start.x() - 24, 2, view()->width() - 50);
  for (int i = 0; i < 24; ++i) hand.emplace_back(left + 2 * i, start.y() + (i % 2));
  slow(20);
  clearCalls();
  QTest::mousePress(view(), Qt::LeftButton, {}, hand.front(), 5);
  for (std::size_t i = 1; i < hand.size(); ++i) {
    QTest::mouseMove(view(), hand[i], 5);
    EXPECT_EQ(view()->brushCentre(), QPointF(hand[i])) << "the brush follows the hand, move " << i;
    QTest::qWait(5);  // the hand's pace: the event loop runs (frames arrive) between moves
  }
  QTest::mouseRelease(view(), Qt::LeftButton, {}, hand.back(), 5);
  const auto guiCalls = calls();  // before settling: what ran while the hand moved
  document().settle();

  const auto& path = view()->handPath().points();
  ASSERT_EQ(path.size(), hand.size()) << "every move recorded";
  for (std::size_t i = 0; i < hand.size(); ++i) {
    EXPECT_EQ(path[i].x, hand[i].x()) << i;
    EXPECT_EQ(path[i].y, hand[i].y()) << i;
    if (i > 0) {
      EXPECT_EQ(path[i].timestampMs - path[i - 1].timestampMs, 5u) << "timestamps kept, move " << i;
    }
  }
  for (const auto& call : guiCalls) EXPECT_FALSE(onGuiThread(call)) << "the GUI thread called the renderer: " << call;
  EXPECT_LT(document().strokeBatches(), hand.size()) << "points that came while the worker was busy went as one batch";

  const auto session = lwv::kernel::parseSession(document().sessionText(), "the session", host_, document().view().viewport());
  ASSERT_FALSE(session.operations.empty());
  ASSERT_TRUE(std::holds_alternative<lwv::kernel::ToolOperation>(session.operations.back()));
  const auto& stroke = std::get<lwv::kernel::ToolOperation>(session.operations.back());
  ASSERT_EQ(stroke.points.size(), hand.size()) << "the recorded stroke has every point of the hand";
  for (std::size_t i = 0; i < hand.size(); ++i) {
    EXPECT_EQ(stroke.points[i].x, hand[i].x()) << i;
    EXPECT_EQ(stroke.points[i].y, hand[i].y()) << i;
  }
}

// Item 3: a stroke begins on the frame the view shows. With the view's full frame current, the
// stroke's inference seeds on it and the renderer is not asked to draw it again (on the chest with
// the CPU renderer that was a second before the first point could act).
TEST_F(StudioWorkers, AStrokeBeginsOnTheFrameTheViewShowsWithoutRenderingItAgain) {
  const QPoint start = lobe();
  ASSERT_FALSE(start.isNull()) << "a lobe is visible";
  const auto first = firstRendererCallOfAStrokeAt(start);
  ASSERT_TRUE(first) << "the stroke traced its seeds";
  EXPECT_EQ(first->rfind("trace ", 0), 0u) << "the stroke's first call is its inference, not a frame: " << *first;
  EXPECT_EQ(document().edits().undoSteps(), 1u);
}

// The same after a session was loaded: the replay's renderer, made on the replay's worker, keeps
// the view's full frames too (it did not: every stroke after a Load session rendered again).
TEST_F(StudioWorkers, AfterALoadedSessionAStrokeStillBeginsOnTheFrameTheViewShows) {
  const QPoint start = lobe();
  ASSERT_FALSE(start.isNull()) << "a lobe is visible";
  lwv::kernel::SelectCommand select;
  select.branches = {1};
  document().apply(select);
  const QString session = QString::fromStdString((*folder_ / "one-selection.json").string());
  document().saveSession(session);
  window_->loadSession(session);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !window_->replayTask().running(); }, 60000));
  const auto first = firstRendererCallOfAStrokeAt(start);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->rfind("trace ", 0), 0u) << "the stroke's first call is its inference, not a frame: " << *first;
}

// Item 2: the selection's outline (32 000 rays at this size) is traced on a worker once the view
// is still, never on the GUI thread, and shows when it is ready. It was traced on the GUI thread
// after every full frame: a quarter of a second on the chest with the CPU renderer.
TEST_F(StudioWorkers, TheSelectionsOutlineIsTracedOffTheGuiThread) {
  lwv::kernel::SelectCommand select;
  for (std::size_t b = 1; b < document().edits().table().rows(); ++b) select.branches.insert(static_cast<lwv::BranchId>(b));
  slow(20);
  clearCalls();
  document().apply(select);  // the view refines once still, then outlines the selection
  ASSERT_TRUE(QTest::qWaitFor([&] { return !view()->outline().empty(); }, 30000)) << "the outline arrived";
  const auto log = calls();
  const auto traced = std::count_if(log.begin(), log.end(), [](const std::string& c) { return c.rfind("trace ", 0) == 0; });
  EXPECT_GE(traced, 1) << "the outline was traced";
  for (const auto& call : log) EXPECT_FALSE(onGuiThread(call)) << "the GUI thread called the renderer: " << call;
}

// A preempted frame that the renderer finished anyway (the CUDA renderer does not read the cancel
// flag: its kernel is one launch) was shown; it is not rendered a second time after the batch that
// preempted it — which, for every batch of a stroke, doubled the frames the GPU machine rendered
// and delayed the one showing the batch.
TEST(RenderWorkerAlone, AFramePreemptedButFinishedIsNotRenderedAgain) {
  std::mutex mutex;
  std::condition_variable cv;
  bool started = false, preempted = false;
  RenderWorker worker([&](const FrameRequest&, const std::atomic<bool>&, lwv::RenderStats&) {
    std::unique_lock lock(mutex);
    started = true;
    cv.notify_all();
    cv.wait(lock, [&] { return preempted; });  // finishes whatever the flag says
    return lwv::Image(4, 4);
  });
  worker.request(FrameRequest{});
  {
    std::unique_lock lock(mutex);
    cv.wait(lock, [&] { return started; });
  }
  worker.preempt();
  {
    std::lock_guard lock(mutex);
    preempted = true;
  }
  cv.notify_all();
  const auto last = worker.waitUntilIdle();
  ASSERT_TRUE(last.has_value()) << "the frame was shown";
  EXPECT_EQ(worker.renderedFrames(), 1u) << "and not rendered again";
  EXPECT_EQ(worker.cancelledFrames(), 0u);
}

// One that was cancelled is rendered again (nothing newer asked for): the view still needs it.
TEST(RenderWorkerAlone, AFramePreemptedAndCancelledIsRenderedAgain) {
  std::atomic<int> calls{0};
  std::mutex mutex;
  std::condition_variable cv;
  bool started = false;
  RenderWorker worker([&](const FrameRequest&, const std::atomic<bool>& cancel, lwv::RenderStats&) {
    if (calls++ == 0) {
      {
        std::lock_guard lock(mutex);
        started = true;
      }
      cv.notify_all();
      while (!cancel.load()) std::this_thread::yield();
      return lwv::Image();  // cancelled
    }
    return lwv::Image(4, 4);
  });
  worker.request(FrameRequest{});
  {
    std::unique_lock lock(mutex);
    cv.wait(lock, [&] { return started; });
  }
  worker.preempt();
  const auto last = worker.waitUntilIdle();
  ASSERT_TRUE(last.has_value()) << "rendered again, and shown";
  EXPECT_EQ(worker.renderedFrames(), 2u);
  EXPECT_EQ(worker.cancelledFrames(), 1u);
}

// Switching the renderer mid-stroke (the View menu, a failed CUDA start) ends the stroke first:
// the stroke held the renderer it began with, which the switch destroys (a use after free before,
// which the sanitizer stage sees). The stroke is cancelled, the tables are as before the press,
// and the moves after the switch do nothing.
TEST_F(StudioWorkers, SwitchingTheRendererDuringAStrokeCancelsTheStrokeFirst) {
  const QPoint start = lobe();
  ASSERT_FALSE(start.isNull()) << "a lobe is visible";
  window_->setMode(EditMode::Paint);
  window_->palette()->selectTool("colorize");
  const std::string before = lwv::kernel::dumpTables(document().edits().table(), document().edits().widgets2D());
  const std::size_t steps = document().edits().undoSteps();
  QTest::mousePress(view(), Qt::LeftButton, {}, start, 5);
  for (int i = 1; i <= 6; ++i) QTest::mouseMove(view(), start + QPoint(2 * i, 0), 5);
  document().settle();  // the stroke has begun on the worker, with the renderer of the moment
  document().setRenderer("slow");
  for (int i = 7; i <= 12; ++i) QTest::mouseMove(view(), start + QPoint(2 * i, 0), 5);
  QTest::mouseRelease(view(), Qt::LeftButton, {}, start + QPoint(24, 0), 5);
  document().settle();
  EXPECT_EQ(document().rendererName(), "slow");
  EXPECT_EQ(document().edits().undoSteps(), steps) << "the cancelled stroke is no undo step";
  EXPECT_EQ(lwv::kernel::dumpTables(document().edits().table(), document().edits().widgets2D()), before);
  view()->refine();  // and the new renderer draws
}

// Item 2: a camera move while a full frame renders cancels that frame (the renderer's cooperative
// cancel) and the frame shown is the new view's.
TEST_F(StudioWorkers, ACameraMoveDuringAFrameCancelsItAndTheNewViewIsShown) {
  slow(400);
  clearCalls();
  const std::size_t cancelledBefore = view()->renderWorker().cancelledFrames();
  const auto first = orbited(document().view(), 30, 0), second = orbited(document().view(), 60, 10);
  document().setView(first);  // a coarse frame, then the full one, on the worker
  ASSERT_TRUE(QTest::qWaitFor([&] { return calls().size() >= 3; }, 30000)) << "the first view's full frame started";
  document().setView(second);  // while the first one sleeps in its slabs
  const auto last = view()->renderWorker().waitUntilIdle();
  QCoreApplication::processEvents();  // the finished frame's queued delivery
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(view()->renderWorker().cancelledFrames(), cancelledBefore + 1) << "the first view's frame was dropped in flight";
  EXPECT_EQ(calls(), (std::vector<std::string>{"render worker begin", "render worker done",        // first: coarse
                                               "render worker begin", "render worker cancelled",   // first: full
                                               "render worker begin", "render worker done",        // second: coarse
                                               "render worker begin", "render worker done"}));     // second: full
  EXPECT_EQ(view()->shownFrameId(), last->id) << "the frame on screen is the newest";
  slow(0);
  ASSERT_TRUE(document().view() == second);
  EXPECT_TRUE(last->image == toQImage(document().render(1.0))) << "and it shows the second view";
}

// Item 2: a one-shot operation on the GUI thread (here a selection; sketches, undo, the outline's
// traces and opening a file alike) does not wait for a full frame in flight: the frame gives way
// at its next slab and is rendered again after. Before, the GUI thread waited for the whole frame
// (1.9–4.3 s on the chest with the CPU renderer).
TEST_F(StudioWorkers, AnOperationDuringAFullFrameDoesNotWaitForItsEnd) {
  slow(3000);
  clearCalls();
  document().setView(orbited(document().view(), 30, 0));  // a coarse frame, then the full one
  ASSERT_TRUE(QTest::qWaitFor([&] { return calls().size() >= 3; }, 30000)) << "the full frame started";
  lwv::kernel::SelectCommand select;
  select.branches = {1};
  document().apply(select);
  const auto whenApplied = calls();
  ASSERT_GE(whenApplied.size(), 4u);
  EXPECT_EQ((std::vector<std::string>(whenApplied.begin(), whenApplied.begin() + 4)),
            (std::vector<std::string>{"render worker begin", "render worker done",           // coarse
                                      "render worker begin", "render worker cancelled"}))  // full: gave way
      << "the full frame ran to its end before the operation could take the engine";
  slow(0);
  view()->renderWorker().waitUntilIdle();
  QCoreApplication::processEvents();
  const auto all = calls();
  EXPECT_NE(std::find(all.begin() + 4, all.end(), "render worker done"), all.end()) << "and the view rendered again after the operation";
  EXPECT_EQ(document().edits().sets().selection, (std::set<lwv::BranchId>{1}));
}

// Item 2: closing the window while a frame renders cancels it and stops the worker.
TEST_F(StudioWorkers, ClosingTheWindowDuringAFrameCancelsItAndStopsTheWorker) {
  slow(2000);
  clearCalls();
  document().setView(orbited(document().view(), 45, 0));
  ASSERT_TRUE(QTest::qWaitFor([&] { return calls().size() >= 3; }, 30000)) << "the full frame started (after the coarse one)";
  ASSERT_TRUE(window_->close());
  view()->renderWorker().waitUntilIdle();  // returns: the worker stopped
  EXPECT_EQ(calls(), (std::vector<std::string>{"render worker begin", "render worker done", "render worker begin",
                                               "render worker cancelled"}))
      << "the frame in flight stopped at its next slab";
  document().setView(orbited(document().view(), 90, 0));  // a closed window renders nothing more
  EXPECT_EQ(calls().size(), 4u);
}

// Item 2: File ▸ Load session replays on a worker with progress; Cancel leaves the document as it was.
TEST_F(StudioWorkers, LoadingASessionRunsOnAWorkerAndCancelChangesNothing) {
  window_->setMode(EditMode::Paint);
  window_->palette()->selectTool("colorize");
  const QPoint where = lobe();
  for (int k = 0; k < 6; ++k) {
    QTest::mousePress(view(), Qt::LeftButton, {}, where + QPoint(-6, k));
    for (int i = -5; i <= 6; ++i) QTest::mouseMove(view(), where + QPoint(i, k));
    QTest::mouseRelease(view(), Qt::LeftButton, {}, where + QPoint(6, k));
  }
  const QString session = QString::fromStdString((*folder_ / "six-strokes.json").string());
  document().saveSession(session);
  int undone = 0;
  for (; document().edits().canUndo() && undone < 10; ++undone) QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(undone, 6) << "one undo step per stroke";
  const auto before = document().edits().table();
  ASSERT_FALSE(document().edits().canUndo()) << "undone back to the start";

  slow(40);
  clearCalls();
  window_->loadSession(session);
  ASSERT_TRUE(window_->replayTask().running()) << "the replay runs on its worker: loadSession returned at once";
  auto* progress = window_->findChild<QProgressDialog*>();
  ASSERT_NE(progress, nullptr) << "a progress dialog with Cancel";
  ASSERT_TRUE(QTest::qWaitFor([&] { return progress->value() >= 1 || !window_->replayTask().running(); }, 60000));
  auto* cancel = progress->findChild<QPushButton*>();
  ASSERT_NE(cancel, nullptr);
  cancel->click();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !window_->replayTask().running(); }, 60000));
  EXPECT_TRUE(document().edits().table() == before) << "a cancelled load changes nothing";
  for (const auto& call : calls())
    if (call.rfind("trace", 0) == 0) {
      EXPECT_FALSE(onGuiThread(call)) << "the replay's inference ran on the GUI thread";
    }

  slow(0);  // and loaded to the end, it is the session
  window_->loadSession(session);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !window_->replayTask().running(); }, 60000));
  EXPECT_FALSE(document().edits().table() == before) << window_->lastError().toStdString();
  EXPECT_FALSE(document().isModified()) << "the document is the session file just loaded";
}
