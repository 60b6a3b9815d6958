// Gesture recognizers (real plugins) and the sketch operations they trigger.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "blob_scenes.hpp"
#include "bundle/bundle.hpp"
#include "core/common/input_error.hpp"
#include "render/transfer_function_spec.hpp"
#include "session/editing_session.hpp"
#include "session/session.hpp"
#include "editing/annotations.hpp"
#include "editing/sketch/ghost_camera.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "editing/sketch/straighten.hpp"
#include "stroke_generator.hpp"

using namespace lwv::kernel;
using lwv::test::makeStroke;
using lwv::test::StrokeStyle;

namespace {

class Gestures : public ::testing::Test {
 protected:
  void SetUp() override { host_.loadFrom({LWV_BUILD_PLUGIN_DIR}); }
  std::string recognise(const lwv::Stroke& s) { return recognizeSketch(host_, s, "stroke").gesture; }
  PluginHost host_;
};

}  // namespace

TEST_F(Gestures, RecogniseEachShapeAcrossScaleSpeedAndJitter) {
  const std::pair<const char*, const char*> cases[] = {{"pigtail", "pigtail"}, {"v", "drill-down"}, {"caret", "roll-up"},
                                                       {"arrow", "arrow"},     {"line", ""},         {"arc", ""},
                                                       {"wave", ""}};
  for (const auto& [shape, expected] : cases)
    for (double scale : {0.6, 1.0, 2.5})
      for (double jitter : {0.0, 0.8})
        for (double density : {0.3, 1.0, 4.0}) {
          StrokeStyle style;
          style.scale = scale, style.jitter = jitter, style.density = density;
          EXPECT_EQ(recognise(makeStroke(shape, style)), expected)
              << shape << " scale " << scale << " jitter " << jitter << " density " << density;
        }
}

TEST_F(Gestures, APigtailIsRecognisedInAnyOrientationChevronsOnlyUpright) {
  for (double degrees : {0.0, 30.0, 90.0, 180.0, 250.0}) {
    StrokeStyle style;
    style.rotation = degrees * 3.14159265358979 / 180;
    EXPECT_EQ(recognise(makeStroke("pigtail", style)), "pigtail") << degrees;
  }
  for (double degrees : {-20.0, 15.0}) {
    StrokeStyle style;
    style.rotation = degrees * 3.14159265358979 / 180;
    EXPECT_EQ(recognise(makeStroke("v", style)), "drill-down") << degrees;
  }
  for (double degrees : {0.0, 60.0, 135.0, 200.0, 300.0}) {
    StrokeStyle style;
    style.rotation = degrees * 3.14159265358979 / 180;
    EXPECT_EQ(recognise(makeStroke("arrow", style)), "arrow") << degrees;
  }
  StrokeStyle sideways;
  sideways.rotation = 3.14159265358979 / 2;
  EXPECT_EQ(recognise(makeStroke("v", sideways)), "") << "a V on its side is no drill-down";
}

TEST_F(Gestures, DegenerateStrokesAreRefusedWithAReasonAndHugeOnesWork) {
  auto reasonOf = [&](const lwv::Stroke& s) -> std::string {
    try {
      recognise(s);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(reasonOf({}).find("two distinct points"), std::string::npos);
  EXPECT_NE(reasonOf({{{5, 5, 0, 1}}}).find("two distinct points"), std::string::npos);
  EXPECT_NE(reasonOf({{{5, 5, 0, 1}, {5, 5, 0, 1}, {5, 5, 0, 1}}}).find("two distinct points"), std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(reasonOf({{{5, 5, 0, 1}, {nan, 5, 0, 1}}}).find("point 1 of the stroke is not finite"), std::string::npos);
  lwv::Stroke huge;
  for (int i = 0; i < 100000; ++i) huge.points.push_back({10 + i * 0.003, 20 + i * 0.001, 0, 1});
  EXPECT_EQ(reasonOf(huge), "") << "100 000 points: recognised (a line), no crash";
  EXPECT_EQ(recognise(huge), "");
  huge.points.resize(1000001, huge.points.back());
  EXPECT_NE(reasonOf(huge).find("more than 1 000 000 points"), std::string::npos);
  lwv::Stroke repeats = makeStroke("pigtail", {});
  const auto copy = repeats.points;
  repeats.points.clear();
  for (const auto& p : copy) repeats.points.insert(repeats.points.end(), 3, p);  // every point three times
  EXPECT_EQ(recognise(repeats), "pigtail");
}

namespace {

class Sketching : public Gestures {
 protected:
  void SetUp() override {
    Gestures::SetUp();
    bundle_ = lwv::test::threeBlobs();
    TransferFunctionSpec spec;
    spec.points = {{0.f, 0.f, 0.f, 0.f, 0.f}, {0.3f, 0.8f, 0.8f, 0.8f, 0.f}, {1.f, 0.9f, 0.9f, 0.9f, 0.5f}};
    editing_ = std::make_unique<EditingSession>(host_, bundle_, "cpu", tableFrom(spec, bundle_.branches.size()));
    document_ = &editing_->document();
    renderer_ = &editing_->renderer();
    auto camera = lwv::framingCamera(bundle_.volume.dims, bundle_.volume.spacing, 0, 0, 1, true);
    camera.orthoHalfHeight = 0.5 * 47 * view_.height / view_.width;
    renderer_->setView(camera, view_, {});
  }
  double column(double x) const { return x / 47.0 * view_.width; }
  // A shape centred on blob x, small enough to stay on it.
  std::string sketchOver(const std::string& shape, double x, double scale = 0.18) const {
    StrokeStyle s;
    s.cx = column(x), s.cy = view_.height / 2.0, s.scale = scale;
    std::string points;
    for (const auto& p : makeStroke(shape, s).points)
      points += (points.empty() ? "[" : ",[") + std::to_string(p.x) + "," + std::to_string(p.y) + "]";
    return points;
  }
  void run(const std::string& operations) {
    editing_->run(parseSession(R"({"version":1,"operations":[)" + operations + "]}", "session", host_, view_));
  }
  const float* at(const lwv::Image& image, double x) const {
    return image.pixel(static_cast<std::uint32_t>(column(x)), view_.height / 2);
  }

  Bundle bundle_;
  std::unique_ptr<EditingSession> editing_;
  EditDocument* document_ = nullptr;   // editing_'s
  RendererSession* renderer_ = nullptr;  // editing_'s
  lwv::Viewport view_{384, 128};
};

}  // namespace

TEST_F(Sketching, APigtailOverOneBlobMakesOnlyThatBlobVanish) {
  const auto before = renderer_->render();
  run(R"({"sketch":[)" + sketchOver("pigtail", 24) + "]}");
  const auto after = renderer_->render();
  EXPECT_GT(at(before, 24)[3], 0.3f);
  EXPECT_LT(at(after, 24)[3], 0.02f) << "blob B vanished";
  EXPECT_EQ(at(after, 8)[3], at(before, 8)[3]);
  EXPECT_EQ(at(after, 40)[3], at(before, 40)[3]);
}

TEST_F(Sketching, DrillDownShowsOnlyTheSelectionAndRollUpRestoresExactly) {
  const auto table = document_->table();
  const auto before = renderer_->render();
  run(R"({"tool":"magic-wand","points":[[)" + std::to_string(column(8)) + ",64],[" + std::to_string(column(8) + 2) +
      R"(,65]]},{"sketch":[)" + sketchOver("v", 24, 0.5) + "]}");
  const auto drilled = renderer_->render();
  EXPECT_EQ(at(drilled, 24)[3], 0.f);
  EXPECT_EQ(at(drilled, 40)[3], 0.f);
  EXPECT_EQ(at(drilled, 8)[3], at(before, 8)[3]) << "the selection stays";
  EXPECT_EQ(document_->sets().drillDown.size(), 1u);
  run(R"({"sketch":[)" + sketchOver("caret", 24, 0.5) + "]}");
  EXPECT_TRUE(document_->table() == table);
  EXPECT_TRUE(document_->sets().locks.empty());
  EXPECT_TRUE(renderer_->render().rgba == before.rgba);
  EXPECT_THROW(run(R"({"command":"roll-up"})"), InputError) << "nothing left to roll up";
}

// Issue 22: drill-downs nest. The inner level hides only what the outer one left visible, so
// each roll-up restores its own level: the outer level's hidden blob stays hidden after the
// first roll-up, and the second restores the table exactly. Fails when a level records (and so
// unhides) what an outer level hid and locked.
TEST_F(Sketching, NestedDrillDownsRollUpOneLevelAtATime) {
  const auto table = document_->table();
  const auto before = renderer_->render();
  const auto wand = [&](double x, const char* mode) {
    return R"({"tool":"magic-wand","mode":")" + std::string(mode) + R"(","points":[[)" + std::to_string(column(x)) + ",64],[" +
           std::to_string(column(x) + 2) + ",65]]}";
  };
  const std::string v = R"({"sketch":[)" + sketchOver("v", 24, 0.5) + "]}", caret = R"({"sketch":[)" + sketchOver("caret", 24, 0.5) + "]}";
  const auto visible = [&](const lwv::Image& image, double x) { return at(image, x)[3] == at(before, x)[3]; };
  const auto hidden = [&](const lwv::Image& image, double x) { return at(image, x)[3] == 0.f; };
  ASSERT_GT(at(before, 40)[3], 0.1f);
  run(wand(8, "create") + "," + wand(24, "extend") + "," + v);  // outer: keep A and B
  auto image = renderer_->render();
  EXPECT_TRUE(visible(image, 8) && visible(image, 24) && hidden(image, 40)) << "outer level: C hidden";
  run(R"({"command":"select-none"},)" + wand(8, "create") + "," + v);  // inner: keep A
  image = renderer_->render();
  EXPECT_TRUE(visible(image, 8) && hidden(image, 24) && hidden(image, 40)) << "inner level: only A";
  ASSERT_EQ(document_->sets().drillDown.size(), 2u);
  EXPECT_EQ(document_->sets().drillDown[1].size(), 1u) << "the inner level hid B alone, not C again";
  run(caret);
  image = renderer_->render();
  EXPECT_TRUE(visible(image, 8) && visible(image, 24)) << "the first roll-up restores B";
  EXPECT_TRUE(hidden(image, 40)) << "and leaves the outer level's C hidden";
  run(caret);
  EXPECT_TRUE(document_->table() == table) << "the second roll-up restores everything";
  EXPECT_TRUE(document_->sets().locks.empty());
  EXPECT_TRUE(renderer_->render().rgba == before.rgba);
}

// Issue 22 (survivor of the mutation sample): a pigtail over a grouped blob removes the group,
// and the share of the view it reports (what the studio asks about before a large removal) is
// the group's: the three equal blobs each fill a third of what the view shows, so one blob is
// about 1/3 and the group of two about 2/3. Fails when only the marked branch's share counts.
TEST_F(Sketching, APigtailsViewShareIsThatOfEveryBranchItRemoves) {
  const auto stroke = [&](double x) {
    StrokeStyle s;
    s.cx = column(x), s.cy = view_.height / 2.0, s.scale = 0.18;
    return makeStroke("pigtail", s);
  };
  const auto alone = pigtailRemoval(*document_, *renderer_, stroke(8));
  ASSERT_TRUE(alone.has_value());
  EXPECT_EQ(alone->branches.size(), 1u);
  EXPECT_NEAR(alone->viewShare, 1.0 / 3, 0.08) << "one of three equal blobs";
  run(R"({"tool":"magic-wand","points":[[)" + std::to_string(column(8)) + ",64],[" + std::to_string(column(8) + 2) +
      R"(,65]]},{"tool":"magic-wand","mode":"extend","points":[[)" + std::to_string(column(40)) + ",64],[" +
      std::to_string(column(40) + 2) + R"(,65]]},{"command":"group"},{"command":"select-none"})");
  const auto grouped = pigtailRemoval(*document_, *renderer_, stroke(8));
  ASSERT_TRUE(grouped.has_value());
  EXPECT_EQ(grouped->branches.size(), 2u) << "the group goes with it";
  EXPECT_NEAR(grouped->viewShare, 2 * alone->viewShare, 0.02) << "two equal blobs' shares";
}

TEST_F(Sketching, AnArrowOpensAGhostViewThatRollUpCloses) {
  const auto table = document_->table();
  const auto before = renderer_->render();
  run(R"({"tool":"magic-wand","points":[[)" + std::to_string(column(24)) + ",64],[" + std::to_string(column(24) + 2) +
      R"(,65]]},{"sketch":[)" + sketchOver("arrow", 24, 0.6) + "]}");
  ASSERT_EQ(document_->sets().ghostView.size(), 1u);
  const auto main = renderer_->render();
  EXPECT_LT(at(main, 24)[3], 0.5f * at(before, 24)[3]) << "the selection is ghosted in the main view";
  EXPECT_EQ(at(main, 8)[3], at(before, 8)[3]);
  // The ghost view shows the selection alone, as it was.
  renderer_->setTables(ghostViewTable(*document_, "ghost"));
  const auto ghost = renderer_->render();
  EXPECT_EQ(at(ghost, 24)[3], at(before, 24)[3]);
  EXPECT_EQ(at(ghost, 8)[3], 0.f);
  renderer_->setTables(document_->table());
  run(R"({"command":"roll-up"})");
  EXPECT_TRUE(document_->table() == table);
  EXPECT_TRUE(document_->sets().ghostView.empty());
  EXPECT_THROW(ghostViewTable(*document_, "ghost"), InputError);
}

TEST_F(Sketching, AnAnnotationIsAnchoredUnderItsStrokeDrawnAndUndoable) {
  run(R"({"annotate":[[)" + std::to_string(column(24)) + ",64],[" + std::to_string(column(24) + 3) + R"(,64]],"text":"b"})");
  ASSERT_EQ(document_->annotations().size(), 1u);
  const auto& a = document_->annotations()[0];
  EXPECT_NEAR(a.position[0], 24.0, 6.0) << "anchored in blob B";
  EXPECT_NEAR(a.position[1], 7.5, 6.0);
  EXPECT_EQ(a.text, "b");
  lwv::Image image = renderer_->render();
  auto camera = lwv::framingCamera(bundle_.volume.dims, bundle_.volume.spacing, 0, 0, 1, true);
  camera.orthoHalfHeight = 0.5 * 47 * view_.height / view_.width;
  drawAnnotations(image, document_->annotations(), camera, view_, bundle_.volume.spacing);
  double px = 0, py = 0;
  ASSERT_TRUE(lwv::projectToPixel(camera, view_, a.position, px, py));
  const float* mark = image.pixel(static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py));
  EXPECT_FLOAT_EQ(mark[3], 1.f);
  EXPECT_EQ(mark[0], kAnnotationInk[0]) << "the marker is drawn where the anchor appears";
  run(R"({"command":"undo"})");
  EXPECT_TRUE(document_->annotations().empty());
  EXPECT_THROW(run(R"({"annotate":[[1,1],[2,2]],"text":"nothing here"})"), InputError) << "nothing visible there";
  EXPECT_THROW(run(R"({"annotate":[[1,1]]})"), InputError) << "no text";
}

TEST_F(Sketching, AColoredLineColoursTheFeatureUnderIt) {
  const auto before = renderer_->render();
  run(R"({"sketch":[)" + sketchOver("line", 40) + R"(],"color":[0,1,0]})");
  const auto after = renderer_->render();
  EXPECT_GT(at(after, 40)[1], at(after, 40)[0] + 0.05f);
  EXPECT_EQ(at(after, 8)[1], at(before, 8)[1]);
}

namespace {

// A pigtail whose loop circles blob C (centre x ≈ 327 px) and whose tail runs on to the left,
// straight across blob B (x ≈ 196): a lead-in, a spiral of radius 36–44 px around C, then the tail.
std::string pigtailAroundCWithItsTailAcrossB() {
  lwv::Stroke s;
  const auto add = [&](double x, double y) { s.points.push_back({x, y, 0, 1}); };
  for (int k = 0; k < 10; ++k) add(380 - 1.7 * k, 40 + 2.4 * k);
  for (int k = 0; k <= 120; ++k) {
    const double t = (2 * M_PI + 0.5) * k / 120.0, r = 36 + 8 * t / (2 * M_PI);
    add(327 + r * std::cos(t), 64 + r * std::sin(t));
  }
  const auto end = s.points.back();
  for (int k = 1; k <= 60; ++k) add(end.x + (150 - end.x) * k / 60.0, end.y + (64 - end.y) * k / 60.0);
  std::string points;
  for (const auto& p : s.points) points += (points.empty() ? "[" : ",[") + std::to_string(p.x) + "," + std::to_string(p.y) + "]";
  return points;
}

}  // namespace

TEST_F(Sketching, APigtailRemovesWhatItsLoopCirclesNotWhatItsTailCrosses) {
  const auto before = renderer_->render();
  ASSERT_GT(at(before, 40)[3], 0.3f);
  ASSERT_GT(at(before, 24)[3], 0.3f);
  const std::string stroke = pigtailAroundCWithItsTailAcrossB();
  const auto parsed = parseSession(R"({"version":1,"operations":[{"sketch":[)" + stroke + "]}]}", "session", host_, view_);
  ASSERT_EQ(recognise(strokeThrough(std::get<SketchOperation>(parsed.operations.at(0)).points)), "pigtail");
  run(R"({"sketch":[)" + stroke + "]}");
  const auto after = renderer_->render();
  EXPECT_LT(at(after, 40)[3], 0.02f) << "blob C, inside the loop, vanished";
  EXPECT_EQ(at(after, 24)[3], at(before, 24)[3]) << "blob B, under the tail only, stays";
  EXPECT_EQ(at(after, 8)[3], at(before, 8)[3]);
}

TEST_F(Sketching, AnArrowWithSourceAndDestinationStrokesTransfersTheColourStyle) {
  const auto table = document_->table();
  run(R"({"tool":"colorize","points":[[60,60],[64,62],[68,64],[72,66]],"color":[0,1,0],"strength":1.0})");
  const auto coloured = renderer_->render();
  ASSERT_GT(at(coloured, 8)[1], at(coloured, 8)[0] + 0.1f) << "blob A is green";
  const auto painted = document_->table();
  run(R"({"sketch":[)" + sketchOver("arrow", 24, 0.6) +
      R"(],"source":[[62,60],[66,62],[70,64]],"destination":[[322,60],[326,62],[330,64]]})");
  const auto after = renderer_->render();
  EXPECT_GT(at(after, 40)[1], at(after, 40)[0] + 0.1f) << "blob C took blob A's colours";
  EXPECT_EQ(at(after, 24)[1], at(coloured, 24)[1]) << "blob B is not involved";
  EXPECT_TRUE(document_->sets().ghostView.empty()) << "a style transfer, not a ghost view";
  run(R"({"command":"undo"})");
  EXPECT_TRUE(document_->table() == painted) << "one undo step, exact";
  EXPECT_THROW(run(R"({"sketch":[)" + sketchOver("arrow", 24, 0.6) +
                   R"(],"source":[[62,60],[66,62]],"destination":[[64,61],[68,63]]})"),
               InputError)
      << "source and destination on the same feature";
  EXPECT_TRUE(document_->table() == painted);
  EXPECT_THROW(run(R"({"sketch":[)" + sketchOver("line", 24) + R"(],"source":[[62,60],[66,62]],"destination":[[322,60],[326,62]]})"),
               InputError)
      << "source and destination follow an arrow only";
  EXPECT_THROW(run(R"({"sketch":[)" + sketchOver("arrow", 24, 0.6) + R"(],"source":[[62,60],[66,62]]})"), InputError)
      << "both strokes are needed";
  (void)table;
}

TEST(Straightening, TheLargestLoopIsTheClosedPathBetweenTwoCrossingSegments) {
  // Right along y = 0, up, left, then down through the first segment at (5, 0): a 5 × 10 loop.
  lwv::Stroke s;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {10, 0}, {10, 10}, {5, 10}, {5, -5}})
    s.points.push_back({x, y, 0, 1});
  const auto loop = largestLoop(s, 256);
  ASSERT_GE(loop.size(), 4u);
  double twiceArea = 0, minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto& a = loop[i];
    const auto& b = loop[(i + 1) % loop.size()];
    twiceArea += a.x * b.y - b.x * a.y;
    minX = std::min(minX, a.x), maxX = std::max(maxX, a.x), minY = std::min(minY, a.y), maxY = std::max(maxY, a.y);
  }
  EXPECT_NEAR(std::abs(twiceArea) / 2, 50.0, 1.0);
  EXPECT_NEAR(minX, 5.0, 0.2);
  EXPECT_NEAR(maxX, 10.0, 0.01);
  EXPECT_NEAR(minY, 0.0, 0.01);
  EXPECT_NEAR(maxY, 10.0, 0.01);
  // It starts where the segments cross, (5, 0) exactly: found as a crossing, not as two points
  // that happen to come close (the fallback for loops that only touch).
  EXPECT_TRUE(std::any_of(loop.begin(), loop.end(), [](const auto& p) { return std::abs(p.x - 5) < 1e-9 && std::abs(p.y) < 1e-9; }));
  lwv::Stroke straight;
  for (int k = 0; k < 10; ++k) straight.points.push_back({double(k), 2.0 * k, 0, 1});
  EXPECT_TRUE(largestLoop(straight).empty());
}

TEST(Straightening, CutsLoopsOutAndLeavesAStraightStrokeStraight) {
  lwv::Stroke loop;  // along y = 0 with a loop of radius 10 above, crossing the line
  for (int i = 0; i <= 40; ++i) loop.points.push_back({-40.0 + i, 0, 0, 1});
  for (int i = 0; i <= 60; ++i) {
    const double a = -3.14159265 / 2 + 2 * 3.14159265 * i / 60.0;
    loop.points.push_back({10 * std::cos(a) + 4.0 * i / 60.0, -10 - 10 * std::sin(a), 0, 1});
  }
  for (int i = 0; i <= 40; ++i) loop.points.push_back({4.0 + i, 0, 0, 1});
  const auto straight = straightenStroke(loop);
  double highest = 0;
  for (const auto& p : straight.points) highest = std::max(highest, -p.y);
  EXPECT_LT(highest, 2.0) << "the loop (up to y = -20) is gone";
  EXPECT_NEAR(straight.points.front().x, -40, 1e-9);
  EXPECT_NEAR(straight.points.back().x, 44, 1e-9) << "the ends stay";

  lwv::Stroke line;
  for (int i = 0; i <= 10; ++i) line.points.push_back({3.0 * i, 2.0 * i, 0.1 * i, 1});
  for (const auto& p : straightenStroke(line).points) EXPECT_NEAR(p.y, 2.0 * p.x / 3.0, 1e-9);

  lwv::Stroke still{{{5, 5, 0, 1}, {5, 5, 1, 1}}};
  EXPECT_EQ(straightenStroke(still).points.size(), 2u) << "zero length: as it is";
  EXPECT_TRUE(straightenStroke(lwv::Stroke{}).points.empty());

  // Issue 22 (survivors of the mutation sample): the smallest window averages each inner point
  // with its two neighbours (a smoothing of 2/16 at 16 samples: a half window of 1), the ends
  // kept; and a stroke shorter than a pixel is still resampled, not returned as it is.
  lwv::Stroke zigzag;
  for (int k = 0; k < 16; ++k) zigzag.points.push_back({10.0 * k, k % 2 ? 10.0 : -10.0, 0.1 * k, 1});
  const auto plain = straightenStroke(zigzag, 16, 0.0).points, smoothed = straightenStroke(zigzag, 16, 2.0 / 16).points;
  ASSERT_EQ(plain.size(), 16u);
  ASSERT_EQ(smoothed.size(), 16u);
  EXPECT_NEAR(smoothed.front().x, plain.front().x, 1e-9);
  EXPECT_NEAR(smoothed.back().y, plain.back().y, 1e-9);
  for (std::size_t i = 1; i + 1 < plain.size(); ++i) {
    EXPECT_NEAR(smoothed[i].x, (plain[i - 1].x + plain[i].x + plain[i + 1].x) / 3, 1e-9) << i;
    EXPECT_NEAR(smoothed[i].y, (plain[i - 1].y + plain[i].y + plain[i + 1].y) / 3, 1e-9) << i;
  }
  const lwv::Stroke tiny{{{5, 5, 0, 1}, {5.5, 5, 1, 1}}};
  const auto resampled = straightenStroke(tiny, 16).points;
  ASSERT_EQ(resampled.size(), 16u) << "half a pixel long: still a stroke of its own length";
  EXPECT_NEAR(resampled.back().x, 5.5, 1e-9);
}

TEST_F(Sketching, TheGhostViewFramesItsBranchesSoThatItsZoomAndPanAreAboutThem) {
  // Issue 24: the ghost view aimed at the volume's centre, not at the selection: --ghost-zoom 5
  // gave an all-black image. It frames the bounding box of its branches' voxels now.
  run(R"({"tool":"magic-wand","points":[[)" + std::to_string(column(8)) + ",64],[" + std::to_string(column(8) + 2) +
      R"(,65]]},{"sketch":[)" + sketchOver("arrow", 24, 0.6) + "]}");
  ASSERT_EQ(document_->sets().ghostView.size(), 1u);
  renderer_->setTables(ghostViewTable(*document_, "ghost"));
  const lwv::Viewport vp{96, 96};
  auto centreAlpha = [&](const lwv::Camera& camera) {
    renderer_->setView(camera, vp, {});
    return renderer_->render().pixel(48, 48)[3];
  };
  SessionView ghost;
  ghost.zoom = 5;
  const auto [lo, hi] = boundingBoxOf(renderer_->labels(), document_->sets().ghostView);
  EXPECT_NEAR(0.5 * (lo[0] + hi[0]), 8.0, 2.5) << "the first blob's box";
  EXPECT_GT(centreAlpha(ghostCamera(renderer_->labels(), document_->sets().ghostView, bundle_.volume.spacing, ghost)), 0.3f);
  EXPECT_EQ(centreAlpha(lwv::framingCamera(bundle_.volume.dims, bundle_.volume.spacing, 0, 0, 5, false)), 0.f)
      << "the whole volume's framing looks at the middle blob, not in the ghost view";
  ghost.panX = 0.9;
  EXPECT_LT(centreAlpha(ghostCamera(renderer_->labels(), document_->sets().ghostView, bundle_.volume.spacing, ghost)), 0.05f)
      << "a pan of most of a radius moves the blob off the centre";
  renderer_->setTables(document_->table());
}

namespace {

// Strokes through corner points, one point a pixel: the boundaries of each gesture's definition,
// drawn exactly (the hand-drawn set in hand_strokes_test.cpp covers the variation).
lwv::Stroke through(const std::vector<std::pair<double, double>>& corners) {
  lwv::Stroke s;
  s.points.push_back({corners[0].first, corners[0].second, 0, 1});
  for (std::size_t i = 1; i < corners.size(); ++i) {
    const auto [x0, y0] = corners[i - 1];
    const auto [x1, y1] = corners[i];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(x1 - x0, y1 - y0))));
    for (int k = 1; k <= n; ++k) s.points.push_back({x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n, 0, 1});
  }
  return s;
}

// A line along +x with a loop of `radius` at x = 0 (a circle drawn above the line from its bottom).
lwv::Stroke lineWithLoop(double radius) {
  std::vector<std::pair<double, double>> c{{-100, 0}, {0, 0}};
  const double pi = 3.14159265358979;
  for (int k = 1; k <= 48; ++k) c.emplace_back(0.2 * radius * k / 48 + radius * std::sin(2 * pi * k / 48), -radius * (1 - std::cos(2 * pi * k / 48)));
  c.emplace_back(100, 0);
  return through(c);
}

// A V (or Λ for tip = -1) with arms of `lengthA`, `lengthB` at `halfOpening` from the bisector,
// which leans `lean` from vertical (radians); `bow`: each arm bulges by that share of its length.
lwv::Stroke chevron(double lengthA, double lengthB, double halfOpening, double lean, double bow = 0, int tip = 1) {
  const double pi = 3.14159265358979;
  std::vector<std::pair<double, double>> c;
  auto arm = [&](double length, double side, bool toTip) {
    const double dir = lean + side * halfOpening;  // from straight up (V) / down (Λ)
    const double ex = length * std::sin(dir), ey = -tip * length * std::cos(dir);
    for (int k = 0; k <= 20; ++k) {
      const double t = toTip ? 1 - k / 20.0 : k / 20.0;
      const double off = bow * length * std::sin(pi * t);  // bulge perpendicular to the arm
      c.emplace_back(200 + t * ex + off * std::cos(dir) * side, 150 + t * ey + off * std::sin(dir) * side * tip);
    }
  };
  arm(lengthA, -1, true);
  arm(lengthB, +1, false);
  return through(c);
}

}  // namespace

TEST_F(Gestures, APigtailsLoopIsATenthToMostOfTheStrokeWithStrokeOnBothSidesAndArea) {
  EXPECT_EQ(recognise(lineWithLoop(25)), "pigtail");
  EXPECT_EQ(recognise(lineWithLoop(2)), "") << "a loop of 12 px in a 200-px line is a jitter knot";
  // Out 60 px, back over itself 1 px off, across the line and on: it crosses itself, but the
  // loop it closes is a sliver.
  EXPECT_EQ(recognise(through({{-20, 0}, {60, 0}, {20, 1}, {20, -1}, {100, -1}})), "") << "a retraced stretch encloses nothing";
  // A closed arrow head crosses the shaft at its end: a loop with stroke on one side only.
  EXPECT_EQ(recognise(through({{0, 0}, {200, 0}, {170, -20}, {170, 20}, {205, -3}})), "arrow");
  EXPECT_EQ(recognise(through({{0, 0}, {200, 0}, {170, -20}, {170, 20}, {205, -3}, {210, -8}})), "arrow");
}

TEST_F(Gestures, AChevronHasStraightArmsOfSimilarLengthRisingFromASharpTip) {
  const double deg = 3.14159265358979 / 180;
  EXPECT_EQ(recognise(chevron(100, 100, 25 * deg, 0)), "drill-down");
  EXPECT_EQ(recognise(chevron(100, 100, 25 * deg, 0, 0, -1)), "roll-up");
  EXPECT_EQ(recognise(chevron(60, 100, 25 * deg, 10 * deg)), "drill-down") << "uneven arms, 3:5";
  EXPECT_EQ(recognise(chevron(40, 100, 40 * deg, 10 * deg)), "") << "a checkmark: the first stroke under half the second";
  EXPECT_EQ(recognise(chevron(100, 100, 5 * deg, 55 * deg)), "") << "a narrow V leaning 55°: not upright within 45°";
  EXPECT_EQ(recognise(chevron(100, 100, 60 * deg, 0)), "") << "arms 120° apart: no sharp turn";
  EXPECT_EQ(recognise(chevron(100, 70, 45 * deg, 40 * deg)), "") << "an L leaning 40°: its foot runs 85° off vertical";
  EXPECT_EQ(recognise(chevron(100, 100, 20 * deg, 0, 0.1)), "drill-down") << "arms bowed by a tenth";
  EXPECT_EQ(recognise(chevron(100, 100, 20 * deg, 0, 0.35)), "") << "arms bowed by a third: no V";
}

TEST_F(Gestures, AnArrowHasAStraightShaftAndAHeadOfBarbsFoldedBack) {
  // Issue 24: a 140-px shaft with 15-px barbs was not recognised.
  EXPECT_EQ(recognise(through({{0, 0}, {140, 0}, {127, -7.5}, {140, 0}, {127, 7.5}})), "arrow") << "two barbs, out and back";
  EXPECT_EQ(recognise(through({{0, 0}, {140, 0}, {127, -7.5}, {127, 7.5}, {140, 0}})), "arrow") << "a closed head";
  EXPECT_EQ(recognise(through({{0, 0}, {140, 0}, {127, -7.5}})), "arrow") << "a single barb";
  EXPECT_EQ(recognise(through({{0, 0}, {200, 0}, {196, -2}})), "") << "a 4-px pen-up hook is no head";
  EXPECT_EQ(recognise(through({{0, 0}, {150, 0}, {150, 60}})), "") << "an L: its foot turns 90°";
  EXPECT_EQ(recognise(through({{0, 0}, {150, 0}, {134.5, 58}})), "") << "a turn of 105°: the end is 75° off the reversed shaft";
  EXPECT_EQ(recognise(through({{0, 0}, {150, 0}, {120, 1}})), "") << "the end drawn back along the shaft";
  std::vector<std::pair<double, double>> bowed;
  for (int i = 0; i <= 30; ++i) bowed.emplace_back(5.0 * i, 0.00356 * (5.0 * i) * (150 - 5.0 * i));  // sagitta 20 px
  bowed.emplace_back(125, 20);
  EXPECT_EQ(recognise(through(bowed)), "") << "a bowed shaft";
  for (auto& [x, y] : bowed) y *= 0.15;
  bowed.back() = {125, -15};
  EXPECT_EQ(recognise(through(bowed)), "arrow") << "a shaft bowed by 3 px";
}
