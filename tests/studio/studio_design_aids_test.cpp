// The studio's design aids (issue 26 item 3): the design gallery's method switch, and the 2-D
// histogram panel — the IS / IGM spaces as `lwv histogram2d` counts them, log-scaled, the border
// voxels left out, masked by the selection — with 2-D widgets drawn and edited in it, each edit a
// session operation that `lwv apply` replays to the same tables; lit-sphere styles set in the
// style panel.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QTest>
#include <QToolButton>

#include <nlohmann/json.hpp>

#include "bundle/bundle.hpp"
#include "editing/gallery/reveal.hpp"
#include "core/io/volume_reader.hpp"
#include "run_command.hpp"
#include "render/transfer_function_2d_spec.hpp"
#include "render/transfer_function_spec.hpp"
#include "session/editing_session.hpp"
#include "session/session.hpp"
#include "temp_dir.hpp"
#include "ui/gallery_dialog.hpp"
#include "ui/histogram2d_panel.hpp"
#include "ui/main_window.hpp"
#include "ui/style_panel.hpp"

using namespace lwv::studio;

namespace {

const std::filesystem::path kNeghip = std::filesystem::path(LWV_PROJECT_DATA_DIR) / "neghip_64x64x64_uint8.raw.gz";

class StudioDesignAids : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new lwv::test::TempDir;
    std::filesystem::copy_file(kNeghip, *folder_ / kNeghip.filename());  // (the volume read from the test's own copy)
    const auto volume = lwv::kernel::readVolume(*folder_ / kNeghip.filename(), lwv::kernel::VolumeReadOptions{});
    const auto bundle = lwv::kernel::makeBundle(volume, kNeghip.filename().string(), {8, 0.0, lwv::kernel::topology::Measure::Volume});
    lwv::kernel::writeBundle(bundle, *folder_ / "neghip.lwv");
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
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get())) << "shortcuts need the active window";
    window_->openFile(bundlePath());
    ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
    // (The load's progress dialog, when it showed, hands the activation back asynchronously; on a
    // busy machine it may not come back by itself: the shortcuts these tests press need it.)
    if (!QTest::qWaitForWindowActive(window_.get(), 2000)) window_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get())) << "the window is active after the load";
  }
  void TearDown() override {
    if (window_) window_->document().discardAutosave();
    window_.reset();
  }

  static QString bundlePath() { return QString::fromStdString((*folder_ / "neghip.lwv").string()); }
  StudioDocument& document() const { return window_->document(); }

  // The panel shown (its dock is a tab behind the 1-D panel's) with the histogram of its request.
  Histogram2DPanel* shownPanel() {
    Histogram2DPanel* panel = window_->histogram2dPanel();
    if (auto* dock = qobject_cast<QDockWidget*>(panel->parentWidget())) dock->raise();
    EXPECT_TRUE(QTest::qWaitFor([&] { return panel->hasHistogram(); }, 30000)) << "the histogram comes from its worker";
    return panel;
  }
  void select(lwv::BranchId b) {
    document().apply(lwv::kernel::SelectCommand{{b}});
  }
  // The largest branch other than the root.
  lwv::BranchId largestLobe() const {
    const auto& branches = document().bundle().branches;
    lwv::BranchId best = 1;
    for (lwv::BranchId b = 1; b < branches.size(); ++b)
      if (branches[b].voxels > branches[best].voxels) best = b;
    return best;
  }
  // `lwv histogram2d --json` of the bundle: its counts[row][column] and excluded voxels.
  static nlohmann::json cliHistogram(const std::string& space, const std::string& branches = {}, const std::string& flags = {}) {
    lwv::test::TempDir dir;
    const auto r = lwv::test::runCommand(std::string(LWV_EXE) + " histogram2d " + lwv::test::quoted(bundlePath().toStdString()) +
                                         " --space " + space + " --out " + lwv::test::quoted(dir / "h.png") + " --json" +
                                         (branches.empty() ? std::string() : " --branches " + branches) + " " + flags);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  static void expectSameCounts(const lwv::kernel::Histogram2D& h, const nlohmann::json& cli) {
    std::size_t differing = 0;
    for (int row = 0; row < 256; ++row)
      for (int column = 0; column < 256; ++column) differing += h.at(row, column) != cli["counts"][row][column].get<std::uint64_t>();
    EXPECT_EQ(differing, 0u) << "bins counted otherwise than lwv histogram2d counts them";
  }
  static std::uint64_t total(const lwv::kernel::Histogram2D& h) {
    std::uint64_t n = 0;
    for (auto c : h.counts) n += c;
    return n;
  }

  static lwv::test::TempDir* folder_;
  lwv::kernel::PluginHost host_;
  std::unique_ptr<MainWindow> window_;
};

lwv::test::TempDir* StudioDesignAids::folder_ = nullptr;

}  // namespace

TEST_F(StudioDesignAids, TheGallerysMethodSwitchGivesThePapersCandidatesAndStartsAgain) {
  {  // switched and closed while its worker is still at work: the frames in flight stop, nothing changes
    const std::size_t steps = document().edits().undoSteps();
    GalleryDialog early(document());
    early.setMethod(lwv::kernel::GalleryMethod::Vpt);
    QTest::qWait(20);
    early.setMethod(lwv::kernel::GalleryMethod::Reveal);
    EXPECT_EQ(document().edits().undoSteps(), steps);
  }
  GalleryDialog gallery(document());
  ASSERT_EQ(gallery.method(), lwv::kernel::GalleryMethod::Reveal) << "reveal is the default";
  ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.ready(); }, 60000)) << "made on the gallery's worker";
  const auto reveal = gallery.candidates();
  ASSERT_FALSE(reveal.empty());
  QTest::mouseClick(gallery.button(0), Qt::LeftButton);
  ASSERT_EQ(gallery.iteration(), 1);

  gallery.methodBox()->setCurrentIndex(1);  // as the user picks "VPT" in the switch
  EXPECT_EQ(gallery.method(), lwv::kernel::GalleryMethod::Vpt);
  EXPECT_EQ(gallery.iteration(), 0) << "the switch starts again from the first iteration";
  EXPECT_FALSE(gallery.ready()) << "the GUI thread does not wait for the candidates";
  ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.ready(); }, 60000));
  auto renderer = document().makeRenderer();
  const auto expected = lwv::kernel::firstIteration(lwv::kernel::GalleryMethod::Vpt, document().bundle().volume.view(), *renderer).candidates;
  const auto& vpt = gallery.candidates();
  ASSERT_EQ(vpt.size(), expected.size());
  ASSERT_EQ(vpt.size(), 6u) << "six bumps at the six highest peaks";
  for (std::size_t k = 0; k < vpt.size(); ++k) {
    ASSERT_EQ(vpt[k].size(), expected[k].size());
    for (std::size_t j = 0; j < vpt[k].size(); ++j) {
      EXPECT_DOUBLE_EQ(vpt[k][j].center, expected[k][j].center) << "candidate " << k << " bump " << j;
      EXPECT_DOUBLE_EQ(vpt[k][j].height, j == k ? 0.3 : 1.0) << "the paper's: candidate " << k << " lowers bump " << k << " to 0.3";
      EXPECT_DOUBLE_EQ(vpt[k][j].thickness, 1.0) << "the paper's heights are per voxel";
    }
    EXPECT_FALSE(gallery.button(static_cast<int>(k))->icon().isNull()) << "thumbnail " << k;
  }
  bool sameAsReveal = reveal.size() == vpt.size();
  for (std::size_t k = 0; sameAsReveal && k < vpt.size(); ++k) {
    sameAsReveal = reveal[k].size() == vpt[k].size();
    for (std::size_t j = 0; sameAsReveal && j < vpt[k].size(); ++j)
      sameAsReveal = reveal[k][j].center == vpt[k][j].center && reveal[k][j].height == vpt[k][j].height;
  }
  EXPECT_FALSE(sameAsReveal) << "the two methods give other candidates";
  gallery.setMethod(lwv::kernel::GalleryMethod::Reveal);
  EXPECT_EQ(gallery.methodBox()->currentIndex(), 0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.ready(); }, 60000));
  ASSERT_EQ(gallery.candidates().size(), reveal.size());
  for (std::size_t k = 0; k < reveal.size(); ++k)
    for (std::size_t j = 0; j < reveal[k].size(); ++j) EXPECT_DOUBLE_EQ(gallery.candidates()[k][j].height, reveal[k][j].height);
}

TEST_F(StudioDesignAids, TheHistogramPanelShowsLogScaledCountsWithoutTheBorderVoxelsAsLwvHistogram2dDoes) {
  Histogram2DPanel* panel = shownPanel();
  ASSERT_EQ(panel->space(), lwv::kernel::FeatureSpace::IntensitySusan);
  const auto& h = panel->histogram();
  const auto dims = document().bundle().volume.dims;
  const std::uint64_t voxels = std::uint64_t{dims[0]} * dims[1] * dims[2];
  const std::uint64_t reach = 3;  // δ = 4: the mask reaches 3 voxels along an axis
  const std::uint64_t inner = (dims[0] - 2 * reach) * (dims[1] - 2 * reach) * (dims[2] - 2 * reach);
  EXPECT_EQ(total(h), inner) << "only voxels whose SUSAN mask stays inside the grid";
  EXPECT_EQ(h.excludedBorder, voxels - inner);
  const auto cli = cliHistogram("is");
  expectSameCounts(h, cli);
  EXPECT_EQ(h.excludedBorder, cli["excluded"]["border"].get<std::uint64_t>());

  // Log tone: the fullest bin outside the background is white, a bin of one voxel still shows
  // (on a linear scale of a fullest bin of thousands it would be black).
  std::uint64_t fullest = 0;
  int oneRow = -1, oneColumn = -1;
  for (int row = 0; row < 256; ++row)
    for (int column = 0; column < 256; ++column) {
      if (h.isBackground(column)) continue;
      fullest = std::max(fullest, h.at(row, column));
      if (h.at(row, column) == 1 && oneRow < 0) oneRow = row, oneColumn = column;
    }
  ASSERT_GT(fullest, 1000u);
  ASSERT_GE(oneRow, 0) << "some bin holds one voxel";
  const QImage& body = panel->body();
  ASSERT_EQ(body.size(), QSize(256, 256));
  EXPECT_GT(qGray(body.pixel(oneColumn, 255 - oneRow)), 30) << "a bin of one voxel reads on black";
  EXPECT_LT(qGray(body.pixel(oneColumn, 255 - oneRow)), 128);
  for (int row = 0; row < 256; ++row)
    for (int column = 0; column < 256; ++column)
      if (!h.isBackground(column) && h.at(row, column) == fullest) {
        EXPECT_EQ(qGray(body.pixel(column, 255 - row)), 255);
      }
  for (int row = 0; row < 256; ++row)
    for (int column = 0; column < 256; ++column)
      if (h.at(row, column) == 0 && !h.isBackground(column)) {
        ASSERT_EQ(qGray(body.pixel(column, 255 - row)), 0) << "empty bins are black";
      }

  // The selection's voxels only, as --branches counts them.
  const lwv::BranchId lobe = largestLobe();
  select(lobe);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->hasHistogram(); }, 30000));
  ASSERT_EQ(panel->request().branches, std::vector<lwv::BranchId>{lobe});
  EXPECT_LT(total(panel->histogram()), inner);
  EXPECT_GT(panel->histogram().excludedBranches, 0u);
  expectSameCounts(panel->histogram(), cliHistogram("is", std::to_string(lobe)));

  // The IGM space keeps the border voxels (their one-sided gradients are real).
  panel->spaceBox()->setCurrentIndex(1);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->hasHistogram(); }, 30000));
  EXPECT_EQ(panel->space(), lwv::kernel::FeatureSpace::IntensityGradient);
  EXPECT_EQ(panel->histogram().excludedBorder, 0u);
  expectSameCounts(panel->histogram(), cliHistogram("igm", std::to_string(lobe)));

  // SUSAN's threshold as the IS paper advises for noisy data: the counts lwv histogram2d --threshold gives.
  panel->setSpace(lwv::kernel::FeatureSpace::IntensitySusan);
  panel->setSusan({4.0, 20.0, 0.75});
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->hasHistogram(); }, 30000));
  EXPECT_DOUBLE_EQ(panel->request().susan.threshold, 20.0);
  const auto t20 = cliHistogram("is", std::to_string(lobe), "--threshold 20");
  expectSameCounts(panel->histogram(), t20);
  bool differs = false;
  const auto t10 = cliHistogram("is", std::to_string(lobe));
  for (int row = 0; row < 256 && !differs; ++row) differs = t20["counts"][row] != t10["counts"][row];
  EXPECT_TRUE(differs) << "T changes the histogram (else the check above proves nothing)";
}

namespace {

// The studio's tables as `lwv apply --dump-tf` writes them, 2-D widgets included.
std::string tablesOf(StudioDocument& d) { return lwv::kernel::dumpTables(d.edits().table(), d.edits().widgets2D()); }

// `lwv apply` of the studio's saved session: its --dump-tf text (and its image, when asked).
std::string replayed(StudioDocument& d, const QString& bundle, std::string* png = nullptr) {
  lwv::test::TempDir dir;
  const auto session = dir / "s.json";
  d.saveSession(QString::fromStdString(session.string()));
  const auto dump = dir / "tables.json";
  const auto r = lwv::test::runCommand(std::string(LWV_EXE) + " apply " + lwv::test::quoted(bundle.toStdString()) + " --session " +
                                       lwv::test::quoted(session) + " -o " + lwv::test::quoted(dir / "out.png") + " --dump-tf " +
                                       lwv::test::quoted(dump));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  if (png) *png = lwv::test::readFile(dir / "out.png");
  return lwv::test::readFile(dump);
}

void drag(QWidget* w, QPointF from, QPointF to) {
  QTest::mousePress(w, Qt::LeftButton, {}, from.toPoint());
  QTest::mouseMove(w, ((from + to) / 2).toPoint());
  QTest::mouseMove(w, to.toPoint());
  QTest::mouseRelease(w, Qt::LeftButton, {}, to.toPoint());
}

}  // namespace

TEST_F(StudioDesignAids, ADragInTheHistogramPanelCreatesAWidgetThatLwvApplyReplaysAndUndoRemovesExactly) {
  Histogram2DPanel* panel = shownPanel();
  const std::string before = tablesOf(document());
  const lwv::Image imageBefore = document().render(0.5);
  const QPointF from = panel->toPanel(0.30f, 0.20f), to = panel->toPanel(0.55f, 0.60f);
  QTest::mousePress(panel, Qt::LeftButton, {}, from.toPoint());
  QTest::mouseMove(panel, ((from + to) / 2).toPoint());
  ASSERT_EQ(panel->widgets().function.widgets.size(), 1u) << "the widget is drawn while dragging";
  EXPECT_TRUE(document().edits().widgets2D().function.empty()) << "dragging repaints the panel only";
  QTest::mouseMove(panel, to.toPoint());
  QTest::mouseRelease(panel, Qt::LeftButton, {}, to.toPoint());

  const auto& widgets = document().edits().widgets2D();
  ASSERT_EQ(widgets.function.widgets.size(), 1u) << panel->editError().toStdString();
  EXPECT_EQ(widgets.property, "susan") << "drawn in the IS space";
  const auto& w = widgets.function.widgets.front();
  const double pixel = 1.0 / panel->plotRect().width();  // (the drag's points are whole pixels)
  EXPECT_NEAR(w.x0, 0.30, 1.5 * pixel);
  EXPECT_NEAR(w.x1, 0.55, 1.5 * pixel);
  EXPECT_NEAR(w.y0, 0.20, 1.5 * pixel);
  EXPECT_NEAR(w.y1, 0.60, 1.5 * pixel);
  EXPECT_TRUE(w.branches.empty()) << "nothing selected: every branch";
  EXPECT_NE(document().sessionText().find("\"set-tf2d\""), std::string::npos);
  EXPECT_EQ(document().edits().undoSteps(), 1u);

  // The view draws it over its property once a worker has the SUSAN field.
  const std::string key = lwv::kernel::propertyKey(widgets);
  ASSERT_TRUE(QTest::qWaitFor([&] { return document().widgetPropertyKey() == key; }, 30000));
  const lwv::Image imageWith = document().render(0.5);
  EXPECT_NE(imageWith.rgba, imageBefore.rgba) << "the widget classifies voxels the image shows";

  const std::string with = tablesOf(document());
  EXPECT_NE(with.find("\"widgets2d\""), std::string::npos);
  std::string pngWith, pngUndone;
  EXPECT_EQ(replayed(document(), bundlePath(), &pngWith), with) << "lwv apply replays the panel's widget to the same tables";

  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(document().edits().widgets2D().function.empty());
  EXPECT_EQ(tablesOf(document()), before) << "undo removes it exactly";
  EXPECT_TRUE(panel->widgets().function.empty());
  EXPECT_EQ(document().render(0.5).rgba, imageBefore.rgba) << "and the image is as before";
  EXPECT_EQ(replayed(document(), bundlePath(), &pngUndone), before);
  EXPECT_TRUE(!pngWith.empty() && pngWith != pngUndone) << "lwv apply draws the widget over its property (and not once it is undone)";
}

TEST_F(StudioDesignAids, MovingResizingRecolouringAndDeletingAWidgetAreOneUndoStepEachAndReplay) {
  Histogram2DPanel* panel = shownPanel();
  const lwv::BranchId lobe = largestLobe();
  select(lobe);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->hasHistogram(); }, 30000));
  std::vector<std::string> states{tablesOf(document())};  // after each edit: what each undo must give back
  const std::size_t steps = document().edits().undoSteps();
  auto widget = [&] { return document().edits().widgets2D().function.widgets.at(0); };

  panel->setNewShape(lwv::TransferWidget2D::Shape::Trapezoid);
  drag(panel, panel->toPanel(0.2f, 0.1f), panel->toPanel(0.6f, 0.5f));
  ASSERT_EQ(document().edits().widgets2D().function.widgets.size(), 1u) << panel->editError().toStdString();
  auto w = widget();
  EXPECT_EQ(w.shape, lwv::TransferWidget2D::Shape::Trapezoid);
  EXPECT_NEAR(w.topX0 - w.x0, (w.x1 - w.x0) / 4, 1e-6) << "a trapezoid's top is the middle half";
  EXPECT_EQ(w.branches, std::vector<lwv::BranchId>{lobe}) << "confined to the selection, whose voxels the panel shows";
  EXPECT_EQ(document().edits().undoSteps(), steps + 1);
  states.push_back(tablesOf(document()));

  // Move: dragged from inside by 20 pixels to the right.
  const QPointF inside = panel->toPanel((w.x0 + w.x1) / 2, (w.y0 + w.y1) / 2);
  drag(panel, inside, inside + QPointF(20, 0));
  const auto moved = widget();
  const double shift = 20.0 / panel->plotRect().width();
  EXPECT_NEAR(moved.x0 - w.x0, shift, 1e-4);
  EXPECT_NEAR(moved.topX1 - w.topX1, shift, 1e-4);
  EXPECT_FLOAT_EQ(moved.y0, w.y0);
  EXPECT_EQ(document().edits().undoSteps(), steps + 2);
  states.push_back(tablesOf(document()));

  // Resize: the top-right corner dragged out.
  const QPointF corner = panel->toPanel(moved.topX1, moved.y1);
  drag(panel, corner, corner + QPointF(15, -15));
  const auto resized = widget();
  EXPECT_GT(resized.topX1, moved.topX1);
  EXPECT_GT(resized.y1, moved.y1);
  EXPECT_FLOAT_EQ(resized.x0, moved.x0) << "the other corners stay";
  EXPECT_FLOAT_EQ(resized.y0, moved.y0);
  EXPECT_EQ(document().edits().undoSteps(), steps + 3);
  states.push_back(tablesOf(document()));

  // Opacity, from the panel's box; colour.
  auto* opacity = panel->findChild<QDoubleSpinBox*>("opacity");
  ASSERT_NE(opacity, nullptr);
  ASSERT_TRUE(opacity->isEnabled()) << "a widget is picked";
  opacity->setValue(0.65);
  EXPECT_FLOAT_EQ(widget().opacity, 0.65f);
  states.push_back(tablesOf(document()));
  EXPECT_TRUE(panel->setWidgetColor(0, QColor::fromRgbF(0.2f, 0.4f, 1.f)));
  EXPECT_FLOAT_EQ(widget().color[2], 1.f);
  EXPECT_EQ(document().edits().undoSteps(), steps + 5);
  const std::string edited = tablesOf(document());
  states.push_back(edited);
  EXPECT_EQ(replayed(document(), bundlePath()), edited) << "lwv apply replays every edit to the same tables";

  // In the other space the widgets (over SUSAN) are not edited, nor new ones drawn.
  panel->setSpace(lwv::kernel::FeatureSpace::IntensityGradient);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->hasHistogram(); }, 30000));
  drag(panel, panel->toPanel(0.1f, 0.1f), panel->toPanel(0.3f, 0.3f));
  EXPECT_EQ(document().edits().widgets2D().function.widgets.size(), 1u);
  EXPECT_FALSE(panel->editError().isEmpty()) << "it says why";
  panel->setSpace(lwv::kernel::FeatureSpace::IntensitySusan);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->hasHistogram(); }, 30000));

  // Delete: picked with a click, removed with the key.
  const auto last = widget();
  QTest::mouseClick(panel, Qt::LeftButton, {}, panel->toPanel((last.x0 + last.x1) / 2, (last.y0 + last.y1) / 2).toPoint());
  QTest::keyClick(panel, Qt::Key_Delete);
  EXPECT_TRUE(document().edits().widgets2D().function.empty());
  EXPECT_EQ(document().edits().undoSteps(), steps + 6);

  states.push_back(tablesOf(document()));
  for (std::size_t i = states.size() - 1; i-- > 0;) {
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(tablesOf(document()), states[i]) << "undo " << states.size() - 1 - i << " gives back the state after edit " << i << " exactly";
  }
  EXPECT_EQ(document().edits().undoSteps(), steps);
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  ASSERT_EQ(document().edits().widgets2D().function.widgets.size(), 1u) << "redo draws it again";
  EXPECT_TRUE(lwv::kernel::sameWidget(widget(), w));
}

TEST_F(StudioDesignAids, ALitSphereStyleSetInTheStylePanelIsOneUndoStepEachAndReplays) {
  StylePanel* panel = window_->stylePanel();
  const lwv::BranchId lobe = largestLobe();
  select(lobe);
  const std::size_t steps = document().edits().undoSteps();
  const lwv::Image plain = document().render(0.5);
  auto* styled = panel->findChild<QCheckBox*>("styled");
  auto* contour = panel->findChild<QCheckBox*>("contour");
  auto* specular = panel->findChild<QDoubleSpinBox*>("specular");
  ASSERT_TRUE(styled && contour && specular);
  ASSERT_TRUE(styled->isEnabled()) << "a branch is selected";
  ASSERT_FALSE(contour->isEnabled()) << "Phong: nothing to set yet";

  styled->click();
  const auto& styles = [&]() -> const std::map<lwv::BranchId, lwv::kernel::LitSphereStyle>& { return document().edits().litSpheres().styles; };
  ASSERT_EQ(styles().count(lobe), 1u) << panel->error().toStdString();
  EXPECT_TRUE(styles().at(lobe) == lwv::kernel::LitSphereStyle{}) << "the default style first";
  EXPECT_EQ(styles().size(), 1u) << "only the selection";
  ASSERT_TRUE(contour->isEnabled());
  contour->click();
  EXPECT_TRUE(styles().at(lobe).contour);
  specular->setValue(0.8);
  EXPECT_DOUBLE_EQ(styles().at(lobe).specular, 0.8);
  EXPECT_NE(document().render(0.5).rgba, plain.rgba) << "the view shows the style";

  // The light: a click on the sphere, where its normal is (0.5, 0.3, √0.66).
  SpherePreview* sphere = panel->preview();
  const QRectF r = sphere->sphereRect();
  const QPointF at(r.left() + (0.5 + 1) / 2 * r.width(), r.top() + (1 - 0.3) / 2 * r.height());
  QTest::mouseClick(sphere, Qt::LeftButton, {}, at.toPoint());
  const lwv::Vec3 light = document().edits().litSpheres().light;
  const double pixel = 2.0 / r.width();
  EXPECT_NEAR(light[0], 0.5, 2 * pixel);
  EXPECT_NEAR(light[1], 0.3, 2 * pixel);
  EXPECT_GT(light[2], 0.7);
  EXPECT_EQ(document().edits().undoSteps(), steps + 4) << "style, contour, specular, light: one step each";

  // Replayed from the saved session on a fresh document: the same styles and light.
  const std::string text = document().sessionText();
  lwv::kernel::EditingSession replay(host_, document().bundle(), "cpu",
                                     lwv::kernel::tableFrom(lwv::kernel::defaultTransferFunction(document().bundle().volume.view()),
                                                            document().bundle().branches.size()));
  replay.run(lwv::kernel::parseSession(text, "the studio's session", host_, document().view().viewport()));
  EXPECT_TRUE(replay.document().litSpheres() == document().edits().litSpheres()) << "the replay gives the same styles and light";
  EXPECT_EQ(replayed(document(), bundlePath()), tablesOf(document())) << "lwv apply replays it";

  for (int i = 0; i < 4; ++i) QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(document().edits().litSpheres() == lwv::kernel::LitSphereAssignment{}) << "undone exactly";
  EXPECT_FALSE(styled->isChecked());
  EXPECT_EQ(document().render(0.5).rgba, plain.rgba);
}
