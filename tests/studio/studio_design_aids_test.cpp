// The studio's design aids (issue 26 item 3): the design gallery's method switch, and the 2-D
// histogram panel — the IS / IGM spaces as `lwv histogram2d` counts them, log-scaled, the border
// voxels left out, masked by the selection — with 2-D widgets drawn and edited in it, each edit a
// session operation that `lwv apply` replays to the same tables.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDockWidget>
#include <QTest>
#include <QToolButton>

#include <nlohmann/json.hpp>

#include "bundle/bundle.hpp"
#include "gallery/reveal.hpp"
#include "io/volume_reader.hpp"
#include "run_command.hpp"
#include "session/session.hpp"
#include "temp_dir.hpp"
#include "ui/gallery_dialog.hpp"
#include "ui/histogram2d_panel.hpp"
#include "ui/main_window.hpp"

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
    window_->openFile(bundlePath());
    ASSERT_TRUE(window_->waitForLoad()) << window_->lastError().toStdString();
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
    lwv::kernel::SessionOperation op;
    op.name = "select";
    op.selectBranches = {b};
    document().apply(op);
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
  static nlohmann::json cliHistogram(const std::string& space, const std::string& branches = {}) {
    lwv::test::TempDir dir;
    const auto r = lwv::test::runCommand(std::string(LWV_EXE) + " histogram2d " + lwv::test::quoted(bundlePath().toStdString()) +
                                         " --space " + space + " --out " + lwv::test::quoted(dir / "h.png") + " --json" +
                                         (branches.empty() ? std::string() : " --branches " + branches));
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
  GalleryDialog gallery(document());
  ASSERT_EQ(gallery.method(), lwv::kernel::GalleryMethod::Reveal) << "reveal is the default";
  const auto reveal = gallery.candidates();
  ASSERT_FALSE(reveal.empty());
  QTest::mouseClick(gallery.button(0), Qt::LeftButton);
  ASSERT_EQ(gallery.iteration(), 1);

  gallery.methodBox()->setCurrentIndex(1);  // as the user picks "VPT" in the switch
  EXPECT_EQ(gallery.method(), lwv::kernel::GalleryMethod::Vpt);
  EXPECT_EQ(gallery.iteration(), 0) << "the switch starts again from the first iteration";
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
}
