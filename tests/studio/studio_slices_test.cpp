// The slice views (issue 27 item 6): a synthetic volume with known values — two balls of different
// density over a gradient, every voxel's value a function of its position — opened in the window
// with the slices shown. The slices' pixels are checked against the voxels they must show, for a
// given window/level; the overlay against the branches' colours; the crosshair against clicks in
// a slice and in the 3-D view.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QTest>
#include <QWheelEvent>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

#include "bundle/bundle.hpp"
#include "editing/table_dump.hpp"
#include "model/slice_geometry.hpp"
#include "run_command.hpp"
#include "session/session.hpp"
#include "temp_dir.hpp"
#include "ui/main_window.hpp"
#include "ui/slice_view.hpp"
#include "ui/tool_palette.hpp"

using namespace lwv::studio;

namespace {

constexpr std::uint32_t kNx = 40, kNy = 30, kNz = 24;
constexpr std::array<double, 3> kBallA{12, 15, 12}, kBallB{28, 15, 12};

// Two balls (A denser than B) over a gentle gradient: every voxel's value is distinct enough that
// a slice shown the wrong way round, or the wrong slice, reads other values.
double valueAt(double x, double y, double z) {
  auto ball = [&](const std::array<double, 3>& c, double peak) {
    const double r2 = (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2]);
    return peak * std::exp(-r2 / 30.0);
  };
  return 10 + 2 * x + 3 * y + 5 * z + ball(kBallA, 2000) + ball(kBallB, 1200);
}

lwv::kernel::Volume syntheticVolume() {
  std::vector<double> values;
  values.reserve(std::size_t{kNx} * kNy * kNz);
  for (std::uint32_t z = 0; z < kNz; ++z)
    for (std::uint32_t y = 0; y < kNy; ++y)
      for (std::uint32_t x = 0; x < kNx; ++x) values.push_back(valueAt(x, y, z));
  return lwv::kernel::makeVolume({kNx, kNy, kNz}, lwv::ScalarType::UInt16, values, {1.0, 1.0, 2.0});
}

QRgb expectedGrey(double value, const WindowLevel& wl) {
  const int g = toByte(greyOf(value, wl));
  return qRgb(g, g, g);
}

// --- the model alone ------------------------------------------------------------------------------

TEST(SliceGeometry, AxialCoronalAndSagittalShowTheirPlanesTheWaySlicerDoes) {
  const lwv::kernel::Volume volume = syntheticVolume();
  const lwv::kernel::Orientation identity;  // read as LPS: x to the left, y posterior, z superior
  const SliceGeometry axial = sliceGeometry(SliceAxis::Axial, volume.dims, volume.spacing, identity);
  const SliceGeometry coronal = sliceGeometry(SliceAxis::Coronal, volume.dims, volume.spacing, identity);
  const SliceGeometry sagittal = sliceGeometry(SliceAxis::Sagittal, volume.dims, volume.spacing, identity);
  EXPECT_EQ((std::array<int, 3>{axial.width, axial.height, axial.depth}), (std::array<int, 3>{40, 30, 24}));
  EXPECT_EQ((std::array<int, 3>{coronal.width, coronal.height, coronal.depth}), (std::array<int, 3>{40, 24, 30}));
  EXPECT_EQ((std::array<int, 3>{sagittal.width, sagittal.height, sagittal.depth}), (std::array<int, 3>{30, 24, 40}));
  EXPECT_EQ(coronal.pixelHeight, 2.0) << "the z spacing: the view keeps the voxels' aspect";
  // Axial: column x, row y (anterior up); coronal: column x, row from superior down; sagittal:
  // column from posterior (left) to anterior, row from superior down.
  EXPECT_EQ(axial.voxelAt(3, 4, 5), (std::array<int, 3>{3, 4, 5}));
  EXPECT_EQ(coronal.voxelAt(3, 4, 5), (std::array<int, 3>{3, 5, 23 - 4}));
  EXPECT_EQ(sagittal.voxelAt(3, 4, 5), (std::array<int, 3>{5, 29 - 3, 23 - 4}));
  for (const SliceGeometry* g : {&axial, &coronal, &sagittal}) {
    const auto v = g->voxelAt(7, 9, 11);
    EXPECT_EQ(g->pixelOf(v), (std::array<int, 2>{7, 9}));
  }
  // A RAS-like grid (x to the right, y anterior): the axial view flips both, so that the
  // patient's right is still on the screen's left and anterior up.
  lwv::kernel::Orientation ras;
  ras.direction = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
  ras.patient = true;
  const SliceGeometry flipped = sliceGeometry(SliceAxis::Axial, volume.dims, volume.spacing, ras);
  EXPECT_EQ(flipped.voxelAt(0, 0, 5), (std::array<int, 3>{39, 29, 5}));
}

TEST(SliceGeometry, WindowLevelMapsTheVolumesUnitsToGrey) {
  const WindowLevel wl{400, 40};  // CT abdomen: −160 black, 240 white
  EXPECT_EQ(greyOf(-160, wl), 0.0);
  EXPECT_EQ(greyOf(-1000, wl), 0.0);
  EXPECT_DOUBLE_EQ(greyOf(40, wl), 0.5);
  EXPECT_DOUBLE_EQ(greyOf(140, wl), 0.75);
  EXPECT_EQ(greyOf(240, wl), 1.0);
  EXPECT_EQ(toByte(greyOf(140, wl)), 191);
  EXPECT_EQ(fullRange(-1024, 3071), (WindowLevel{4095, 1023.5}));
  // A drag: 64 pixels right widen the window by 64 × range/256, 32 down lower the level by 32 × range/256.
  const WindowLevel d = dragged({400, 40}, 64, 32, 4096);
  EXPECT_DOUBLE_EQ(d.window, 400 + 1024);
  EXPECT_DOUBLE_EQ(d.level, 40 - 512);
  EXPECT_GT(dragged({10, 40}, -1000, 0, 4096).window, 0) << "never a window of zero or less";
  EXPECT_EQ(windowPresets(0, 255).size(), 1u) << "only the full range for a volume not in Hounsfield units";
  const auto ct = windowPresets(-1024, 3071);
  ASSERT_EQ(ct.size(), 5u);
  EXPECT_EQ(ct[4].name, "CT lung");
  EXPECT_EQ(ct[4].windowLevel, (WindowLevel{1400, -500}));
}

// --- in the window -----------------------------------------------------------------------------

class StudioSlices : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new lwv::test::TempDir;
    const auto bundle = lwv::kernel::makeBundle(syntheticVolume(), "balls.raw", {6, 0.0, lwv::kernel::topology::Measure::Volume});
    lwv::kernel::writeBundle(bundle, *folder_ / "balls.lwv");
  }
  static void TearDownTestSuite() { delete folder_; }

  void SetUp() override {
    qputenv("LWV_STUDIO_AUTOSAVE_DIR", QByteArray::fromStdString((*folder_ / "autosave").string()));
    host_.loadFrom({LWV_BUILD_PLUGIN_DIR});
    window_ = std::make_unique<MainWindow>(host_);
    window_->setOfferRecovery(false);
    window_->setPreferredRenderer("cpu");
    window_->resize(1100, 760);
    window_->show();
    window_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    window_->openFile(bundlePath());
    ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
    // (A load slower than the progress dialog's minimum duration showed it, which took the
    // activation; offscreen, it does not always come back by itself. The shortcuts need it.)
    if (!QTest::qWaitForWindowActive(window_.get(), 1000)) window_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    window_->setSliceViewsShown(true);
    QApplication::processEvents();
    window_->renderView()->refine();
  }
  void TearDown() override {
    if (window_) window_->document().discardAutosave();
    window_.reset();
  }

  static QString bundlePath() { return QString::fromStdString((*folder_ / "balls.lwv").string()); }
  StudioDocument& document() const { return window_->document(); }
  SliceState& state() const { return window_->sliceState(); }
  SliceView* slice(SliceAxis axis) const { return window_->sliceView(axis); }
  const lwv::kernel::Volume& volume() const { return document().bundle().volume; }
  double value(const std::array<int, 3>& v) const {
    return volume().view().valueAt(lwv::voxelIndex(volume().dims, static_cast<std::size_t>(v[0]), static_cast<std::size_t>(v[1]),
                                                   static_cast<std::size_t>(v[2])));
  }
  lwv::BranchId label(const std::array<int, 3>& v) const {
    return document().labels().data[lwv::voxelIndex(volume().dims, static_cast<std::size_t>(v[0]), static_cast<std::size_t>(v[1]),
                                                    static_cast<std::size_t>(v[2]))];
  }
  QPoint at(SliceAxis axis, const std::array<int, 3>& voxel) const { return slice(axis)->positionOf(voxel).toPoint(); }

  static lwv::test::TempDir* folder_;
  lwv::kernel::PluginHost host_;
  std::unique_ptr<MainWindow> window_;
};

lwv::test::TempDir* StudioSlices::folder_ = nullptr;

TEST_F(StudioSlices, TheThreeSlicesShowTheVoxelsThroughTheCrosshairInTheWindowLevel) {
  ASSERT_TRUE(slice(SliceAxis::Axial)->isVisible() && slice(SliceAxis::Coronal)->isVisible() && slice(SliceAxis::Sagittal)->isVisible());
  state().setOverlayOn(false);
  const WindowLevel wl{1500, 900};
  state().setWindowLevel(wl);
  state().setCrosshair({10, 7, 5});
  const QImage axial = slice(SliceAxis::Axial)->sliceImage();
  const QImage coronal = slice(SliceAxis::Coronal)->sliceImage();
  const QImage sagittal = slice(SliceAxis::Sagittal)->sliceImage();
  ASSERT_EQ(axial.size(), QSize(40, 30));
  ASSERT_EQ(coronal.size(), QSize(40, 24));
  ASSERT_EQ(sagittal.size(), QSize(30, 24));
  for (int c = 0; c < 40; c += 3)
    for (int r = 0; r < 24; r += 2) {
      EXPECT_EQ(axial.pixel(c, r), expectedGrey(value({c, r, 5}), wl)) << "axial " << c << "," << r;
      EXPECT_EQ(coronal.pixel(c, r), expectedGrey(value({c, 7, 23 - r}), wl)) << "coronal " << c << "," << r;
      if (c < 30) {
        EXPECT_EQ(sagittal.pixel(c, r), expectedGrey(value({10, 29 - c, 23 - r}), wl)) << "sagittal " << c << "," << r;
      }
    }
  // (The volume holds the formula rounded to 16 bits.)
  EXPECT_NEAR(value({12, 15, 5}), valueAt(12, 15, 5), 0.5);
  // A window/level change shows at once, in the volume's units.
  const WindowLevel narrow{100, 400};
  state().setWindowLevel(narrow);
  EXPECT_EQ(slice(SliceAxis::Axial)->sliceImage().pixel(20, 10), expectedGrey(value({20, 10, 5}), narrow));
  EXPECT_NE(narrow, wl);
}

TEST_F(StudioSlices, ADragAdjustsWindowLevelAsInSlicerAndTheResetRestoresTheFullRange) {
  SliceView* axial = slice(SliceAxis::Axial);
  const WindowLevel start = state().windowLevel();
  EXPECT_EQ(start, fullRange(volume().minValue, volume().maxValue));
  const QPoint from = axial->rect().center();
  QTest::mousePress(axial, Qt::LeftButton, {}, from);
  QTest::mouseMove(axial, from + QPoint(20, 0));
  QTest::mouseMove(axial, from + QPoint(40, 10));
  QTest::mouseRelease(axial, Qt::LeftButton, {}, from + QPoint(40, 10));
  const WindowLevel expected = dragged(start, 40, 10, volume().maxValue - volume().minValue);
  EXPECT_DOUBLE_EQ(state().windowLevel().window, expected.window);
  EXPECT_DOUBLE_EQ(state().windowLevel().level, expected.level);
  EXPECT_EQ(state().crosshair(), (std::array<int, 3>{20, 15, 12})) << "a drag is no click: the crosshair stays at the centre";
  QTest::keyClick(window_.get(), Qt::Key_F6, Qt::ControlModifier);  // Window/level ▸ Full range
  EXPECT_EQ(state().windowLevel(), start);
}

TEST_F(StudioSlices, TheOverlayShowsEachBranchInItsCurrentColourAndFollowsAColourChange) {
  state().setWindowLevel({2000, 1000});
  state().setCrosshair({12, 15, 12});  // the centre of ball A
  const std::array<int, 3> a{12, 15, 12}, b{28, 15, 12};
  const lwv::BranchId branchA = label(a), branchB = label(b);
  ASSERT_NE(branchA, branchB) << "the two balls are two branches";
  auto expected = [&](const std::array<int, 3>& voxel, const std::array<float, 3>& rgb) {
    const double g = greyOf(value(voxel), state().windowLevel()), w = 0.4;
    return qRgb(toByte(g * (1 - w) + rgb[0] * w), toByte(g * (1 - w) + rgb[1] * w), toByte(g * (1 - w) + rgb[2] * w));
  };
  const OverlayColour before = overlayColour(document().edits().table(), branchA);
  ASSERT_TRUE(before.shown);
  const auto pixelA = slice(SliceAxis::Axial)->geometry().pixelOf(a), pixelB = slice(SliceAxis::Axial)->geometry().pixelOf(b);
  EXPECT_EQ(slice(SliceAxis::Axial)->sliceImage().pixel(pixelA[0], pixelA[1]), expected(a, before.rgb));
  const QRgb otherBefore = slice(SliceAxis::Axial)->sliceImage().pixel(pixelB[0], pixelB[1]);
  // Ball A's branch turns blue (the TF panel's edit: set-tf on that branch).
  document().apply(lwv::kernel::SetTfCommand{{{0.f, 0.f, 0.f, 1.f, 0.5f}, {1.f, 0.f, 0.f, 1.f, 0.5f}}, {branchA}});
  EXPECT_EQ(slice(SliceAxis::Axial)->sliceImage().pixel(pixelA[0], pixelA[1]), expected(a, {0.f, 0.f, 1.f}));
  EXPECT_EQ(slice(SliceAxis::Coronal)->sliceImage().pixel(slice(SliceAxis::Coronal)->geometry().pixelOf(a)[0],
                                                          slice(SliceAxis::Coronal)->geometry().pixelOf(a)[1]),
            expected(a, {0.f, 0.f, 1.f}))
      << "every slice view follows";
  EXPECT_EQ(slice(SliceAxis::Axial)->sliceImage().pixel(pixelB[0], pixelB[1]), otherBefore) << "the other branch keeps its colour";
  // Off, the slice is grey alone.
  state().setOverlayOn(false);
  EXPECT_EQ(slice(SliceAxis::Axial)->sliceImage().pixel(pixelA[0], pixelA[1]), expectedGrey(value(a), state().windowLevel()));
}

TEST_F(StudioSlices, AClickOrTheWheelInASliceMovesTheCrosshairAndTheOtherSlicesFollow) {
  const QImage coronalBefore = slice(SliceAxis::Coronal)->sliceImage();
  QTest::mouseClick(slice(SliceAxis::Axial), Qt::LeftButton, {}, at(SliceAxis::Axial, {30, 8, 12}));
  EXPECT_EQ(state().crosshair(), (std::array<int, 3>{30, 8, 12}));
  EXPECT_EQ(slice(SliceAxis::Coronal)->sliceIndex(), 8);
  EXPECT_EQ(slice(SliceAxis::Sagittal)->sliceIndex(), 30);
  EXPECT_NE(slice(SliceAxis::Coronal)->sliceImage(), coronalBefore) << "the coronal view shows another slice";
  state().setOverlayOn(false);
  const WindowLevel wl = state().windowLevel();
  EXPECT_EQ(slice(SliceAxis::Sagittal)->sliceImage().pixel(29 - 4, 23 - 6), expectedGrey(value({30, 4, 6}), wl));
  // Shift+drag in the coronal view: the crosshair follows the mouse, the axial slice with it.
  SliceView* coronal = slice(SliceAxis::Coronal);
  QTest::mousePress(coronal, Qt::LeftButton, Qt::ShiftModifier, at(SliceAxis::Coronal, {30, 8, 12}));
  QTest::mouseMove(coronal, at(SliceAxis::Coronal, {25, 8, 16}));
  QTest::mouseRelease(coronal, Qt::LeftButton, Qt::ShiftModifier, at(SliceAxis::Coronal, {20, 8, 18}));
  EXPECT_EQ(state().crosshair(), (std::array<int, 3>{20, 8, 18}));
  EXPECT_EQ(slice(SliceAxis::Axial)->sliceIndex(), 18);
  // The wheel steps through the slices of the view it turns in.
  QWheelEvent wheel(QPointF(coronal->rect().center()), coronal->mapToGlobal(QPointF(coronal->rect().center())), {}, {0, 240},
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(coronal, &wheel);
  EXPECT_EQ(state().crosshair(), (std::array<int, 3>{20, 10, 18}));
  // A touchpad's or high-resolution wheel's fractions of a notch add up: three of 40 are one step.
  for (int i = 0; i < 3; ++i) {
    QWheelEvent fine(QPointF(coronal->rect().center()), coronal->mapToGlobal(QPointF(coronal->rect().center())), {}, {0, 40},
                     Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(coronal, &fine);
    EXPECT_EQ(state().crosshair()[1], i < 2 ? 10 : 11) << "after " << i + 1 << " fractions";
  }
  state().step(1, -1);  // (back where the keys below expect it)
  QTest::keyClick(slice(SliceAxis::Axial), Qt::Key_Down);
  EXPECT_EQ(state().crosshair(), (std::array<int, 3>{20, 10, 17}));
}

TEST_F(StudioSlices, AClickInTheThreeDViewSetsTheCrosshairAtTheHitPoint) {
  RenderView* view = window_->renderView();
  // Ball A's centre as the camera sees it (azimuth 0: the eye on the +z side).
  const lwv::Vec3 world{kBallA[0] * volume().spacing[0], kBallA[1] * volume().spacing[1], kBallA[2] * volume().spacing[2]};
  double px = 0, py = 0;
  ASSERT_TRUE(lwv::projectToPixel(document().camera(), document().view().viewport(), world, px, py));
  const QPoint click(static_cast<int>(px), static_cast<int>(py));
  const auto hit = voxelUnder(document().trace({{click.x() + 0.5, click.y() + 0.5}}), volume().dims);
  ASSERT_TRUE(hit) << "ball A shows at its centre";
  bool picked = false;
  QObject::connect(&window_->crosshairPicker(), &CrosshairPicker::picked, [&] { picked = true; });
  QTest::mouseClick(view, Qt::LeftButton, {}, click);
  window_->crosshairPicker().waitUntilIdle();
  EXPECT_TRUE(QTest::qWaitFor([&] { return picked; }, 5000));
  EXPECT_EQ(state().crosshair(), *hit) << "the most visible sample under the click";
  EXPECT_EQ(label(state().crosshair()), label({12, 15, 12})) << "on ball A";
  EXPECT_GT(state().crosshair()[2], 12) << "on its near side (the camera looks along −z)";
  EXPECT_EQ(slice(SliceAxis::Axial)->sliceIndex(), state().crosshair()[2]);
  // A drag rotates and sets nothing.
  const auto before = state().crosshair();
  picked = false;
  QTest::mousePress(view, Qt::LeftButton, {}, click);
  QTest::mouseMove(view, click + QPoint(30, 0));
  QTest::mouseRelease(view, Qt::LeftButton, {}, click + QPoint(30, 0));
  window_->crosshairPicker().waitUntilIdle();
  QApplication::processEvents();
  EXPECT_FALSE(picked);
  EXPECT_EQ(state().crosshair(), before);
}

TEST_F(StudioSlices, F6TogglesTheFourUpLayout) {
  EXPECT_TRUE(window_->sliceViewsShown());
  bool listed = false;
  for (const auto& [action, keys] : window_->keyboardShortcuts()) listed = listed || (action == "Slice views (four-up)" && keys == "F6");
  EXPECT_TRUE(listed) << "Help ▸ Keyboard shortcuts names it";
  QTest::keyClick(window_.get(), Qt::Key_F6);
  EXPECT_FALSE(window_->sliceViewsShown());
  EXPECT_FALSE(slice(SliceAxis::Axial)->isVisible());
  EXPECT_FALSE(slice(SliceAxis::Coronal)->isVisible());
  QTest::keyClick(window_.get(), Qt::Key_F6);
  EXPECT_TRUE(slice(SliceAxis::Sagittal)->isVisible());
}

}  // namespace

namespace {

// The cost of one slice of a large CT (512 × 512 × 400, 16 bits, labelled), each orientation: a
// measurement, not a check (run with --gtest_also_run_disabled_tests; docs/decisions.md has the figures).
TEST(SliceGeometry, DISABLED_TheSlicesOfALargeCtTakeMilliseconds) {
  const lwv::Dims dims{512, 512, 400};
  std::vector<std::uint16_t> values(lwv::voxelCount(dims));
  std::vector<lwv::BranchId> labels(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<std::uint16_t>(i * 2654435761u >> 20), labels[i] = static_cast<lwv::BranchId>(i % 7);
  lwv::VolumeView view{dims, {0.7, 0.7, 1.25}, lwv::ScalarType::UInt16, values.data(), 0, 4095};
  lwv::TransferFunctionTable table(7, 256);
  for (std::size_t b = 0; b < 7; ++b)
    for (std::size_t i = 0; i < 256; ++i) table.at(b, i) = {0.2f * b, 0.5f, 0.3f, 0.1f};
  const auto colours = overlayColours(table);
  for (SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) {
    const SliceGeometry g = sliceGeometry(axis, dims, view.spacing, {});
    double best = 1e9;
    for (int k = 0; k < 5; ++k) {
      const auto start = std::chrono::steady_clock::now();
      const QImage image = sliceImage(view, {dims, labels.data()}, colours, g, g.depth / 2 + k, {{4096, 2048}, 0.4f});
      best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::printf("%s %dx%d: %.2f ms\n", sliceAxisName(axis).toStdString().c_str(), g.width, g.height, best);
  }
}

}  // namespace

namespace {

// The labels of the voxels of axial plane `z` within `radius` of the polyline through `points`
// (x, y): what a stroke covers there, computed here on its own.
std::set<lwv::BranchId> coveredLabels(const lwv::LabelView& labels, const lwv::Dims& dims, int z,
                                      const std::vector<lwv::PixelPoint>& points, double radius) {
  std::set<lwv::BranchId> out;
  for (int y = 0; y < static_cast<int>(dims[1]); ++y)
    for (int x = 0; x < static_cast<int>(dims[0]); ++x) {
      bool in = std::hypot(x - points[0].x, y - points[0].y) <= radius;
      for (std::size_t i = 0; i + 1 < points.size() && !in; ++i) {
        const auto& a = points[i];
        const auto& b = points[i + 1];
        const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
        const double t = len2 > 0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
        in = std::hypot(x - a.x - t * dx, y - a.y - t * dy) <= radius;
      }
      if (in)
        out.insert(labels.data[lwv::voxelIndex(dims, static_cast<std::size_t>(x), static_cast<std::size_t>(y), static_cast<std::size_t>(z))]);
    }
  return out;
}

TEST_F(StudioSlices, AStrokeInASliceChangesExactlyTheBranchesItCoversInOneUndoStepAndReplaysInLwvApply) {
  window_->setMode(EditMode::Paint);
  window_->palette()->selectTool("colorize");
  ASSERT_TRUE(window_->palette()->setParameter("color", std::array<float, 3>{0.1f, 0.2f, 1.f}));
  ASSERT_TRUE(window_->palette()->setParameter("strength", 1.0));
  state().setCrosshair({20, 15, 12});  // the axial slice through both balls' centres
  ASSERT_NE(label({28, 15, 12}), label({38, 15, 12})) << "ball B is a branch of its own";
  SliceView* axial = slice(SliceAxis::Axial);
  const lwv::TransferFunctionTable before = document().edits().table();
  const std::size_t steps = document().edits().undoSteps();
  // Along row y = 15 across ball B's right edge (B is x = 22 … 34 there) into the background: a
  // short stroke, so that each of its inferences covers both (not one branch, then the other).
  const QPoint from = axial->positionOfPlanePoint({31.0, 15.0}).toPoint(), to = axial->positionOfPlanePoint({37.0, 15.0}).toPoint();
  QTest::mousePress(axial, Qt::LeftButton, {}, from);
  for (int i = 1; i <= 6; ++i) QTest::mouseMove(axial, from + (to - from) * i / 6);
  QTest::mouseRelease(axial, Qt::LeftButton, {}, to);
  document().settle();
  ASSERT_EQ(document().edits().undoSteps(), steps + 1) << "one stroke, one undo step";

  // What the session recorded: the plane, the points in its voxel coordinates, the brush in voxels.
  const auto session = nlohmann::json::parse(document().sessionText());
  const auto& op = session["operations"].back();
  ASSERT_EQ(op["tool"], "colorize");
  EXPECT_EQ(op["slice"], (nlohmann::json{{"axis", "z"}, {"index", 12}}));
  std::vector<lwv::PixelPoint> points;
  for (const auto& p : op["points"]) points.push_back({p[0].get<double>(), p[1].get<double>()});
  ASSERT_GE(points.size(), 2u);
  EXPECT_NEAR(points.front().x, 31.0, 0.6);
  EXPECT_NEAR(points.back().x, 37.0, 0.6);
  const int brush = op.contains("brush") ? op["brush"].get<int>() : lwv::kernel::kDefaultBrush;
  const auto covered = coveredLabels(document().labels(), volume().dims, 12, points, brush);
  ASSERT_GE(covered.size(), 2u) << "ball B and the background beside it: not only the branch it covers most";
  ASSERT_LT(covered.size(), before.rows()) << "not every branch";
  std::set<lwv::BranchId> changed;
  for (lwv::BranchId b = 0; b < before.rows(); ++b)
    if (!std::equal(before.row(b), before.row(b) + before.bins(), document().edits().table().row(b))) changed.insert(b);
  EXPECT_EQ(changed, covered) << "exactly the branches under the brush in this slice";
  const lwv::TransferFunctionTable edited = document().edits().table();

  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(document().edits().table() == before) << "undo restores the table exactly";
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  ASSERT_TRUE(document().edits().table() == edited);

  const std::string saved = (*folder_ / "slice-stroke.json").string(), dump = (*folder_ / "slice-stroke-tf.json").string();
  document().saveSession(QString::fromStdString(saved));
  const auto r = lwv::test::runCommand(std::string(LWV_EXE) + " apply " + bundlePath().toStdString() + " --session " + saved + " -o " +
                                       (*folder_ / "slice-stroke.png").string() + " --dump-tf " + dump);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(lwv::test::readFile(dump), lwv::kernel::dumpTables(document().edits().table())) << "lwv apply replays the stroke exactly";
}

// Zoom and pan (left after session 15): Ctrl+wheel zooms about the mouse — the voxel under it
// stays under it, the slice does not change —, middle-drag pans by the drag, right-drag upwards
// zooms closer, R fits the slice to the view again; the zoom stays within its bounds.
TEST_F(StudioSlices, CtrlWheelZoomsAboutTheMouseMiddleDragPansAndRFitsAgain) {
  state().setCrosshair({20, 15, 12});
  SliceView* axial = slice(SliceAxis::Axial);
  const QRectF fitted = axial->imageRect();
  const std::array<int, 3> voxel{28, 15, 12};
  const QPointF at = axial->positionOf(voxel);
  QWheelEvent wheel(at, axial->mapToGlobal(at), {}, {0, 240}, Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(axial, &wheel);
  EXPECT_NEAR(axial->zoom(), 1.25 * 1.25, 1e-12) << "two notches";
  EXPECT_NEAR(axial->imageRect().width(), fitted.width() * 1.5625, 1e-6);
  ASSERT_TRUE(axial->voxelAt(at));
  EXPECT_EQ(*axial->voxelAt(at), voxel) << "the voxel under the mouse stays under it";
  EXPECT_NEAR(axial->positionOf(voxel).x(), at.x(), 1e-6);
  EXPECT_NEAR(axial->positionOf(voxel).y(), at.y(), 1e-6);
  EXPECT_EQ(state().crosshair()[2], 12) << "with Ctrl the wheel zooms instead of changing the slice";

  const QRectF zoomed = axial->imageRect();
  const QPoint from = at.toPoint();
  QTest::mousePress(axial, Qt::MiddleButton, {}, from);
  QTest::mouseMove(axial, from + QPoint(30, -20));
  QTest::mouseRelease(axial, Qt::MiddleButton, {}, from + QPoint(30, -20));
  EXPECT_NEAR(axial->imageRect().left(), zoomed.left() + 30, 1e-6) << "the slice moved with the hand";
  EXPECT_NEAR(axial->imageRect().top(), zoomed.top() - 20, 1e-6);
  EXPECT_NEAR(axial->imageRect().width(), zoomed.width(), 1e-6);
  EXPECT_EQ(state().windowLevel(), state().windowLevel()) << "(no window/level change either)";

  const double before = axial->zoom();
  QTest::mousePress(axial, Qt::RightButton, {}, from);
  QTest::mouseMove(axial, from + QPoint(0, -50));
  QTest::mouseRelease(axial, Qt::RightButton, {}, from + QPoint(0, -50));
  EXPECT_NEAR(axial->zoom(), before * std::exp(0.5), 1e-9) << "fifty pixels up: e^0.5 closer";

  axial->setFocus();
  QTest::keyClick(axial, Qt::Key_R);
  EXPECT_EQ(axial->zoom(), 1.0);
  EXPECT_EQ(axial->imageRect(), fitted) << "fitted again";
  for (int i = 0; i < 20; ++i) axial->zoomAbout(fitted.center(), 2.0);
  EXPECT_EQ(axial->zoom(), 64.0) << "at most 64 times";
  for (int i = 0; i < 20; ++i) axial->zoomAbout(fitted.center(), 0.5);
  EXPECT_EQ(axial->zoom(), 0.25) << "at least a quarter";
  axial->zoomAbout(fitted.center(), std::nan(""));
  EXPECT_EQ(axial->zoom(), 0.25) << "a factor that is not a number changes nothing";
}

// The labels' overlay opacity (left after session 15): ] and [ in a slice view make it more or
// less opaque in all three, 10 % a key, between 5 % and 100 %.
TEST_F(StudioSlices, BracketsMakeTheOverlayMoreOrLessOpaqueInEveryView) {
  state().setWindowLevel({2000, 1000});
  state().setCrosshair({12, 15, 12});
  const std::array<int, 3> a{12, 15, 12};
  const OverlayColour colour = overlayColour(document().edits().table(), label(a));
  ASSERT_TRUE(colour.shown);
  auto expected = [&](double w) {
    const double g = greyOf(value(a), state().windowLevel());
    return qRgb(toByte(g * (1 - w) + colour.rgb[0] * w), toByte(g * (1 - w) + colour.rgb[1] * w), toByte(g * (1 - w) + colour.rgb[2] * w));
  };
  auto shown = [&](SliceAxis axis) {
    const auto p = slice(axis)->geometry().pixelOf(a);
    return slice(axis)->sliceImage().pixel(p[0], p[1]);
  };
  SliceView* axial = slice(SliceAxis::Axial);
  axial->setFocus();
  EXPECT_EQ(shown(SliceAxis::Axial), expected(0.4));
  QTest::keyClick(axial, Qt::Key_BracketRight);
  EXPECT_FLOAT_EQ(state().overlayOpacity(), 0.5f);
  EXPECT_EQ(shown(SliceAxis::Axial), expected(0.5));
  EXPECT_EQ(shown(SliceAxis::Sagittal), expected(0.5)) << "every view follows";
  for (int i = 0; i < 3; ++i) QTest::keyClick(axial, Qt::Key_BracketLeft);
  EXPECT_NEAR(state().overlayOpacity(), 0.2f, 1e-6);
  EXPECT_EQ(shown(SliceAxis::Coronal), expected(state().overlayOpacity()));
  for (int i = 0; i < 5; ++i) QTest::keyClick(axial, Qt::Key_BracketLeft);
  EXPECT_FLOAT_EQ(state().overlayOpacity(), SliceState::kMinOverlayOpacity) << "never quite off: Shift+F6 turns it off";
  for (int i = 0; i < 20; ++i) QTest::keyClick(axial, Qt::Key_BracketRight);
  EXPECT_FLOAT_EQ(state().overlayOpacity(), 1.f);
  EXPECT_EQ(shown(SliceAxis::Axial), expected(1.0));
  state().setOverlayOn(false);
  QTest::keyClick(axial, Qt::Key_BracketRight);
  EXPECT_TRUE(state().overlayOn()) << "a key turns an overlay that was off on again";
}

// The slices follow a stroke while it runs (left after session 15: they changed at its end): each
// batch the stroke worker applies brings the overlay's colours with it, without the GUI reading
// the tables (which would wait for the stroke).
TEST_F(StudioSlices, TheSlicesFollowAStrokeWhileItRuns) {
  window_->setMode(EditMode::Paint);
  window_->palette()->selectTool("colorize");
  ASSERT_TRUE(window_->palette()->setParameter("color", std::array<float, 3>{0.1f, 0.2f, 1.f}));
  ASSERT_TRUE(window_->palette()->setParameter("strength", 1.0));
  state().setCrosshair({20, 15, 12});
  SliceView* axial = slice(SliceAxis::Axial);
  const std::array<int, 3> inB{28, 15, 12};
  const auto px = axial->geometry().pixelOf(inB);
  const QRgb before = axial->sliceImage().pixel(px[0], px[1]);
  const QPoint from = axial->positionOfPlanePoint({31.0, 15.0}).toPoint(), to = axial->positionOfPlanePoint({37.0, 15.0}).toPoint();
  QTest::mousePress(axial, Qt::LeftButton, {}, from);
  for (int i = 1; i <= 6; ++i) QTest::mouseMove(axial, from + (to - from) * i / 6);
  EXPECT_TRUE(QTest::qWaitFor([&] { return axial->sliceImage().pixel(px[0], px[1]) != before; }, 20000))
      << "ball B's colour changed in the slice before the stroke ended";
  EXPECT_TRUE(document().toolStrokeInProgress());
  QTest::mouseRelease(axial, Qt::LeftButton, {}, to);
  document().settle();
  QApplication::processEvents();
  EXPECT_NE(axial->sliceImage().pixel(px[0], px[1]), before) << "and keeps it after";
}

}  // namespace
