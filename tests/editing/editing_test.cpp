// The editing model, feature inference and the tool plugins, end to end: real plugins loaded by
// the kernel, the CPU renderer, scripted sessions.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "blob_scenes.hpp"
#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "editing/color_lab.hpp"
#include "editing/edit_document.hpp"
#include "editing/stroke_context.hpp"
#include "editing/style_transfer.hpp"
#include "features/histogram2d.hpp"
#include "editing/inference/feature_inference.hpp"
#include "editing/inference/relative_visibility.hpp"
#include "core/io/volume_reader.hpp"
#include "render/transfer_function_2d_spec.hpp"
#include "render/transfer_function_spec.hpp"
#include "session/editing_session.hpp"
#include "session/operation_report.hpp"
#include "session/session.hpp"

using namespace lwv::kernel;

namespace {

TransferFunctionSpec rampSpec() {
  TransferFunctionSpec s;
  s.points = {{0.f, 0.f, 0.f, 0.f, 0.f}, {0.3f, 0.8f, 0.8f, 0.8f, 0.f}, {1.f, 0.9f, 0.9f, 0.9f, 0.5f}};
  return s;
}


class Editing : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.loadFrom({LWV_BUILD_PLUGIN_DIR});
    bundle_ = lwv::test::threeBlobs();
    ASSERT_EQ(bundle_.branches.size(), 3u);
    camera_ = lwv::framingCamera(bundle_.volume.dims, bundle_.volume.spacing, 0, 0, 1, true);
    camera_.orthoHalfHeight = 0.5 * 47 * view_.height / view_.width;  // the box's width fills the image
    restart(tableFrom(rampSpec(), bundle_.branches.size()));
  }

  // A fresh document from `table`, shown by a renderer in the fixture's view.
  void restart(lwv::TransferFunctionTable table) {
    editing_ = std::make_unique<EditingSession>(host_, bundle_, "cpu", std::move(table));
    document_ = &editing_->document();
    renderer_ = &editing_->renderer();
    lwv::RenderSettings s;
    s.threads = 1;
    renderer_->setView(camera_, view_, s);
  }

  double columnOf(double x) const { return x / 47.0 * view_.width; }

  void run(const std::string& json) {
    editing_->run(parseSession(json, "session", host_, view_));
  }
  std::string strokeOver(double x) const {
    const double c = columnOf(x), r = view_.height / 2.0;
    return "[[" + std::to_string(c - 2) + "," + std::to_string(r) + "],[" + std::to_string(c) + "," + std::to_string(r + 1) +
           "],[" + std::to_string(c + 2) + "," + std::to_string(r) + "],[" + std::to_string(c + 1) + "," + std::to_string(r - 1) + "]]";
  }
  const float* at(const lwv::Image& image, double x) const {
    return image.pixel(static_cast<std::uint32_t>(columnOf(x)), view_.height / 2);
  }
  static bool same(const float* a, const float* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3]; }

  PluginHost host_;
  Bundle bundle_;
  std::unique_ptr<EditingSession> editing_;
  EditDocument* document_ = nullptr;   // editing_'s
  RendererSession* renderer_ = nullptr;  // editing_'s
  lwv::Camera camera_;
  lwv::Viewport view_{192, 64};
};

}  // namespace

TEST(ColorLab, RoundTripsAndBlendsBetweenItsEnds) {
  for (const Rgb c : {Rgb{0, 0, 0}, Rgb{1, 1, 1}, Rgb{0.2, 0.5, 0.9}, Rgb{1, 0, 0}}) {
    const Rgb back = labToLinearRgb(linearRgbToLab(c));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], c[k], 1e-6);  // the 7-digit sRGB matrices
  }
  const Rgb lab = linearRgbToLab({1, 1, 1});
  EXPECT_NEAR(lab[0], 100.0, 1e-5);
  const Rgb a{0.1, 0.7, 0.2}, b{0.9, 0.1, 0.4};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(blendInLab(a, b, 0)[k], a[k], 1e-9);
    EXPECT_NEAR(blendInLab(a, b, 1)[k], b[k], 1e-9);
  }
}

TEST(EditDocument, UndoRestoresTheTablesBitForBitAndRedoIsExact) {
  EditDocument doc(tableFrom(rampSpec(), 4));
  const auto original = doc.table();
  doc.beginEdit("paint");
  doc.row(2)[100] = {0.123456f, 0.5f, 0.7f, 0.3f};
  doc.style(1).brightness = 1.7f;
  doc.mutableSets().locks.insert(3);
  doc.endEdit();
  const auto edited = doc.table();
  EXPECT_FALSE(edited == original);
  EXPECT_EQ(doc.undo(), (std::vector<lwv::BranchId>{1, 2}));
  EXPECT_TRUE(doc.table() == original);
  EXPECT_TRUE(doc.sets().locks.empty());
  doc.redo();
  EXPECT_TRUE(doc.table() == edited);
  EXPECT_EQ(doc.sets().locks.count(3), 1u);
  doc.beginEdit("nothing");  // an edit that changes nothing leaves no undo step
  doc.row(0);
  doc.endEdit();
  doc.undo();
  EXPECT_TRUE(doc.table() == original);
  doc.beginEdit("failed");
  doc.row(0)[3].a = 1.f;
  doc.cancelEdit();
  EXPECT_TRUE(doc.table() == original);
  EXPECT_FALSE(doc.canUndo());
}

TEST(FeatureInference, StrokesAreSmoothedWithoutLosingTheirEnds) {
  std::vector<lwv::PixelPoint> zigzag;
  for (int i = 0; i < 20; ++i) zigzag.push_back({10.0 + i, 50.0 + (i % 2 ? 3.0 : -3.0)});
  const auto smooth = smoothStroke(zigzag);
  ASSERT_EQ(smooth.size(), zigzag.size());
  for (std::size_t i = 2; i + 2 < smooth.size(); ++i) EXPECT_LT(std::abs(smooth[i].y - 50.0), 1.0);
  EXPECT_NEAR(smooth[10].x, 20.0, 1e-9);
  EXPECT_TRUE(smoothStroke({}).empty());
  EXPECT_EQ(smoothStroke({{3, 4}})[0].x, 3.0);
}

TEST(FeatureInference, ClustersFindTheVisibleValueRanges) {
  std::vector<std::pair<float, float>> samples;
  for (int i = 0; i < 100; ++i) samples.emplace_back(0.6f + 0.001f * i, 1.f);
  for (int i = 0; i < 50; ++i) samples.emplace_back(0.2f + 0.001f * i, 1.f);
  samples.emplace_back(0.95f, 0.01f);  // a stray, barely visible sample
  const auto ranges = clusterValues(samples);
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_LE(ranges[0].low, 0.6);
  EXPECT_GE(ranges[0].high, 0.7);
  EXPECT_LT(ranges[0].high, 0.8);
  EXPECT_LE(ranges[1].low, 0.2);
  EXPECT_TRUE(clusterValues({}).empty());
}

TEST_F(Editing, ALocalColorizeStrokeOverOneBlobChangesOnlyThatBlob) {
  const auto before = renderer_->render();
  run(R"({"version":1,"operations":[{"tool":"colorize","scope":"local","color":[0,0,1],"strength":0.9,"points":)" +
      strokeOver(24) + "}]}");
  const auto after = renderer_->render();
  EXPECT_FALSE(same(at(before, 24), at(after, 24))) << "blob B changed";
  EXPECT_GT(at(after, 24)[2], at(after, 24)[0]) << "and turned blue";
  EXPECT_TRUE(same(at(before, 8), at(after, 8))) << "blob A untouched";
  EXPECT_TRUE(same(at(before, 40), at(after, 40))) << "blob C untouched";
}

TEST_F(Editing, GlobalScopeChangesEveryBlob) {
  const auto before = renderer_->render();
  run(R"({"version":1,"operations":[{"tool":"colorize","scope":"global","color":[1,0,0],"strength":0.9,"points":)" +
      strokeOver(24) + "}]}");
  const auto after = renderer_->render();
  for (double x : {8.0, 24.0, 40.0}) EXPECT_FALSE(same(at(before, x), at(after, x))) << "blob at " << x;
}

TEST_F(Editing, ALockedSelectionSurvivesAGlobalStroke) {
  run(R"({"version":1,"operations":[{"tool":"magic-wand","points":)" + strokeOver(24) +
      R"(},{"command":"lock"},{"command":"select-none"}]})");
  ASSERT_EQ(document_->sets().locks.size(), 1u);
  const auto before = renderer_->render();
  run(R"({"version":1,"operations":[{"tool":"colorize","scope":"global","color":[0,1,0],"strength":0.9,"points":)" +
      strokeOver(8) + "}]}");
  const auto after = renderer_->render();
  EXPECT_TRUE(same(at(before, 24), at(after, 24))) << "the locked blob is unchanged";
  EXPECT_FALSE(same(at(before, 8), at(after, 8)));
  EXPECT_FALSE(same(at(before, 40), at(after, 40)));
}

TEST_F(Editing, ColorizeThenUndoRestoresTheTablesExactly) {
  const auto original = document_->table();
  const auto image = renderer_->render();
  run(R"({"version":1,"operations":[{"tool":"colorize","color":[0,0,1],"points":)" + strokeOver(40) +
      R"(},{"tool":"eraser","mode":"decrease","points":)" + strokeOver(8) + R"(},{"command":"undo"},{"command":"undo"}]})");
  EXPECT_TRUE(document_->table() == original);
  EXPECT_TRUE(renderer_->render().rgba == image.rgba) << "the renderer received the restored rows";
  run(R"({"version":1,"operations":[{"command":"redo"}]})");
  EXPECT_FALSE(document_->table() == original);
}

TEST_F(Editing, EveryToolChangesWhatItShould) {
  run(R"({"version":1,"operations":[{"tool":"brightness","mode":"darker","strength":0.5,"points":)" + strokeOver(8) +
      R"(},{"tool":"silhouette","mode":"add","points":)" + strokeOver(40) + "}]}");
  const auto& t = document_->table();
  int darker = 0, outlined = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    darker += t.style(r).brightness < 1.f;
    outlined += t.style(r).silhouette > 0.f;
  }
  EXPECT_EQ(darker, 1);
  EXPECT_EQ(outlined, 1);
  const auto before = renderer_->render();
  run(R"({"version":1,"operations":[{"tool":"eraser","mode":"decrease","strength":1.0,"points":)" + strokeOver(24) + "}]}");
  EXPECT_LT(at(renderer_->render(), 24)[3], at(before, 24)[3]);
}

TEST_F(Editing, StyleTransferCommandCopiesColoursBetweenBranches) {
  run(R"({"version":1,"operations":[{"tool":"colorize","scope":"local","color":[1,0,0],"strength":1,"points":)" + strokeOver(8) + "}]}");
  lwv::BranchId red = 0;
  for (lwv::BranchId b = 0; b < document_->table().rows(); ++b)
    if (colourStatistics(document_->table(), {b}).mean[0] > colourStatistics(document_->table(), {red}).mean[0]) red = b;
  const lwv::BranchId other = red == 0 ? 1 : 0;
  run(R"({"version":1,"operations":[{"command":"style-transfer","from":[)" + std::to_string(red) + R"(],"to":[)" +
      std::to_string(other) + "]}]}");
  EXPECT_NEAR(colourStatistics(document_->table(), {other}).mean[0], colourStatistics(document_->table(), {red}).mean[0], 0.02);
  EXPECT_THROW(run(R"({"version":1,"operations":[{"command":"style-transfer","to":[1]}]})"), InputError);
}

TEST_F(Editing, BadSessionsAreRefusedWholeAndChangeNothing) {
  const auto original = document_->table();
  const std::pair<std::string, std::string> cases[] = {
      {"{", "not valid JSON"},
      {R"({"version":2,"operations":[]})", "version"},
      {R"({"version":1,"operations":[{"tool":"teleport","points":[[1,1]]}]})", "unknown tool 'teleport'"},
      {R"({"version":1,"operations":[{"frobnicate":1}]})", "exactly one of"},
      {R"({"version":1,"operations":[{"command":"explode"}]})", "unknown command"},
      {R"({"version":1,"operations":[{"tool":"colorize","points":[[500,10]]}]})", "outside the 192x64 image"},
      {R"({"version":1,"operations":[{"tool":"colorize","points":[[5,10]],"colour":[1,0,0]}]})", "unknown parameter 'colour'"},
      {R"({"version":1,"operations":[{"tool":"colorize","points":[[5,10]],"color":[2,0,0]}]})", "components must lie in [0,1]"},
      {R"({"version":1,"operations":[{"tool":"eraser","points":[[5,10]],"mode":"explode"}]})", "one of its choices"},
      {R"({"version":1,"operations":[{"tool":"colorize","points":[[5,10]],"scope":"cosmic"}]})", "scope"},
      {R"({"version":1,"operations":[{"tool":"colorize","points":[]}]})", "non-empty"},
      {R"({"version":1,"operations":[{"command":"lock"},{"tool":"colorize","points":[[1,"x"]]}]})", "operation 1"},
      {R"({"version":1,"operations":[{"tool":"colorize","points":[[5,10]],"brush":0}]})", "'brush'"},
      {R"({"version":1,"operations":[{"view":{"width":0}}]})", "view 'width'"},
      {R"({"version":1,"operations":[{"view":{"elevation":120}}]})", "view 'elevation'"},
      {R"({"version":1,"operations":[{"view":{"zoom":-1}}]})", "view 'zoom'"},
      {R"({"version":1,"operations":[{"view":{"tilt":3}}]})", "unknown field 'tilt'"},
      {R"({"version":1,"operations":[{"command":"select"}]})", "needs 'branches'"},
      {R"({"version":1,"operations":[{"command":"set-tf","points":[[0.5,1,1,1,1],[0.2,0,0,0,0]]}]})", "ascending"},
      {R"({"version":1,"operations":[{"command":"select","branches":[1],"mode":"xor"}]})", "replace, add or remove"},
      {R"({"version":1,"operations":[{"view":{"width":100,"height":50}},{"tool":"colorize","points":[[150,10]]}]})",
       "outside the 100x50 image"},
  };
  for (const auto& [json, reason] : cases) {
    try {
      run(json);
      ADD_FAILURE() << "accepted: " << json;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << json << " → " << e.what();
    }
  }
  EXPECT_TRUE(document_->table() == original);
  EXPECT_TRUE(document_->sets().locks.empty()) << "the lock of the refused session was not applied";
}

TEST(RelativeVisibility, HistogramsFollowTheirDefinition) {
  std::vector<double> global(64, 1.0 / 64), local(64, 0.0);
  for (int i = 30; i < 34; ++i) local[i] = 0.25;  // the region shows values 30..33 only
  const auto hg = relativeVisibility(local, global, 2.0);
  float lo = 1, hi = -1;
  for (float v : hg) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_FLOAT_EQ(hi, 1.f) << "scaled to [−1,1]";
  EXPECT_GE(lo, -1.f);
  EXPECT_GT(hg[31], 0.5f);
  EXPECT_LT(hg[5], 0.f) << "what the region shows less than the view is negative";
  for (float v : relativeVisibility(global, global)) EXPECT_EQ(v, 0.f);
  // §4 blending: colour only where positive, opacity up where positive and down where negative.
  std::vector<lwv::Rgba> row(64, {0.5f, 0.5f, 0.5f, 0.4f});
  blendColorByRelativeVisibility(row.data(), hg, {1, 0, 0});
  blendAlphaByRelativeVisibility(row.data(), hg);
  EXPECT_GT(row[31].r, 0.9f);
  EXPECT_LT(row[31].g, 0.3f);
  EXPECT_EQ(row[5].r, 0.5f);
  EXPECT_GT(row[31].a, 0.4f);
  EXPECT_LT(row[5].a, 0.4f);
  // §5: components from the positive part, merged by blending or by the dominant component.
  std::vector<float> other(64, 0.f);
  for (int i = 31; i < 40; ++i) other[i] = 0.8f;
  const std::vector<TransferFunctionComponent> parts{componentFrom(hg, {1, 0, 0}, 1.0), componentFrom(other, {0, 0, 1}, 0.5)};
  std::vector<lwv::Rgba> merged(64);
  mergeComponents(parts, ComponentColors::Dominant, merged.data(), 64);
  EXPECT_EQ(merged[31].r, 1.f) << "component one dominates at 31";
  EXPECT_EQ(merged[38].b, 1.f) << "component two alone at 38";
  EXPECT_LE(merged[31].a, 1.f);
  EXPECT_EQ(merged[5].a, 0.f) << "negative relative visibility contributes nothing";
  mergeComponents(parts, ComponentColors::Blend, merged.data(), 64);
  EXPECT_GT(merged[32].r, 0.f);
  EXPECT_GT(merged[32].b, 0.f);
  EXPECT_NEAR(merged[32].r + merged[32].b, 1.f, 1e-5);
}

TEST_F(Editing, RelativeVisibilityModeColoursOnlyTheBlobUnderTheStroke) {
  const auto before = renderer_->render();
  run(R"({"version":1,"operations":[{"tool":"colorize","inference":"relative-visibility","scope":"local","color":[0,0,1],"strength":0.9,"points":)" +
      strokeOver(40) + "}]}");
  const auto after = renderer_->render();
  EXPECT_FALSE(same(at(before, 40), at(after, 40)));
  EXPECT_TRUE(same(at(before, 8), at(after, 8)));
  EXPECT_TRUE(same(at(before, 24), at(after, 24)));
}

TEST(StyleTransfer, ImposesTheSourcesStatisticsAndStaysStableAtTheExtremes) {
  lwv::TransferFunctionTable t(4, 256);
  for (std::size_t b = 0; b < 256; ++b) {
    const float v = b / 255.f;
    t.at(0, b) = {0.2f + 0.6f * v, 0.1f, 0.9f - 0.5f * v, 0.5f};  // source: spread in red and blue
    t.at(1, b) = {0.5f + 0.1f * v, 0.5f, 0.5f, 0.2f};             // destination: little spread
    t.at(2, b) = {0.3f, 0.3f, 0.3f, 0.0f};                        // no opacity, no variance
    t.at(3, b) = {0.7f, 0.2f, 0.1f, b == 100 ? 1.f : 0.f};        // a single opaque bin
  }
  EditDocument doc(t);
  doc.beginEdit("style");
  transferStyle(doc, {0}, {1});
  transferStyle(doc, {0}, {2});
  transferStyle(doc, {3}, {2});
  doc.endEdit();
  const auto src = colourStatistics(doc.table(), {0}), dst = colourStatistics(doc.table(), {1});
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(dst.mean[k], src.mean[k], 2e-3) << k;
    if (src.deviation[k] > 0 && dst.deviation[k] > 0) {
      EXPECT_NEAR(dst.deviation[k], src.deviation[k], 2e-3) << k;
    }
  }
  // By hand, not through colourStatistics: the source's red is 0.2 + 0.6 v (v = b/255, equal
  // weights 0.5), the destination's 0.5 + 0.1 v — the same ramp at a sixth of the spread, so
  // matching mean and deviation gives back 0.2 + 0.6 v bin for bin. Its green and blue have no
  // spread: they take the source's means, 0.1 and 0.9 − 0.5 · 0.5 = 0.65.
  for (std::size_t b = 0; b < 256; ++b) {
    const auto& e = doc.table().at(1, b);
    EXPECT_NEAR(e.r, 0.2 + 0.6 * b / 255.0, 1e-5) << b;
    EXPECT_NEAR(e.g, 0.1, 1e-6) << b;
    EXPECT_NEAR(e.b, 0.65, 1e-5) << b;
  }
  for (std::size_t b = 0; b < 256; ++b) {
    const auto& e = doc.table().at(2, b);
    EXPECT_TRUE(std::isfinite(e.r) && std::isfinite(e.g) && std::isfinite(e.b));
    EXPECT_NEAR(e.r, 0.7f, 1e-6) << "zero variance and zero opacity: the single bin's colour";
  }
}

TEST(EditingRealData, ColouringTheToothsCrownLeavesTheRestOfTheImage) {
  PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR});
  const Bundle bundle = makeBundle(readVolume(std::filesystem::path(LWV_PROJECT_DATA_DIR) / "tooth_103x94x161_uint8.raw.gz"),
                                   "tooth", {32, 0.0, topology::Measure::Persistence});
  EditingSession editing(host, bundle, "cpu", tableFrom(defaultTransferFunction(bundle.volume.view()), bundle.branches.size()));
  RendererSession& renderer = editing.renderer();
  const lwv::Viewport view{400, 300};
  renderer.setView(lwv::framingCamera(bundle.volume.dims, bundle.volume.spacing, 30, 20, 1, false), view, {});
  const auto before = renderer.render();
  editing.run(parseSession(R"({"version":1,"operations":[{"tool":"colorize","color":[0.1,0.4,1],"strength":0.8,
      "points":[[165,150],[175,155],[185,160],[195,165],[205,167],[215,170]]}]})",
                           "session", host, view));
  const auto after = renderer.render();
  std::size_t visible = 0, changed = 0;
  for (std::size_t i = 0; i < before.rgba.size(); i += 4) {
    if (before.rgba[i + 3] < 0.05f) continue;
    ++visible;
    changed += std::abs(before.rgba[i + 2] - after.rgba[i + 2]) > 1e-3f;
  }
  EXPECT_GT(changed, visible / 10) << "the crown turned blue";
  EXPECT_LT(changed, visible * 8 / 10) << "the root did not";
}

namespace {

bool sameJson(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) return std::abs(a.get<double>() - b.get<double>()) <= 1e-6;
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || !sameJson(it.value(), b[it.key()])) return false;
    return true;
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!sameJson(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

}  // namespace

TEST_F(Editing, ASessionWrittenOutReadsBackToTheSameOperations) {
  const std::string json = R"({"version":1,"operations":[
    {"view":{"width":192,"height":64,"azimuth":10,"elevation":-5,"roll":-90,"zoom":1.5,"pan":[0.1,-0.2],"ortho":true}},
    {"tool":"colorize","points":[[10,20],[12,21.5]],"color":[0.1,0.2,0.3],"strength":0.7,"scope":"global","brush":30},
    {"tool":"magic-wand","points":[[4,5],[6,7]],"mode":"extend","scope":"group"},
    {"command":"group"},{"command":"ungroup"},{"command":"lock"},{"command":"unlock"},{"command":"redo"},
    {"tool":"eraser","points":[[10,20]],"mode":"increase","strength":0.4,"inference":"relative-visibility"},
    {"sketch":[[1,1],[50,40]],"color":[0,1,0]},
    {"annotate":[[3,4]],"text":"a \"quoted\" note"},
    {"command":"style-transfer","from":[0,2],"to":[1]},
    {"command":"undo"},
    {"command":"select","branches":[0,2],"mode":"add"},
    {"command":"set-tf","points":[[0,0,0,0,0],[0.5,1,0.5,0.25,0.75],[1,1,1,1,1]]},
    {"command":"set-tf","points":[[0,0,0,0,0],[1,1,1,1,1]],"branches":[1,2]}]})";
  const Session first = parseSession(json, "session", host_, {10, 10});
  ASSERT_EQ(first.operations.size(), 16u);
  EXPECT_EQ(std::get<ToolOperation>(first.operations[1]).brush, 30);
  EXPECT_TRUE(std::get<ToolOperation>(first.operations[2]).scope == lwv::Scope::Group);
  EXPECT_DOUBLE_EQ(std::get<ViewOperation>(first.operations[0]).view.panY, -0.2);
  EXPECT_DOUBLE_EQ(std::get<ViewOperation>(first.operations[0]).view.roll, -90);
  const std::string written = writeSession(first);
  // Against the input: the same JSON values (a writer that drops or alters a field fails here,
  // even if it reads its own output back the same).
  // Colours are floats in the document: numbers agree to 1e-6.
  EXPECT_TRUE(sameJson(nlohmann::json::parse(written), nlohmann::json::parse(json))) << written;
  const Session second = parseSession(written, "written", host_, {10, 10});
  EXPECT_EQ(writeSession(second), written);
  EXPECT_EQ(std::get<AnnotateOperation>(second.operations[10]).text, "a \"quoted\" note");
  const std::array<float, 3> colour{0.1f, 0.2f, 0.3f};
  using Colour = std::array<float, 3>;
  EXPECT_TRUE(std::get<Colour>(std::get<ToolOperation>(second.operations[1]).parameters.at("color")) == colour);
}

// A stroke painted in a slice (issue 27 item 6): it acts on the branches under it in that plane —
// here the middle blob's, in the plane z = 7 through the three blobs' centres — whatever the view;
// one undo step; written back with its plane; a bad plane or a point off the grid changes nothing.
TEST_F(Editing, AStrokeInASliceActsOnTheBranchesUnderItInThatPlane) {
  const auto labelAt = [&](std::size_t x) { return bundle_.labels[lwv::voxelIndex(bundle_.volume.dims, x, 7, 7)]; };
  const lwv::BranchId left = labelAt(8), middle = labelAt(24), right = labelAt(40);
  ASSERT_TRUE(left != middle && middle != right);
  const std::string stroke =
      R"({"tool":"colorize","slice":{"axis":"z","index":7},"points":[[23,7],[25,8]],"brush":2,"color":[0,0,1],"strength":1,"scope":"local"})";
  const auto before = document_->table();
  run(R"({"version":1,"operations":[)" + stroke + "]}");
  const auto& after = document_->table();
  auto same = [&](lwv::BranchId b) { return std::equal(before.row(b), before.row(b) + before.bins(), after.row(b)); };
  EXPECT_FALSE(same(middle)) << "the blob under the stroke";
  EXPECT_TRUE(same(left) && same(right)) << "not the blobs elsewhere in the plane";
  EXPECT_EQ(document_->undoSteps(), 1u);
  document_->undo();
  EXPECT_TRUE(document_->table() == before);
  const Session session = parseSession(R"({"version":1,"operations":[)" + stroke + "]}", "s", host_, {10, 10});
  const auto& tool = std::get<ToolOperation>(session.operations[0]);
  ASSERT_TRUE(tool.slice.has_value()) << "its points lie outside the 10x10 image: they are the plane's voxels";
  EXPECT_EQ(*tool.slice, (SlicePlane{2, 7}));
  EXPECT_EQ(nlohmann::json::parse(writeSession(session))["operations"][0]["slice"], nlohmann::json::parse(R"({"axis":"z","index":7})"));
  EXPECT_THROW(parseSession(R"({"version":1,"operations":[{"tool":"colorize","slice":{"axis":"w","index":7},"points":[[1,1]]}]})", "s",
                            host_, view_),
               InputError);
  const auto undone = document_->table();
  for (const char* bad : {R"({"tool":"colorize","slice":{"axis":"z","index":16},"points":[[23,7]]})",
                          R"({"tool":"colorize","slice":{"axis":"x","index":3},"points":[[7,16.5]]})"}) {
    EXPECT_THROW(run(std::string(R"({"version":1,"operations":[)") + bad + "]}"), InputError) << bad;
    EXPECT_TRUE(document_->table() == undone) << bad;
  }
}

TEST_F(Editing, AViewEntryMovesTheCameraForTheStrokesAfterIt) {
  // Panned to blob C, a stroke at the image centre paints blob C (unpanned it would be blob B).
  const double radius = 0.5 * std::sqrt(47.0 * 47 + 15 * 15 + 15 * 15);
  const auto before = renderer_->render();
  run(R"({"version":1,"operations":[{"view":{"width":192,"height":64,"ortho":true,"pan":[)" + std::to_string((40.0 - 23.5) / radius) +
      R"(,0]}},{"tool":"colorize","points":[[94,32],[96,33],[98,32]],"color":[0,0,1],"strength":1}]})");
  EXPECT_EQ(renderer_->viewport().width, 192u);
  renderer_->setView(camera_, view_, {});
  const auto after = renderer_->render();
  EXPECT_FALSE(same(at(before, 40), at(after, 40))) << "blob C, under the centre of the panned view, changed";
  EXPECT_GT(at(after, 40)[2], at(after, 40)[0]) << "and turned blue";
  EXPECT_TRUE(same(at(before, 24), at(after, 24))) << "blob B did not";
}

TEST_F(Editing, ARolledViewEntryTurnsTheImageTheStrokesAfterItAreIn) {
  // Rolled half a turn, the image is upside down: a stroke where blob A shows unrolled lands on
  // blob C. The view frames the box (bounding radius 25.5, so 76.5 units across half the width).
  const double radius = 0.5 * std::sqrt(47.0 * 47 + 15 * 15 + 15 * 15);
  const double column = 96 - (40.0 - 23.5) / (3 * radius) * 96;
  const auto before = renderer_->render();
  run(R"({"version":1,"operations":[{"view":{"width":192,"height":64,"ortho":true,"roll":180}},)"
      R"({"tool":"colorize","points":[[)" + std::to_string(column - 1) + ",31],[" + std::to_string(column + 1) + R"(,33]],"color":[0,0,1],"strength":1}]})");
  EXPECT_DOUBLE_EQ(renderer_->camera().roll, 180.0);
  renderer_->setView(camera_, view_, {});
  const auto after = renderer_->render();
  EXPECT_FALSE(same(at(before, 40), at(after, 40))) << "blob C, under the stroke in the rolled view, changed";
  EXPECT_TRUE(same(at(before, 8), at(after, 8))) << "blob A, under it unrolled, did not";
  EXPECT_THROW(run(R"({"version":1,"operations":[{"view":{"roll":"up"}}]})"), InputError);
}

TEST_F(Editing, AWiderBrushLetsTheSeedRegionReachFurther) {
  // A short stroke on blob B's core: a 1-pixel brush seeds only the core, whose rays see a narrow
  // value range; a brush as wide as the blob seeds all of it, edges included.
  const auto original = document_->table();
  auto changedBins = [&] {
    std::size_t n = 0;
    for (std::size_t r = 0; r < original.rows(); ++r)
      for (std::size_t b = 0; b < original.bins(); ++b) n += !(document_->table().at(r, b) == original.at(r, b));
    return n;
  };
  const std::string c = std::to_string(columnOf(24));
  const std::string stroke = "[[" + c + ",31],[" + c + ",33]]";
  run(R"({"version":1,"operations":[{"tool":"colorize","points":)" + stroke + R"(,"color":[0,0,1],"brush":1}]})");
  const std::size_t narrow = changedBins();
  run(R"({"version":1,"operations":[{"command":"undo"},{"tool":"colorize","points":)" + stroke + R"(,"color":[0,0,1],"brush":30}]})");
  const std::size_t wide = changedBins();
  EXPECT_GT(narrow, 0u);
  EXPECT_GT(wide, narrow) << "narrow " << narrow << " bins, wide " << wide;
}

TEST_F(Editing, SelectCommandsReplaceAddAndRemoveAndUndo) {
  run(R"({"version":1,"operations":[{"command":"select","branches":[0]},{"command":"select","branches":[2],"mode":"add"}]})");
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{0, 2}));
  // An id the bundle lacks is refused before anything applies (issue 21: it was skipped silently).
  EXPECT_THROW(run(R"({"version":1,"operations":[{"command":"select","branches":[0],"mode":"remove"},{"command":"select","branches":[7]}]})"),
               InputError);
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{0, 2}));
  run(R"({"version":1,"operations":[{"command":"select","branches":[0],"mode":"remove"}]})");
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{2}));
  run(R"({"version":1,"operations":[{"command":"undo"}]})");
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{0, 2}));
}

TEST_F(Editing, SetTfGivesEveryUnlockedBranchTheTransferFunctionAsOneUndoStep) {
  const auto before = document_->table();
  run(R"({"version":1,"operations":[{"command":"select","branches":[1]},{"command":"lock"},
      {"command":"set-tf","points":[[0,0.2,0.4,0.6,0.5],[1,0.2,0.4,0.6,0.5]]}]})");
  EXPECT_FLOAT_EQ(document_->table().at(0, 100).a, 0.5f);
  EXPECT_FLOAT_EQ(document_->table().at(2, 200).g, 0.4f);
  for (std::size_t b = 0; b < before.bins(); ++b) ASSERT_TRUE(document_->table().at(1, b) == before.at(1, b)) << "locked branch 1 kept";
  run(R"({"version":1,"operations":[{"command":"undo"}]})");
  for (lwv::BranchId r = 0; r < before.rows(); ++r)
    for (std::size_t b = 0; b < before.bins(); ++b) ASSERT_TRUE(document_->table().at(r, b) == before.at(r, b));
}

TEST_F(Editing, SetTfWithBranchesSetsOnlyThoseUnlockedOnesAsOneUndoStep) {
  // The studio's TF panel edits the selection's curve: "branches" names whose tables change.
  const auto before = document_->table();
  auto sameRow = [&](lwv::BranchId r) {
    for (std::size_t b = 0; b < before.bins(); ++b)
      if (!(document_->table().at(r, b) == before.at(r, b))) return false;
    return true;
  };
  run(R"({"version":1,"operations":[{"command":"select","branches":[1]},{"command":"lock"},
      {"command":"set-tf","branches":[1,2],"points":[[0,0.2,0.4,0.6,0.5],[1,0.2,0.4,0.6,0.5]]}]})");
  EXPECT_FLOAT_EQ(document_->table().at(2, 200).g, 0.4f);
  EXPECT_TRUE(sameRow(0)) << "branch 0 not named";
  EXPECT_TRUE(sameRow(1)) << "locked branch 1 kept";
  run(R"({"version":1,"operations":[{"command":"undo"}]})");
  EXPECT_TRUE(sameRow(2));
  EXPECT_THROW(run(R"({"version":1,"operations":[{"command":"set-tf","branches":[99],"points":[[0,0,0,0,0]]}]})"), InputError)
      << "a branch the bundle lacks";
  EXPECT_THROW(run(R"({"version":1,"operations":[{"command":"set-tf","branches":[],"points":[[0,0,0,0,0]]}]})"), InputError);
  EXPECT_TRUE(sameRow(0) && sameRow(2)) << "nothing applied";
}

TEST_F(Editing, SetTf2dMakesTheWidgetsOneUndoStepDrawnOnlyOverTheirOwnPropertyAndDumped) {
  const std::string tablesBefore = dumpTables(document_->table());
  EXPECT_EQ(dumpTables(document_->table(), document_->widgets2D()), tablesBefore) << "no widgets: the dump as before";
  const auto before = renderer_->render();
  const std::string widget = R"({"command":"set-tf2d","tf2d":{"property":"gradient","widgets":[)"
                             R"({"shape":"rectangle","intensity":[0.0,1.0],"property":[0.0,1.0],"color":[1,0,0],"opacity":0.9}]}})";
  std::vector<OperationReport> report;
  editing_->run(parseSession(R"({"version":1,"operations":[)" + widget + "]}", "session", host_, view_), "session", &report);
  ASSERT_EQ(document_->widgets2D().function.widgets.size(), 1u);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_EQ(report[0].note, "1 2-D widgets over gradient") << "the report says what changed (the rows did not)";
  EXPECT_EQ(document_->undoSteps(), 1u);
  EXPECT_TRUE(renderer_->render().rgba == before.rgba) << "no property yet: nothing drawn, nothing refused";

  const FeatureField gradient = gradientMagnitude(bundle_.volume);
  renderer_->setProperty(gradient.values.data(), propertyKey(document_->widgets2D()));
  renderer_->setTables(document_->table());
  const auto with = renderer_->render();
  EXPECT_FALSE(with.rgba == before.rgba) << "drawn over their own property";
  renderer_->setProperty(gradient.values.data(), "susan 4 10 0.75");
  renderer_->setTables(document_->table());
  EXPECT_TRUE(renderer_->render().rgba == before.rgba) << "widgets over gradient magnitude never classify another property";
  renderer_->setProperty(gradient.values.data(), "gradient");
  renderer_->setTables(document_->table());
  EXPECT_TRUE(renderer_->render().rgba == with.rgba);

  const std::string dumped = dumpTables(document_->table(), document_->widgets2D());
  ASSERT_NE(dumped.find("\"widgets2d\""), std::string::npos);
  EXPECT_TRUE(parseTransferFunction2D(nlohmann::json::parse(dumped)["widgets2d"].dump(), "the dump") == document_->widgets2D());
  run(R"({"version":1,"operations":[{"command":"undo"}]})");
  EXPECT_TRUE(document_->widgets2D().function.empty());
  EXPECT_EQ(dumpTables(document_->table(), document_->widgets2D()), tablesBefore) << "undone exactly";
  EXPECT_TRUE(renderer_->render().rgba == before.rgba) << "and the image of before, bit for bit";

  // Written and read back to the same bits (floats that are not short decimals included).
  const std::string odd = R"({"version":1,"operations":[{"command":"set-tf2d","tf2d":{"property":"susan","susan":{"radius":2,"threshold":20,"k":0.5},)"
                          R"("widgets":[{"shape":"trapezoid","intensity":[0.1,0.7],"property":[0.3,0.9],"top":[0.2,0.6],"color":[0.1,0.2,0.3],)"
                          R"("opacity":0.333,"branches":[1,2]}]}}]})";
  const Session first = parseSession(odd, "s", host_, view_);
  const Session second = parseSession(writeSession(first), "w", host_, view_);
  EXPECT_TRUE(std::get<SetTf2dCommand>(second.operations[0]).tf2d == std::get<SetTf2dCommand>(first.operations[0]).tf2d);
  EXPECT_EQ(std::get<SetTf2dCommand>(second.operations[0]).tf2d.susan.radius, 2.0);
  EXPECT_EQ(writeSession(second), writeSession(first));

  const std::vector<std::pair<std::string, std::string>> bad{
      {R"({"command":"set-tf2d"})", "needs 'tf2d'"},
      {R"({"command":"set-tf2d","tf2d":{"widgets":[{"intensity":[0,1],"property":[0,1],"color":[1,0,0],"opacity":2}]}})", "opacity"},
      {R"({"command":"set-tf2d","tf2d":{"property":"density","widgets":[]}})", "susan or gradient"},
      {R"({"command":"set-tf2d","tf2d":{"widgets":[{"intensity":[0,1],"property":[0,1],"color":[1,0,0],"opacity":1,"branches":[99]}]}})",
       "branch 99 does not exist"},
  };
  for (const auto& [op, reason] : bad) {
    try {
      run(R"({"version":1,"operations":[)" + op + "]}");
      ADD_FAILURE() << "accepted: " << op;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << op << " → " << e.what();
      EXPECT_NE(std::string(e.what()).find("operation 0"), std::string::npos) << "names the operation: " << e.what();
    }
  }
  EXPECT_TRUE(document_->widgets2D().function.empty()) << "a refused session changes nothing";
}

TEST_F(Editing, StyleCommandsStyleTheSelectionRelightUndoAndTravelWithStyleTransfer) {
  const auto before = renderer_->render();
  EXPECT_THROW(run(R"({"version":1,"operations":[{"command":"style","style":{"color":[0,0,1]}}]})"), InputError)
      << "nothing selected";
  run(R"({"version":1,"operations":[{"command":"select","branches":[2]},
      {"command":"style","style":{"color":[0.1,0.2,1.0],"specular":0}}]})");
  ASSERT_EQ(document_->litSpheres().styles.size(), 1u);
  EXPECT_TRUE(document_->litSpheres().styles.count(2));
  lwv::RenderSettings shaded;
  shaded.threads = 1;
  renderer_->setView(camera_, view_, shaded);
  const auto styled = renderer_->render();
  const float* c = at(styled, 40);  // one of the blobs is branch 2
  const float* b = at(styled, 24);
  const bool cIsBranch2 = c[2] > c[0] + 0.1f;
  const bool bIsBranch2 = b[2] > b[0] + 0.1f;
  EXPECT_TRUE(cIsBranch2 != bIsBranch2) << "exactly one blob wears the blue style";
  // One light for all: changing it changes the styled blob, not the Phong ones.
  run(R"({"version":1,"operations":[{"command":"light","direction":[1,0,0.2]}]})");
  const auto relit = renderer_->render();
  const double moved = std::abs(at(relit, 40)[2] - at(styled, 40)[2]) + std::abs(at(relit, 24)[2] - at(styled, 24)[2]);
  EXPECT_GT(moved, 1e-3);
  EXPECT_EQ(at(relit, 8)[0], at(styled, 8)[0]) << "blob A keeps Phong shading";
  // Style transfer copies the style too.
  run(R"({"version":1,"operations":[{"command":"style-transfer","from":[2],"to":[0]}]})");
  EXPECT_TRUE(document_->litSpheres().styles.count(0));
  // Undo, exactly, back to no style.
  run(R"({"version":1,"operations":[{"command":"undo"},{"command":"undo"},{"command":"undo"}]})");
  EXPECT_TRUE(document_->litSpheres().styles.empty());
  EXPECT_TRUE(renderer_->render().rgba == before.rgba) << "the renderer is back to Phong everywhere, bit for bit";
  // Sessions keep styles: written and read back.
  const Session s = parseSession(R"({"version":1,"operations":[{"command":"style","style":{"color":[0.5,0.5,0.5],"contour":{"color":[0,0,0],"width":0.2}}},{"command":"style","style":null},{"command":"light","direction":[0,1,1]}]})",
                                 "s", host_, view_);
  EXPECT_EQ(writeSession(parseSession(writeSession(s), "w", host_, view_)), writeSession(s));
  EXPECT_FALSE(std::get<StyleCommand>(s.operations[1]).style) << "null removes";
}

namespace {

/// The largest difference between two tables' entries (colour and opacity), and between styles' brightness.
double tableDifference(const lwv::TransferFunctionTable& a, const lwv::TransferFunctionTable& b) {
  double d = 0;
  for (std::size_t r = 0; r < a.rows(); ++r) {
    for (std::size_t i = 0; i < a.bins(); ++i) {
      const auto &x = a.at(r, i), &y = b.at(r, i);
      d = std::max({d, std::abs(double{x.r} - y.r), std::abs(double{x.g} - y.g), std::abs(double{x.b} - y.b), std::abs(double{x.a} - y.a)});
    }
    d = std::max(d, std::abs(double{a.style(r).brightness} - b.style(r).brightness));
  }
  return d;
}

}  // namespace

TEST_F(Editing, AStrokeActsByItsPathNotByHowDenselyItWasSampled) {
  // Issue 24: the same straight stroke given with 5 or 25 points made different tables (as large a
  // difference as the change itself). A stroke is a path: 2, 5, 25 or 200 points along it agree.
  const auto initial = document_->table();
  auto strokeWith = [&](const std::string& tool, int points) {
    restart(initial);
    std::ostringstream json;  // (a stream: GCC 12 warns falsely on long string sums)
    json << R"({"version":1,"operations":[{)" << tool << R"(,"points":[)";
    for (int i = 0; i < points; ++i) json << (i ? "," : "") << "[" << columnOf(11 + 10.0 * i / (points - 1)) << "," << view_.height / 2.0 << "]";
    json << "]}]}";
    run(json.str());
    return document_->table();
  };
  for (const std::string tool : {R"("tool":"colorize","color":[0.1,0.3,1],"strength":0.6)",
                                 R"("tool":"brightness","mode":"darker","strength":0.8)",
                                 R"("tool":"eraser","strength":0.5)"}) {
    const auto two = strokeWith(tool, 2);
    const double change = tableDifference(two, initial);
    EXPECT_GT(change, 0.05) << tool << ": a stroke of two points acts";
    for (int points : {5, 25, 200}) EXPECT_LE(tableDifference(strokeWith(tool, points), two), 0.01 * change) << tool << ", " << points << " points";
  }
}

TEST_F(Editing, StrengthIsHowFarOneStrokeMovesWhatItCoversHoweverLongTheStroke) {
  // brightness darker at 0.8 went from 1 to 0.04 over a stroke of 5 points: it compounded per
  // paint step. Once per stroke now: 0.2 for a short stroke and for one five times as long.
  const auto initial = document_->table();
  for (const double length : {4.0, 20.0}) {
    restart(initial);
    std::ostringstream json;
    json << R"({"version":1,"operations":[{"tool":"brightness","mode":"darker","strength":0.8,"points":[[)" << columnOf(24 - length / 4)
         << "," << view_.height / 2.0 << "],[" << columnOf(24 + length / 4) << "," << view_.height / 2.0 << "]]}]}";
    run(json.str());
    std::size_t darkened = 0;
    for (lwv::BranchId b = 0; b < document_->table().rows(); ++b) {
      const float brightness = document_->table().style(b).brightness;
      if (brightness == 1.f) continue;
      ++darkened;
      EXPECT_FLOAT_EQ(brightness, 0.2f) << "branch " << b << ", a stroke of " << length << " voxels";
    }
    EXPECT_GE(darkened, 1u);
  }
  // Colour likewise: the entries a short and a long colorize stroke both cover end up the same.
  std::vector<lwv::TransferFunctionTable> painted;
  for (const double length : {4.0, 20.0}) {
    restart(initial);
    std::ostringstream json;
    json << R"({"version":1,"operations":[{"tool":"colorize","color":[0,0,1],"strength":0.5,"points":[[)" << columnOf(24 - length / 4) << ","
         << view_.height / 2.0 << "],[" << columnOf(24 + length / 4) << "," << view_.height / 2.0 << "]]}]}";
    run(json.str());
    painted.push_back(document_->table());
  }
  // (Inside the value ranges both strokes inferred: away from the ranges' fading edges, where a
  // short stroke's narrower range gives a bin less weight.)
  auto changedByBoth = [&](std::size_t r, long i) {
    if (i < 0 || i >= static_cast<long>(initial.bins())) return false;
    const auto bin = static_cast<std::size_t>(i);
    return !(painted[0].at(r, bin) == initial.at(r, bin)) && !(painted[1].at(r, bin) == initial.at(r, bin));
  };
  std::size_t both = 0;
  for (std::size_t r = 0; r < initial.rows(); ++r)
    for (std::size_t i = 0; i < initial.bins(); ++i) {
      bool inside = true;
      for (long k = -4; k <= 4; ++k) inside = inside && changedByBoth(r, static_cast<long>(i) + k);
      if (!inside) continue;
      ++both;
      EXPECT_EQ(painted[0].at(r, i), painted[1].at(r, i)) << "branch " << r << " bin " << i;
    }
  EXPECT_GT(both, 10u);
}

// ---- Issue 22: the editing model's behaviours, each against an independent reason ----

namespace {

// Rows of the table equal, entry for entry and style for style (a locked row must be byte-identical).
bool sameRow(const lwv::TransferFunctionTable& a, const lwv::TransferFunctionTable& b, lwv::BranchId r) {
  for (std::size_t i = 0; i < a.bins(); ++i) {
    const auto &x = a.at(r, i), &y = b.at(r, i);
    if (x.r != y.r || x.g != y.g || x.b != y.b || x.a != y.a) return false;
  }
  return a.style(r) == b.style(r);
}

class EditingModel : public Editing {
 protected:
  // The branch of the blob centred at x, read from the labels (not from a tool).
  lwv::BranchId blob(double x) const {
    return bundle_.labels[lwv::voxelIndex(bundle_.volume.dims, static_cast<std::uint32_t>(x), 7, 7)];
  }
  std::string select(std::initializer_list<double> blobs) const {
    std::ostringstream out;
    out << R"({"command":"select","branches":[)";
    for (double x : blobs) out << (x == *blobs.begin() ? "" : ",") << blob(x);
    out << "]}";
    return out.str();
  }
  std::string colorize(double x, const std::string& extra = "") const { return tool("colorize", x, R"("color":[0,0,1],"strength":0.9)" + extra); }
  // {"tool":NAME,PARAMETERS,"points":a stroke over the blob at x}
  std::string tool(const std::string& name, double x, const std::string& parameters) const {
    std::ostringstream out;
    out << R"({"tool":")" << name << "\"," << parameters << R"(,"points":)" << strokeOver(x) << "}";
    return out.str();
  }
  void runOps(const std::string& ops) { run(R"({"version":1,"operations":[)" + ops + "]}"); }
};

}  // namespace

TEST(ColorLab, HalfWayIsTheMidpointInLabNotInRgb) {
  // Black and white: L* 0 and 100, so half-way is L* = 50, a* = b* = 0: Y = ((50 + 16) / 116)³ =
  // 0.184187 on every channel (a linear-RGB blend would give 0.5).
  const Rgb grey = blendInLab({0, 0, 0}, {1, 1, 1}, 0.5);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(grey[k], 0.184187, 2e-4) << k;
  const Rgb quarter = blendInLab({0, 0, 0}, {1, 1, 1}, 0.25);  // L* = 25: Y = (41/116)³ = 0.044154
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(quarter[k], 0.044154, 2e-4) << k;
  // Near black the CIE formula is linear: Y = 0.005 (under 216/24389) gives L* = 24389/27 · 0.005 =
  // 4.5165; Y = 0.01 (over it) gives 116 · 0.01^(1/3) − 16 = 8.9914.
  EXPECT_NEAR(linearRgbToLab({0.005, 0.005, 0.005})[0], 4.5165, 0.002);
  EXPECT_NEAR(linearRgbToLab({0.01, 0.01, 0.01})[0], 8.9914, 0.002);
  // Red, published D65 value L*a*b* = (53.2408, 80.0925, 67.2032).
  const Rgb red = linearRgbToLab({1, 0, 0});
  EXPECT_NEAR(red[0], 53.2408, 0.01);
  EXPECT_NEAR(red[1], 80.0925, 0.02);
  EXPECT_NEAR(red[2], 67.2032, 0.02);
  // (0.8, 0.2, 0.1) is L*a*b* (63.3748, 38.5614, 37.2879), (0.1, 0.3, 0.6) is (59.8090, −3.5329,
  // −33.9775); their mean (61.5919, 17.5142, 1.6552) is linear RGB (0.457761, 0.253158, 0.289267)
  // — worked through the sRGB matrix and the CIE 15 formulas by hand (a script, not this code);
  // an RGB blend gives (0.45, 0.25, 0.35).
  const Rgb mid = blendInLab({0.8, 0.2, 0.1}, {0.1, 0.3, 0.6}, 0.5);
  EXPECT_NEAR(mid[0], 0.457761, 1e-4);
  EXPECT_NEAR(mid[1], 0.253158, 1e-4);
  EXPECT_NEAR(mid[2], 0.289267, 1e-4);
}

TEST(EditDocument, ANewEditAfterUndoLeavesNothingToRedo) {
  EditDocument doc(tableFrom(rampSpec(), 2));
  doc.beginEdit("first");
  doc.row(0)[10].a = 0.9f;
  doc.endEdit();
  doc.undo();
  ASSERT_TRUE(doc.canRedo());
  doc.beginEdit("second");
  doc.row(1)[20].a = 0.4f;
  doc.endEdit();
  const auto afterSecond = doc.table();
  EXPECT_FALSE(doc.canRedo()) << "the first edit's branch of history is gone";
  EXPECT_TRUE(doc.redo().empty());
  EXPECT_TRUE(doc.table() == afterSecond);
  EXPECT_NE(doc.table().at(0, 10).a, 0.9f) << "redo did not bring the undone edit back";
}

TEST_F(EditingModel, GroupScopeAndTheAutomaticScopeReachTheWholeGroupAndUngroupEndsIt) {
  const auto original = document_->table();
  runOps(select({8, 40}) + R"(,{"command":"group"},{"command":"select-none"},)" + colorize(8, R"(,"scope":"group")"));
  EXPECT_FALSE(sameRow(document_->table(), original, blob(8)));
  EXPECT_FALSE(sameRow(document_->table(), original, blob(40))) << "C is in A's group";
  EXPECT_TRUE(sameRow(document_->table(), original, blob(24)));
  const auto grouped = document_->table();
  runOps(R"({"command":"undo"})");
  runOps(colorize(8));  // no scope given: groups exist, so the group
  EXPECT_TRUE(document_->table() == grouped) << "the automatic scope is the group when there are groups";
  runOps(R"({"command":"undo"},)" + select({8}) + R"(,{"command":"ungroup"},{"command":"select-none"},)" + colorize(8));
  EXPECT_TRUE(document_->sets().groups.empty());
  EXPECT_FALSE(sameRow(document_->table(), original, blob(8)));
  EXPECT_TRUE(sameRow(document_->table(), original, blob(40))) << "ungrouped: local again";
}

TEST_F(EditingModel, LockedRowsAreByteIdenticalUnderEveryEditAndUnlockReleasesThem) {
  runOps(select({24}) + R"(,{"command":"lock"},{"command":"select-none"})");
  const auto locked = document_->table();
  const auto litBefore = document_->litSpheres();
  runOps(colorize(8, R"(,"scope":"global")"));
  EXPECT_TRUE(sameRow(document_->table(), locked, blob(24))) << "a global stroke";
  EXPECT_FALSE(sameRow(document_->table(), locked, blob(40))) << "the global stroke reached the unlocked";
  const auto afterGlobal = document_->table();
  runOps(colorize(24));
  EXPECT_TRUE(document_->table() == afterGlobal) << "a stroke right over the locked blob: it is no working branch";
  const auto beforeTransfer = document_->table();
  std::ostringstream transfer;
  transfer << R"({"command":"style-transfer","from":[)" << blob(8) << R"(],"to":[)" << blob(24) << "]}";
  runOps(transfer.str());
  EXPECT_TRUE(sameRow(document_->table(), beforeTransfer, blob(24))) << "style transfer onto a locked branch";
  runOps(select({24, 40}) + R"(,{"command":"style","style":{"color":[0,0,1]}})");
  EXPECT_EQ(document_->litSpheres().styles.count(blob(24)), litBefore.styles.count(blob(24))) << "no style on a locked branch";
  EXPECT_EQ(document_->litSpheres().styles.count(blob(40)), 1u);
  runOps(select({24}) + R"(,{"command":"unlock"},{"command":"select-none"},)" + colorize(24));
  EXPECT_TRUE(document_->sets().locks.empty());
  EXPECT_FALSE(sameRow(document_->table(), locked, blob(24))) << "unlocked, the stroke reaches it";
}

TEST_F(EditingModel, TheMagicWandCreatesExtendsAndRemoves) {
  auto wand = [&](double x, const std::string& mode) { runOps(tool("magic-wand", x, "\"mode\":\"" + mode + "\"")); };
  wand(8, "create");
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{blob(8)}));
  wand(40, "extend");
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{blob(8), blob(40)}));
  wand(8, "remove");
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{blob(40)}));
  wand(24, "create");
  EXPECT_EQ(document_->sets().selection, (std::set<lwv::BranchId>{blob(24)})) << "create replaces";
}

TEST_F(EditingModel, EraserIncreaseBrightnessBrighterAndSilhouetteRemoveGoTheirWay) {
  const auto original = document_->table();
  runOps(tool("eraser", 24, R"("mode":"increase","strength":1.0)"));
  const auto& t = document_->table();
  int raised = 0;
  for (std::size_t i = 0; i < t.bins(); ++i) {
    EXPECT_GE(t.at(blob(24), i).a, original.at(blob(24), i).a) << "bin " << i;
    raised += t.at(blob(24), i).a > original.at(blob(24), i).a;
  }
  EXPECT_GT(raised, 0);
  EXPECT_TRUE(sameRow(t, original, blob(8)));
  // Strength is per stroke, from the start style (docs/decisions.md, issue 24 item 1).
  runOps(tool("brightness", 8, R"("mode":"brighter","strength":0.3)"));
  EXPECT_FLOAT_EQ(document_->table().style(blob(8)).brightness, 1.3f);
  runOps(tool("silhouette", 40, R"("mode":"add","strength":0.5)") + "," + tool("silhouette", 40, R"("mode":"remove","strength":0.2)"));
  EXPECT_NEAR(document_->table().style(blob(40)).silhouette, 0.3f, 1e-6);
  runOps(tool("silhouette", 40, R"("mode":"remove","strength":1.0)"));
  EXPECT_EQ(document_->table().style(blob(40)).silhouette, 0.f) << "clamped at none";
}

// A stroke's last point, closer to the one before than the resampling keeps, is still where the
// stroke ends (issue 22's surviving mutant: it was dropped unnoticed). Points a pixel or more
// apart are kept as given, the close one in between is not.
TEST_F(Editing, AStrokeEndsWhereThePenLiftedEvenWhenItsLastPointIsCloseToTheOneBefore) {
  const double c = columnOf(23.5), r = view_.height / 2.0;
  const Session colorize = parseSession(
      R"({"version":1,"operations":[{"tool":"colorize","points":[[1,1]],"color":[0,0,1],"strength":1}]})", "session", host_, view_);
  ToolStroke stroke(strokeOptionsOf(std::get<ToolOperation>(colorize.operations.front())), host_, *document_, *renderer_);
  const std::vector<lwv::PixelPoint> given{{c - 6, r}, {c - 5.7, r}, {c, r}, {c + 0.4, r}};
  for (const auto& p : given) stroke.add(p);
  const std::vector<lwv::PixelPoint> recorded = stroke.points();
  ASSERT_EQ(recorded.size(), 3u) << "(c − 5.7) is within a pixel of (c − 6): dropped";
  EXPECT_EQ(recorded[0].x, c - 6);
  EXPECT_EQ(recorded[1].x, c);
  EXPECT_EQ(recorded[2].x, c + 0.4) << "the end, though within a pixel of the point before";
  stroke.finish();
}

