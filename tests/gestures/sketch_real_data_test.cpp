// Every gesture as a scripted session on real data — the neghip simulation shipped in data/, whose
// lobes are separate contour-tree branches — with the outcome checked in the rendered image.
// (On the shipped tooth CT the crown and the root are one branch, so gestures cannot tell them
// apart; the painting tests cover that volume.)
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "editing/annotations.hpp"
#include "editing/style_transfer.hpp"
#include "render/branch_map.hpp"
#include "core/io/volume_reader.hpp"
#include "render/transfer_function_spec.hpp"
#include "session/editing_session.hpp"
#include "session/session.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "stroke_generator.hpp"

using namespace lwv::kernel;
using lwv::test::makeStroke;
using lwv::test::StrokeStyle;

namespace {

class NeghipSketching : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    bundle_ = new Bundle(makeBundle(readVolume(std::filesystem::path(LWV_PROJECT_DATA_DIR) / "neghip_64x64x64_uint8.raw.gz"),
                                    "neghip", {8, 0.0, topology::Measure::Volume}));
  }
  static void TearDownTestSuite() { delete bundle_; }

  void SetUp() override {
    host_.loadFrom({LWV_BUILD_PLUGIN_DIR});
    editing_ = std::make_unique<EditingSession>(host_, *bundle_, "cpu", tableFrom(defaultTransferFunction(bundle_->volume.view()), bundle_->branches.size()));
    document_ = &editing_->document();
    renderer_ = &editing_->renderer();
    renderer_->setView(camera(), view_, {});
    before_ = renderer_->render();
  }
  lwv::Camera camera() const { return lwv::framingCamera(bundle_->volume.dims, bundle_->volume.spacing, 30, 20, 1, false); }

  static std::string points(const lwv::Stroke& s) {
    std::string out;
    for (const auto& p : s.points) out += (out.empty() ? "[" : ",[") + std::to_string(p.x) + "," + std::to_string(p.y) + "]";
    return out;
  }
  static std::string shape(const std::string& name, std::array<int, 2> at, double scale) {
    StrokeStyle s;
    s.cx = at[0], s.cy = at[1], s.scale = scale;
    return points(makeStroke(name, s));
  }
  void run(const std::string& operations) {
    editing_->run(parseSession(R"({"version":1,"operations":[)" + operations + "]}", "session", host_, view_));
  }
  // Mean straight alpha and colour over a 7×7 patch.
  static std::array<double, 4> patch(const lwv::Image& image, std::array<int, 2> at) {
    const int cx = at[0], cy = at[1];
    std::array<double, 4> sum{0, 0, 0, 0};
    for (int y = cy - 3; y <= cy + 3; ++y)
      for (int x = cx - 3; x <= cx + 3; ++x) {
        const float* p = image.pixel(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
        for (int k = 0; k < 4; ++k) sum[k] += p[k] / 49.0;
      }
    return sum;
  }
  static bool samePatch(const lwv::Image& a, const lwv::Image& b, std::array<int, 2> at) {
    const auto pa = patch(a, at), pb = patch(b, at);
    for (int k = 0; k < 4; ++k)
      if (std::abs(pa[k] - pb[k]) > 0.02) return false;
    return true;
  }

  static Bundle* bundle_;
  PluginHost host_;
  std::unique_ptr<EditingSession> editing_;
  EditDocument* document_ = nullptr;   // editing_'s
  RendererSession* renderer_ = nullptr;  // editing_'s
  lwv::Viewport view_{400, 300};
  lwv::Image before_;
  // Lobes of the neghip molecule in this view, each its own branch (8 branches by volume).
  static constexpr std::array<int, 2> kLobe6{170, 120}, kLobe4{222, 95}, kLobe2{250, 180};
  lwv::BranchId dominantBranchAt(std::array<int, 2> at) {
    std::map<lwv::BranchId, double> visibility;
    for (const auto& t : renderer_->trace({{double(at[0]), double(at[1])}}))
      for (const auto& sample : t.samples) visibility[sample.branch] += sample.visibility;
    lwv::BranchId best = 0;
    double most = -1;
    for (auto [b, v] : visibility)
      if (v > most) best = b, most = v;
    return best;
  }
  // The branches that contribute to the pixel.
  std::set<lwv::BranchId> visibleBranchesAt(std::array<int, 2> at) {
    std::set<lwv::BranchId> out;
    for (const auto& t : renderer_->trace({{double(at[0]), double(at[1])}}))
      for (const auto& sample : t.samples)
        if (sample.visibility > 0) out.insert(sample.branch);
    return out;
  }
  bool sameRow(const lwv::TransferFunctionTable& a, lwv::BranchId b) const {
    const auto& t = document_->table();
    for (std::size_t i = 0; i < t.bins(); ++i)
      if (!(t.at(b, i) == a.at(b, i))) return false;
    return true;
  }
};

Bundle* NeghipSketching::bundle_ = nullptr;

}  // namespace

TEST_F(NeghipSketching, TheLobesAreSeparateBranchesInThisView) {
  const auto a = dominantBranchAt(kLobe6), b = dominantBranchAt(kLobe4), c = dominantBranchAt(kLobe2);
  EXPECT_NE(a, b);
  EXPECT_NE(b, c);
  EXPECT_NE(a, c);
  for (auto lobe : {kLobe6, kLobe4, kLobe2}) EXPECT_GT(patch(before_, lobe)[3], 0.5) << "visible";
}

TEST_F(NeghipSketching, APigtailOverOneLobeRemovesOnlyThatLobe) {
  run(R"({"sketch":[)" + shape("pigtail", kLobe4, 0.25) + "]}");
  const auto after = renderer_->render();
  EXPECT_LT(patch(after, kLobe4)[3], 0.25 * patch(before_, kLobe4)[3]) << "lobe 4 vanished";
  EXPECT_TRUE(samePatch(after, before_, kLobe6));
  EXPECT_TRUE(samePatch(after, before_, kLobe2));
}

TEST_F(NeghipSketching, AColoredLineColoursOnlyItsLobe) {
  run(R"({"sketch":[)" + shape("line", kLobe6, 0.25) + R"(],"color":[0.1,0.9,0.1]})");
  const auto after = renderer_->render();
  const auto green = patch(after, kLobe6);
  EXPECT_GT(green[1], green[0] + 0.2) << "lobe 6 is green";
  EXPECT_TRUE(samePatch(after, before_, kLobe4));
  EXPECT_TRUE(samePatch(after, before_, kLobe2));
}

TEST_F(NeghipSketching, DrillDownOnALobeHidesTheOthersAndRollUpRestoresExactly) {
  const auto table = document_->table();
  run(R"({"sketch":[)" + shape("v", kLobe2, 0.3) + "]}");
  const auto drilled = renderer_->render();
  const auto lobe2 = dominantBranchAt(kLobe2);
  for (auto at : {kLobe6, kLobe4, kLobe2})
    for (auto b : visibleBranchesAt(at)) EXPECT_EQ(b, lobe2) << "only the lobe drilled into is left";
  EXPECT_LT(patch(drilled, kLobe4)[3], 0.01);
  EXPECT_GT(patch(drilled, kLobe2)[3], 0.5) << "the lobe drilled into stays";
  run(R"({"sketch":[)" + shape("caret", kLobe2, 0.3) + "]}");
  EXPECT_TRUE(document_->table() == table);
  EXPECT_TRUE(renderer_->render().rgba == before_.rgba);
}

TEST_F(NeghipSketching, AnArrowOverALobeOpensItsGhostViewAndRollUpClosesIt) {
  const auto table = document_->table();
  run(R"({"sketch":[)" + shape("arrow", kLobe6, 0.4) + "]}");
  ASSERT_EQ(document_->sets().ghostView.size(), 1u);
  EXPECT_LT(patch(renderer_->render(), kLobe6)[3], 0.75 * patch(before_, kLobe6)[3]) << "ghosted in the main view";
  renderer_->setTables(ghostViewTable(*document_, "ghost"));
  const auto ghost = renderer_->render();
  EXPECT_EQ(patch(ghost, kLobe4)[3], 0.0) << "the ghost view shows the lobe alone";
  EXPECT_GT(patch(ghost, kLobe6)[3], 0.5);
  renderer_->setTables(document_->table());
  run(R"({"sketch":[)" + shape("caret", kLobe2, 0.3) + "]}");
  EXPECT_TRUE(document_->table() == table);
}

TEST_F(NeghipSketching, AnArrowWithTwoStrokesTransfersOneLobesColoursToAnother) {
  const auto table = document_->table();
  run(R"({"sketch":[)" + shape("line", kLobe4, 0.25) + R"(],"color":[0.1,0.2,1.0]})");
  const auto blue = renderer_->render();
  ASSERT_GT(patch(blue, kLobe4)[2], patch(blue, kLobe4)[0] + 0.2);
  ASSERT_FALSE(patch(blue, kLobe2)[2] > patch(blue, kLobe2)[0] + 0.2) << "lobe 2 is not blue yet";
  run(R"({"sketch":[)" + shape("arrow", {200, 240}, 0.4) + R"(],"source":)" + "[" + shape("line", kLobe4, 0.15) + "]" +
      R"(,"destination":)" + "[" + shape("line", kLobe2, 0.15) + "]}");
  const auto after = renderer_->render();
  const auto blueness = [](const std::array<double, 4>& p) { return p[2] - p[0]; };
  EXPECT_GT(blueness(patch(after, kLobe2)), blueness(patch(blue, kLobe2)) + 0.2) << "lobe 2 turned blue";
  const auto source = colourStatistics(document_->table(), {dominantBranchAt(kLobe4)});
  const auto destination = colourStatistics(document_->table(), {dominantBranchAt(kLobe2)});
  // (Transferred colours are clamped to [0,1], which moves the means a little.)
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(destination.mean[k], source.mean[k], 0.04) << "channel " << k;
  EXPECT_TRUE(sameRow(table, dominantBranchAt(kLobe6))) << "lobe 6 is not involved";
}

TEST_F(NeghipSketching, AnAnnotationIsAnchoredInsideTheLobeUnderIt) {
  run(R"({"annotate":[)" + shape("line", kLobe2, 0.1) + R"(],"text":"lobe"})");
  ASSERT_EQ(document_->annotations().size(), 1u);
  const auto& p = document_->annotations()[0].position;
  const auto& dims = bundle_->volume.dims;
  const auto voxel = lwv::voxelIndex(dims, static_cast<std::uint32_t>(std::lround(p[0])), static_cast<std::uint32_t>(std::lround(p[1])),
                                     static_cast<std::uint32_t>(std::lround(p[2])));
  EXPECT_EQ(bundle_->labels[voxel], dominantBranchAt(kLobe2)) << "anchored in the lobe it was drawn on";
}

TEST_F(NeghipSketching, TheBranchMapShowsEachLobeInItsOwnColour) {
  std::vector<std::uint16_t> dominant;
  const lwv::Image map = branchMap(*renderer_, &dominant);
  ASSERT_EQ(map.width, view_.width);
  ASSERT_EQ(dominant.size(), static_cast<std::size_t>(view_.width) * view_.height);
  std::set<std::uint16_t> shown(dominant.begin(), dominant.end());
  shown.erase(0xFFFF);
  EXPECT_GE(shown.size(), 3u);
  for (auto lobe : {kLobe6, kLobe4, kLobe2}) {
    const auto at = static_cast<std::size_t>(lobe[1]) * view_.width + static_cast<std::size_t>(lobe[0]);
    EXPECT_EQ(dominant[at], dominantBranchAt(lobe));
    const auto colour = branchColor(dominant[at]);
    const float* px = map.pixel(static_cast<std::uint32_t>(lobe[0]), static_cast<std::uint32_t>(lobe[1]));
    EXPECT_NEAR(px[0], colour[0] * px[3], 1e-5);
  }
  EXPECT_EQ(map.pixel(0, 0)[3], 0.f) << "nothing shows in the corner";
  EXPECT_FALSE(branchColor(2) == branchColor(4)) << "distinct colours";
}
