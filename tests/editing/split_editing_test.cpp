// The split, end to end with the real plugins and the CPU renderer (issue 20, item 3): a stroke
// across a saturated tube that topology keeps as one branch cuts it in 3-D into two branches,
// each a branch like any other for the tools, undo and redo, sessions, and relabelled bundles.
#include <gtest/gtest.h>

#include <map>

#include <lwv/camera.hpp>

#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "editing/edit_document.hpp"
#include "feature_scenes.hpp"
#include "render/transfer_function_spec.hpp"
#include "session/editing_session.hpp"
#include "session/session.hpp"

using namespace lwv::kernel;

namespace {

TransferFunctionSpec highValuesVisible() {
  TransferFunctionSpec s;
  s.points = {{0.f, 0.f, 0.f, 0.f, 0.f}, {0.5f, 0.8f, 0.8f, 0.8f, 0.f}, {1.f, 0.9f, 0.9f, 0.9f, 0.6f}};
  return s;
}

class Split : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new lwv::test::FeatureScene(lwv::test::saturatedTube());
    bundle_ = new Bundle(makeBundle(scene_->volume, "tube", {}));
  }
  static void TearDownTestSuite() {
    delete bundle_;
    delete scene_;
  }

  void SetUp() override {
    host_.loadFrom({LWV_BUILD_PLUGIN_DIR});
    tube_ = majorityLabel(bundle_->labels, 1, 0, 63);
    editing_ = std::make_unique<EditingSession>(host_, *bundle_, "cpu", tableFrom(highValuesVisible(), bundle_->branches.size()));
    document_ = &editing_->document();
    renderer_ = &editing_->renderer();
    renderer_->setView(camera(), view_.viewport(), settings());
  }

  lwv::Camera camera() const { return sessionCamera(view_, bundle_->volume.dims, bundle_->volume.spacing); }
  static lwv::RenderSettings settings() {
    lwv::RenderSettings s;
    s.threads = 1;
    return s;
  }

  /// The most common label among the tube's voxels with x in [x0, x1].
  static lwv::BranchId majorityLabel(const std::vector<lwv::BranchId>& labels, std::uint8_t feature, std::uint32_t x0, std::uint32_t x1,
                                     double* share = nullptr) {
    std::map<lwv::BranchId, std::size_t> count;
    std::size_t all = 0;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const auto x = i % bundle_->volume.dims[0];
      if (scene_->feature[i] != feature || x < x0 || x > x1) continue;
      ++count[labels[i]], ++all;
    }
    const auto best = std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    if (share) *share = static_cast<double>(best->second) / static_cast<double>(all);
    return best->first;
  }

  /// A stroke in the image across the tube at voxel column x (from 9 voxels above its axis to 9 below).
  std::string strokeAcross(double x) const {
    const auto& d = bundle_->volume.dims;
    const double yc = (d[1] - 1) / 2.0, zc = (d[2] - 1) / 2.0;
    std::string points;
    for (double y = yc - 9; y <= yc + 9; y += 1.0) {
      double px = 0, py = 0;
      lwv::projectToPixel(camera(), view_.viewport(), {x, y, zc}, px, py);
      points += (points.empty() ? "[" : ",[") + std::to_string(px) + "," + std::to_string(py) + "]";
    }
    return "[" + points + "]";
  }
  /// A stroke along the tube's axis from voxel column x0 to x1 (to paint one side).
  std::string strokeAlong(double x0, double x1) const {
    const auto& d = bundle_->volume.dims;
    const double yc = (d[1] - 1) / 2.0, zc = (d[2] - 1) / 2.0;
    std::string points;
    for (double x = x0; x <= x1; x += 1.0) {
      double px = 0, py = 0;
      lwv::projectToPixel(camera(), view_.viewport(), {x, yc, zc}, px, py);
      points += (points.empty() ? "[" : ",[") + std::to_string(px) + "," + std::to_string(py) + "]";
    }
    return "[" + points + "]";
  }

  void run(const std::string& operations) {
    editing_->run(parseSession(R"({"version":1,"operations":[)" + operations + "]}", "session", host_, view_.viewport()));
  }
  std::vector<lwv::BranchId> labels() const {
    const auto v = renderer_->labels();
    return {v.data, v.data + v.size()};
  }

  static lwv::test::FeatureScene* scene_;
  static Bundle* bundle_;
  PluginHost host_;
  SessionView view_ = [] {
    SessionView v;
    v.width = 320, v.height = 240;
    return v;
  }();
  lwv::BranchId tube_ = 0;
  std::unique_ptr<EditingSession> editing_;
  EditDocument* document_ = nullptr;   // editing_'s
  RendererSession* renderer_ = nullptr;  // editing_'s
};

lwv::test::FeatureScene* Split::scene_ = nullptr;
Bundle* Split::bundle_ = nullptr;

TEST_F(Split, TheTubeIsOneBranchBeforeTheSplit) {
  double share = 0;
  majorityLabel(bundle_->labels, 1, 0, 63, &share);
  EXPECT_GE(share, 0.95) << "the scene must be one feature that topology cannot cut";
}

TEST_F(Split, AStrokeAcrossTheTubeCutsItInTwoAtTheStroke) {
  const lwv::Image before = renderer_->render();
  const std::size_t branches = bundle_->branches.size();
  run(R"({"split":)" + strokeAcross(30) + "}");
  ASSERT_EQ(renderer_->branches().size(), branches + 1);
  ASSERT_EQ(document_->table().rows(), branches + 1);
  const auto after = labels();
  double leftShare = 0, rightShare = 0;
  const lwv::BranchId left = majorityLabel(after, 1, 0, 28, &leftShare), right = majorityLabel(after, 1, 32, 63, &rightShare);
  EXPECT_NE(left, right);
  EXPECT_GE(leftShare, 0.95);
  EXPECT_GE(rightShare, 0.95);
  EXPECT_TRUE((left == tube_ && right == branches) || (right == tube_ && left == branches));
  // Only the tube's branch lost voxels, all to the new one.
  for (std::size_t i = 0; i < after.size(); ++i)
    if (after[i] != bundle_->labels[i]) {
      ASSERT_EQ(bundle_->labels[i], tube_);
      ASSERT_EQ(after[i], branches);
    }
  // The records follow the voxels.
  std::size_t moved = 0;
  for (auto l : after) moved += l == branches;
  EXPECT_EQ(renderer_->branches()[branches].voxels, moved);
  // The tube's branch is the root here: it holds the background noise too. The split cuts what the
  // user sees of it, the tube; the transparent background stays where it was, on both sides.
  const lwv::VolumeView values = bundle_->volume.view();
  std::size_t backgroundMoved = 0;
  for (std::size_t i = 0; i < after.size(); ++i) backgroundMoved += after[i] == branches && values.valueAt(i) < 100;
  EXPECT_EQ(backgroundMoved, 0u);
  // Same tables on both sides: what the user sees is unchanged until one side is edited.
  EXPECT_EQ(renderer_->render().rgba, before.rgba);
}

TEST_F(Split, EachSideIsABranchLikeAnyOtherForTheTools) {
  const std::size_t branches = bundle_->branches.size();
  run(R"({"split":)" + strokeAcross(30) + R"(},{"tool":"colorize","color":[1,0,0],"strength":1,"points":)" + strokeAlong(40, 52) + "}");
  const auto after = labels();
  const lwv::BranchId right = majorityLabel(after, 1, 32, 63), left = majorityLabel(after, 1, 0, 28);
  const auto initial = tableFrom(highValuesVisible(), branches + 1);
  auto rowOf = [&](const lwv::TransferFunctionTable& t, lwv::BranchId b) { return std::vector<lwv::Rgba>(t.row(b), t.row(b) + t.bins()); };
  EXPECT_NE(rowOf(document_->table(), right), rowOf(initial, right)) << "the painted side changed";
  EXPECT_EQ(rowOf(document_->table(), left), rowOf(initial, left)) << "the other side did not";
}

TEST_F(Split, UndoAndRedoRestoreTheRegionsExactly) {
  const lwv::Image before = renderer_->render();
  const auto initialTable = document_->table();
  run(R"({"split":)" + strokeAcross(30) + R"(},{"tool":"colorize","color":[1,0,0],"strength":1,"points":)" + strokeAlong(40, 52) + "}");
  const auto splitLabels = labels();
  const auto paintedTable = document_->table();
  const lwv::Image painted = renderer_->render();
  run(R"({"command":"undo"},{"command":"undo"})");
  EXPECT_EQ(document_->table(), initialTable);
  EXPECT_EQ(labels(), bundle_->labels);
  EXPECT_EQ(renderer_->branches().size(), bundle_->branches.size());
  EXPECT_EQ(renderer_->render().rgba, before.rgba);
  run(R"({"command":"redo"},{"command":"redo"})");
  EXPECT_EQ(labels(), splitLabels);
  EXPECT_EQ(document_->table(), paintedTable);
  EXPECT_EQ(renderer_->render().rgba, painted.rgba);
}

TEST_F(Split, ASessionKeepsItsSplitsAndNamesTheNewBranch) {
  const std::size_t branches = bundle_->branches.size();
  const std::string ops = R"({"split":)" + strokeAcross(30) + R"(},{"command":"select","branches":[)" + std::to_string(branches) + "]}";
  const Session session = parseSession(R"({"version":1,"operations":[)" + ops + "]}", "s", host_, view_.viewport());
  const std::string written = writeSession(session);
  EXPECT_NE(written.find("\"split\""), std::string::npos);
  const Session again = parseSession(written, "s", host_, view_.viewport());
  ASSERT_EQ(again.operations.size(), 2u);
  ASSERT_TRUE(std::holds_alternative<SplitOperation>(again.operations[0]));
  EXPECT_EQ(std::get<SplitOperation>(again.operations[0]).points.size(), std::get<SplitOperation>(session.operations[0]).points.size());
  editing_->run(again);
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{static_cast<lwv::BranchId>(branches)}));
  // Without the split before it, the new id does not exist: refused before anything applies.
  try {
    run(R"({"command":"select","branches":[)" + std::to_string(branches + 1) + "]}");
    FAIL() << "an id beyond the splits was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

TEST_F(Split, AStrokeOverNothingIsRefusedAndChangesNothing) {
  try {
    run(R"({"split":[[2,2],[40,3]]})");
    FAIL() << "a split over the empty background was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing visible"), std::string::npos) << e.what();
  }
  EXPECT_EQ(document_->table().rows(), bundle_->branches.size());
  EXPECT_FALSE(document_->canUndo());
  EXPECT_EQ(renderer_->labels().data, bundle_->labels.data());
}

TEST_F(Split, ARelabelledBundleReplaysTheSplit) {
  // Splits live in the session, as strokes: relabel does not see them, and the same session cuts
  // the tube of a bundle relabelled with fewer branches the same way.
  Bundle fewer = *bundle_;
  auto params = fewer.params;
  params.branches = 4;
  fewer.relabel(params);
  EditingSession editing(host_, fewer, "cpu", tableFrom(highValuesVisible(), fewer.branches.size()));
  RendererSession& renderer = editing.renderer();
  renderer.setView(camera(), view_.viewport(), settings());
  editing.run(parseSession(R"({"version":1,"operations":[{"split":)" + strokeAcross(30) + "}]}", "s", host_, view_.viewport()));
  ASSERT_EQ(renderer.branches().size(), fewer.branches.size() + 1);
  const auto v = renderer.labels();
  const std::vector<lwv::BranchId> after(v.data, v.data + v.size());
  double leftShare = 0, rightShare = 0;
  EXPECT_NE(majorityLabel(after, 1, 0, 28, &leftShare), majorityLabel(after, 1, 32, 63, &rightShare));
  EXPECT_GE(leftShare, 0.95);
  EXPECT_GE(rightShare, 0.95);
}

}  // namespace
