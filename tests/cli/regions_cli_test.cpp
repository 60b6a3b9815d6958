// What a user painting on real data expects of the regions, end to end through the command line:
// a colorize stroke on a saturated ball changes the ball and not the saturated tube tree it sits
// on. Voxels are counted through `lwv labels` and the tables of `lwv apply --dump-tf`, the
// stroke is placed through `lwv render --branch-map-json`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include <lwv/camera.hpp>

#include "feature_scenes.hpp"
#include "run_command.hpp"

using lwv::test::runLwv;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace {

void writeBytes(const std::filesystem::path& file, const void* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

std::vector<std::uint16_t> readLabels(const std::filesystem::path& file, std::size_t count) {
  std::vector<std::uint16_t> labels(count);
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(labels.data()), static_cast<std::streamsize>(count * 2));
  EXPECT_TRUE(in) << "labels of " << count << " voxels";
  return labels;
}

// The label that most voxels of feature f carry.
std::uint16_t mainLabel(const std::vector<std::uint16_t>& labels, const std::vector<std::uint8_t>& feature, int f) {
  std::map<std::uint16_t, std::size_t> count;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (feature[i] == f) ++count[labels[i]];
  return std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
}

// Per voxel: whether its branch's table entry at its value differs between two dumps.
std::vector<bool> changedVoxels(const lwv::kernel::Volume& volume, const std::vector<std::uint16_t>& labels,
                                const nlohmann::json& before, const nlohmann::json& after) {
  const std::size_t bins = before["bins"].get<std::size_t>();
  const auto view = volume.view();
  std::vector<bool> changed(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::size_t bin = std::min(bins - 1, static_cast<std::size_t>(view.normalizedAt(i) * static_cast<double>(bins)));
    changed[i] = before["branches"][labels[i]]["rgba"][bin] != after["branches"][labels[i]]["rgba"][bin];
  }
  return changed;
}

/// Writes the scene's volume as NAME_XxYxZ_uint8.raw and preprocesses it; returns the bundle.
std::string preprocessScene(const TempDir& dir, const lwv::test::FeatureScene& scene, const std::string& name) {
  const auto& d = scene.volume.dims;
  const auto raw = dir / (name + "_" + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]) + "_uint8.raw");
  writeBytes(raw, scene.volume.bytes.data(), scene.volume.bytes.size());
  const std::string bundle = (dir / (name + ".lwv")).string();
  EXPECT_EQ(runLwv("preprocess '" + raw.string() + "' -o '" + bundle + "'").exitCode, 0);
  return bundle;
}

/// The pixel where an index-space point appears in the command line's default camera, as [x,y].
nlohmann::json pixelOf(const lwv::Dims& dims, const lwv::Viewport& viewport, const lwv::Vec3& point) {
  double px = 0, py = 0;
  lwv::projectToPixel(lwv::framingCamera(dims, {1, 1, 1}, 0, 0, 1, false), viewport, point, px, py);
  return nlohmann::json::array({px, py});
}

}  // namespace

TEST(CliRegions, AColorizeStrokeOnASaturatedBallChangesTheBallAndNotTheTreeItSitsOn) {
  TempDir dir;
  const auto scene = lwv::test::saturatedTubeTreeWithBall();
  const auto& dims = scene.volume.dims;
  const auto raw = dir / "angio_72x72x48_uint8.raw";
  writeBytes(raw, scene.volume.bytes.data(), scene.volume.bytes.size());
  const std::string bundle = (dir / "angio.lwv").string();
  ASSERT_EQ(runLwv("preprocess '" + raw.string() + "' -o '" + bundle + "'").exitCode, 0);
  ASSERT_EQ(runLwv("labels '" + bundle + "' -o '" + (dir / "labels.raw").string() + "'").exitCode, 0);
  const auto labels = readLabels(dir / "labels.raw", lwv::voxelCount(dims));

  const auto ball = mainLabel(labels, scene.feature, 1);  // the ball's branch

  // A short stroke across the middle of the ball's pixels in the default view.
  const std::string view = " --width 240 --height 240";
  ASSERT_EQ(runLwv("render '" + bundle + "' -o '" + (dir / "r.png").string() + "'" + view + " --branch-map-json '" +
                   (dir / "ids.json").string() + "'")
                .exitCode,
            0);
  const auto ids = nlohmann::json::parse(lwv::test::readFile(dir / "ids.json"));
  double sx = 0, sy = 0, n = 0;
  const int width = ids["width"].get<int>();
  for (std::size_t p = 0; p < ids["ids"].size(); ++p)
    if (ids["ids"][p].get<int>() == ball) sx += static_cast<double>(p % width) + 0.5, sy += static_cast<double>(p / width) + 0.5, ++n;
  ASSERT_GT(n, 50) << "the ball is in view";
  sx /= n, sy /= n;
  writeFile(dir / "none.json", R"({"version":1,"operations":[]})");
  const nlohmann::json stroke{{"version", 1},
                              {"operations",
                               {{{"tool", "colorize"},
                                 {"color", {0, 0, 1}},
                                 {"strength", 1},
                                 {"points", {{sx - 4, sy}, {sx, sy + 1}, {sx + 4, sy}}}}}}};
  writeFile(dir / "stroke.json", stroke.dump());
  for (const char* name : {"none", "stroke"}) {
    const auto r = runLwv("apply '" + bundle + "' --session '" + (dir / (std::string(name) + ".json")).string() + "' -o '" +
                          (dir / (std::string(name) + ".png")).string() + "'" + view + " --dump-tf '" +
                          (dir / (std::string(name) + "-tf.json")).string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const auto changed = changedVoxels(scene.volume, labels, nlohmann::json::parse(lwv::test::readFile(dir / "none-tf.json")),
                                     nlohmann::json::parse(lwv::test::readFile(dir / "stroke-tf.json")));
  std::size_t ballVoxels = 0, ballChanged = 0, treeVoxels = 0, treeChanged = 0;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    if (scene.feature[i] == 1) ++ballVoxels, ballChanged += changed[i];
    if (scene.feature[i] == 2) ++treeVoxels, treeChanged += changed[i];
  }
  EXPECT_GE(static_cast<double>(ballChanged), 0.9 * static_cast<double>(ballVoxels)) << ballChanged << " of " << ballVoxels;
  EXPECT_LE(static_cast<double>(treeChanged), 0.1 * static_cast<double>(treeVoxels)) << treeChanged << " of " << treeVoxels;

  // Relabelled to a handful of branches, the ball keeps its branch and the voxels it grew into.
  const std::string few = (dir / "few.lwv").string();
  ASSERT_EQ(runLwv("relabel '" + bundle + "' --branches 3 -o '" + few + "'").exitCode, 0);
  ASSERT_EQ(runLwv("labels '" + few + "' -o '" + (dir / "few.raw").string() + "'").exitCode, 0);
  const auto relabelled = readLabels(dir / "few.raw", labels.size());
  std::map<std::uint16_t, std::size_t> kept;
  for (std::size_t i = 0; i < relabelled.size(); ++i)
    if (scene.feature[i] == 1) ++kept[relabelled[i]];
  const auto keptBall = std::max_element(kept.begin(), kept.end(), [](auto& a, auto& b) { return a.second < b.second; });
  EXPECT_NE(keptBall->first, 0u);
  EXPECT_GE(static_cast<double>(keptBall->second), 0.9 * static_cast<double>(ballVoxels));
}

TEST(CliRegions, TheRegionOptionsAreCheckedAndReported) {
  TempDir dir;
  const std::string sample = std::string(LWV_PROJECT_DATA_DIR) + "/tooth_103x94x161_uint8.raw.gz";
  const std::string bundle = (dir / "t.lwv").string();
  for (const char* bad : {"--min-blob-depth nan", "--min-blob-depth -1", "--noise-sigmas inf", "--ties random",
                          "--measure size"})
    EXPECT_EQ(runLwv("preprocess '" + sample + "' " + bad + " -o '" + bundle + "'").exitCode, 2) << bad;
  EXPECT_FALSE(std::filesystem::exists(bundle));
  ASSERT_EQ(runLwv("preprocess '" + sample + "' --branches 8 -o '" + bundle + "'").exitCode, 0);
  const auto r = runLwv("topology '" + bundle + "' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto t = nlohmann::json::parse(r.out);
  EXPECT_EQ(t["measure"], "hypervolume") << "the default";
  EXPECT_GT(t["noise_floor"].get<double>(), 0.0);
  ASSERT_EQ(t["branches"].size(), 8u);
  for (std::size_t i = 1; i < t["branches"].size(); ++i) {
    EXPECT_GE(t["branches"][i - 1]["importance"].get<double>() + (i == 1 ? 1e300 : 0.0), t["branches"][i]["importance"].get<double>())
        << "ids go by importance";
    EXPECT_GT(t["branches"][i]["hypervolume"].get<double>(), 0.0);
  }
}

TEST(CliRegions, ASplitCutsATubeTopologyKeepsWholeAndColorizeThenChangesOneSide) {
  TempDir dir;
  const auto scene = lwv::test::saturatedTube();
  const auto& dims = scene.volume.dims;
  const std::string bundle = preprocessScene(dir, scene, "tube");
  ASSERT_EQ(runLwv("labels '" + bundle + "' -o '" + (dir / "labels.raw").string() + "'").exitCode, 0);
  const auto labels = readLabels(dir / "labels.raw", lwv::voxelCount(dims));

  // Strokes in the default camera of a 240×180 view: across the tube at x = 30, along it from 40 to 52.
  auto at = [&](double x, double y) { return pixelOf(dims, {240, 180}, {x, y, (dims[2] - 1) / 2.0}); };
  const double yc = (dims[1] - 1) / 2.0;
  nlohmann::json across = nlohmann::json::array(), along = nlohmann::json::array();
  for (double y = yc - 9; y <= yc + 9; y += 0.5) across.push_back(at(30, y));
  for (double x = 40; x <= 52; x += 0.5) along.push_back(at(x, yc));
  const nlohmann::json split{{"split", across}};
  const nlohmann::json paint{{"tool", "colorize"}, {"color", {0, 0, 1}}, {"strength", 1}, {"points", along}};
  writeFile(dir / "split.json", nlohmann::json{{"version", 1}, {"operations", {split}}}.dump());
  writeFile(dir / "paint.json", nlohmann::json{{"version", 1}, {"operations", {split, paint}}}.dump());
  writeFile(dir / "undone.json", nlohmann::json{{"version", 1}, {"operations", {split, {{"command", "undo"}}}}}.dump());
  const std::string view = " --width 240 --height 180";
  for (const char* name : {"split", "paint", "undone"}) {
    const std::string n = name;
    const auto r = runLwv("apply '" + bundle + "' --session '" + (dir / (n + ".json")).string() + "' -o '" + (dir / (n + ".png")).string() +
                          "'" + view + " --dump-tf '" + (dir / (n + "-tf.json")).string() + "' --labels-out '" +
                          (dir / (n + "-labels.raw")).string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  EXPECT_EQ(readLabels(dir / "undone-labels.raw", labels.size()), labels) << "undo gives the bundle's regions back";
  const auto splitLabels = readLabels(dir / "split-labels.raw", labels.size());
  EXPECT_EQ(readLabels(dir / "paint-labels.raw", labels.size()), splitLabels);
  const auto changed = changedVoxels(scene.volume, splitLabels, nlohmann::json::parse(lwv::test::readFile(dir / "split-tf.json")),
                                     nlohmann::json::parse(lwv::test::readFile(dir / "paint-tf.json")));
  std::size_t near = 0, nearChanged = 0, far = 0, farChanged = 0;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    if (scene.feature[i] != 1) continue;
    const auto x = i % dims[0];
    if (x >= 33) ++near, nearChanged += changed[i];
    if (x <= 27) ++far, farChanged += changed[i];
  }
  EXPECT_GE(static_cast<double>(nearChanged), 0.9 * static_cast<double>(near)) << nearChanged << " of " << near;
  EXPECT_LE(static_cast<double>(farChanged), 0.02 * static_cast<double>(far)) << farChanged << " of " << far;
  // Without the split, the same stroke colours the whole tube: topology alone cannot tell the sides.
  writeFile(dir / "whole.json", nlohmann::json{{"version", 1}, {"operations", {paint}}}.dump());
  writeFile(dir / "none.json", R"({"version":1,"operations":[]})");
  for (const char* name : {"whole", "none"})
    ASSERT_EQ(runLwv("apply '" + bundle + "' --session '" + (dir / (std::string(name) + ".json")).string() + "' -o '" +
                     (dir / (std::string(name) + ".png")).string() + "'" + view + " --dump-tf '" +
                     (dir / (std::string(name) + "-tf.json")).string() + "'")
                  .exitCode,
              0);
  const auto whole = changedVoxels(scene.volume, labels, nlohmann::json::parse(lwv::test::readFile(dir / "none-tf.json")),
                                   nlohmann::json::parse(lwv::test::readFile(dir / "whole-tf.json")));
  std::size_t wholeFar = 0;
  for (std::size_t i = 0; i < whole.size(); ++i) wholeFar += scene.feature[i] == 1 && i % dims[0] <= 27 && whole[i];
  EXPECT_GE(static_cast<double>(wholeFar), 0.9 * static_cast<double>(far)) << "the scene needs the split";
}

TEST(CliRegions, AColorizeStrokeOnTheMiddleOfNestedShellsChangesThatShellAndNotTheOthers) {
  // Segmented data: every shell a plateau, nested, one inside the other — one branch from the
  // background to the core, so only the value ranges the stroke infers can tell the shells apart.
  TempDir dir;
  const auto scene = lwv::test::nestedShells();
  const auto& dims = scene.volume.dims;
  const std::string bundle = preprocessScene(dir, scene, "shells");
  ASSERT_EQ(runLwv("labels '" + bundle + "' -o '" + (dir / "labels.raw").string() + "'").exitCode, 0);
  const auto labels = readLabels(dir / "labels.raw", lwv::voxelCount(dims));
  // A short stroke over the middle shell in the default 240×240 view (half a radius from the
  // centre: the rays cross the outer shell, transparent under the default transfer function, and
  // the middle one, not the core).
  const double c = (dims[0] - 1) / 2.0, r = 17.0;
  nlohmann::json points = nlohmann::json::array();
  for (double y = c - 2; y <= c + 2; y += 0.5) points.push_back(pixelOf(dims, {240, 240}, {c + 0.5 * r, y, c}));
  writeFile(dir / "none.json", R"({"version":1,"operations":[]})");
  writeFile(dir / "stroke.json",
            nlohmann::json{{"version", 1},
                           {"operations", {{{"tool", "colorize"}, {"color", {1, 0, 0}}, {"strength", 1}, {"points", points}}}}}
                .dump());
  for (const char* name : {"none", "stroke"}) {
    const auto res = runLwv("apply '" + bundle + "' --session '" + (dir / (std::string(name) + ".json")).string() + "' -o '" +
                            (dir / (std::string(name) + ".png")).string() + "' --width 240 --height 240 --dump-tf '" +
                            (dir / (std::string(name) + "-tf.json")).string() + "'");
    ASSERT_EQ(res.exitCode, 0) << res.err;
  }
  const auto changed = changedVoxels(scene.volume, labels, nlohmann::json::parse(lwv::test::readFile(dir / "none-tf.json")),
                                     nlohmann::json::parse(lwv::test::readFile(dir / "stroke-tf.json")));
  std::size_t middle = 0, middleChanged = 0, others = 0, othersChanged = 0;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    if (scene.feature[i] == 2) ++middle, middleChanged += changed[i];
    if (scene.feature[i] == 1 || scene.feature[i] == 3) ++others, othersChanged += changed[i];
  }
  EXPECT_GE(static_cast<double>(middleChanged), 0.9 * static_cast<double>(middle)) << middleChanged << " of " << middle;
  EXPECT_LE(static_cast<double>(othersChanged), 0.1 * static_cast<double>(others)) << othersChanged << " of " << others;
}

TEST(CliReport, ApplyReportsWhatEachOperationHitAndWhyNothingChanged) {
  // Issue 24: strokes over the background exited 0 and changed nothing, silently; nobody could
  // tell what an operation hit without diffing --dump-tf. The report says, operation by operation.
  TempDir dir;
  const auto scene = lwv::test::saturatedTube();
  const auto& dims = scene.volume.dims;
  const std::string bundle = preprocessScene(dir, scene, "tube");
  auto at = [&](double x, double y) { return pixelOf(dims, {240, 180}, {x, y, (dims[2] - 1) / 2.0}); };
  const double yc = (dims[1] - 1) / 2.0;
  nlohmann::json along = nlohmann::json::array(), across = nlohmann::json::array();
  for (double x = 20; x <= 44; x += 1) along.push_back(at(x, yc));
  for (double y = yc - 9; y <= yc + 9; y += 1) across.push_back(at(30, y));
  const nlohmann::json paint{{"tool", "colorize"}, {"color", {0, 0, 1}}, {"strength", 1}, {"points", along}};
  const nlohmann::json operations = {
      paint,
      {{"tool", "colorize"}, {"color", {1, 0, 0}}, {"points", {{5, 5}, {30, 8}}}},  // the empty corner
      {{"command", "undo"}},
      {{"command", "undo"}},
      {{"split", across}},
      {{"command", "select-none"}},
      {{"sketch", {{60, 150}, {90, 151}, {120, 150}}}, {"color", {1, 1, 0}}},  // a straight line: no gesture
      {{"command", "undo"}},                                                   // the split
      {{"command", "light"}, {"direction", {1, 0, 1}}},
      {{"command", "undo"}},                                                   // the light: no table row changes
  };
  writeFile(dir / "s.json", nlohmann::json{{"version", 1}, {"operations", operations}}.dump());
  const auto r = runLwv("apply '" + bundle + "' --session '" + (dir / "s.json").string() + "' -o '" + (dir / "a.png").string() +
                        "' --width 240 --height 180 --report '" + (dir / "r.json").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto report = nlohmann::json::parse(lwv::test::readFile(dir / "r.json"))["operations"];
  ASSERT_EQ(report.size(), operations.size());
  for (std::size_t i = 0; i < report.size(); ++i) EXPECT_EQ(report[i]["index"], i);
  // The stroke along the tube: its branch, the bins of the saturated values, pixels of the view.
  EXPECT_EQ(report[0]["kind"], "colorize");
  ASSERT_EQ(report[0]["branches"].size(), 1u);
  ASSERT_FALSE(report[0]["bins"].empty());
  EXPECT_GE(report[0]["bins"].back()[1].get<int>(), 250) << "up to the saturated top";
  EXPECT_GT(report[0]["pixels"].get<int>(), 100);
  EXPECT_EQ(report[0]["note"], "");
  // Over nothing: no branch, and why.
  EXPECT_TRUE(report[1]["branches"].empty());
  EXPECT_EQ(report[1]["note"], "nothing visible under the stroke");
  EXPECT_EQ(report[2]["branches"], report[0]["branches"]) << "the undo gives the painted branch back";
  EXPECT_EQ(report[2]["pixels"], report[0]["pixels"]);
  EXPECT_EQ(report[3]["note"], "nothing to undo");
  EXPECT_EQ(report[4]["kind"], "split");
  EXPECT_EQ(report[4]["branches"].size(), 2u);
  EXPECT_NE(report[4]["note"].get<std::string>().find("cut branch"), std::string::npos);
  EXPECT_EQ(report[4]["pixels"], 0) << "a split alone changes no pixel";
  EXPECT_EQ(report[5]["note"], "changed nothing") << "nothing was selected";
  EXPECT_EQ(report[7]["branches"], report[4]["branches"]) << "undoing a split gives both branches";
  EXPECT_EQ(report[7]["note"], "");
  EXPECT_EQ(report[9]["note"], "") << "an undone light is something undone, though no row changed";
  EXPECT_EQ(report[6]["kind"], "colored-line");
  EXPECT_NE(report[6]["note"].get<std::string>().find("not recognised as a gesture (best guess"), std::string::npos) << report[6]["note"];
}

// Issue 24: a pigtail whose loop circles the aneurism (the ball) and whose tail runs on across the
// vessel tree removes the ball, not the tree its tail touches; the report says what it removed.
TEST(CliRegions, APigtailAroundTheBallRemovesTheBallNotTheTreeItsTailCrosses) {
  TempDir dir;
  const auto scene = lwv::test::saturatedTubeTreeWithBall();
  const auto& dims = scene.volume.dims;
  const std::string bundle = preprocessScene(dir, scene, "tree");
  ASSERT_EQ(runLwv("labels '" + bundle + "' -o '" + (dir / "labels.raw").string() + "'").exitCode, 0);
  const auto labels = readLabels(dir / "labels.raw", lwv::voxelCount(dims));
  const std::uint16_t ball = mainLabel(labels, scene.feature, 1), tree = mainLabel(labels, scene.feature, 2);
  ASSERT_NE(ball, tree) << "the ball is a region of its own (issue 20)";

  // In voxels at the ball's depth: a lead-in from the right, a spiral of radius 10–12 around the
  // ball's centre (36, 36) crossing it, then the tail down-left across the trunk and a branch.
  const double z = dims[2] / 2.0 - 4.0 + 2.5 + 7.0 * 0.7;
  auto at = [&](double x, double y) { return pixelOf(dims, {240, 180}, {x, y, z}); };
  nlohmann::json stroke = nlohmann::json::array();
  for (int k = 0; k <= 20; ++k) stroke.push_back(at(66 - k, 36));
  for (int k = 0; k <= 120; ++k) {
    const double t = (2 * M_PI + 0.6) * k / 120.0, r = 10 + 2 * t / (2 * M_PI);
    stroke.push_back(at(36 + r * std::cos(t), 36 + r * std::sin(t)));
  }
  const double ex = 36 + 12.2 * std::cos(0.6), ey = 36 + 12.2 * std::sin(0.6);
  for (int k = 1; k <= 40; ++k) stroke.push_back(at(ex + (8 - ex) * k / 40.0, ey + (60 - ey) * k / 40.0));
  writeFile(dir / "s.json", nlohmann::json{{"version", 1}, {"operations", {{{"sketch", stroke}}}}}.dump());
  const auto r = runLwv("apply '" + bundle + "' --session '" + (dir / "s.json").string() + "' -o '" + (dir / "a.png").string() +
                        "' --width 240 --height 180 --report '" + (dir / "r.json").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto report = nlohmann::json::parse(lwv::test::readFile(dir / "r.json"))["operations"];
  ASSERT_EQ(report.size(), 1u);
  EXPECT_EQ(report[0]["kind"], "pigtail") << report[0]["note"];
  EXPECT_EQ(report[0]["branches"], nlohmann::json::array({ball})) << "the ball only; the tree is branch " << tree;
  EXPECT_NE(report[0]["note"].get<std::string>().find("% of what the view showed"), std::string::npos) << report[0]["note"];
  EXPECT_EQ(report[0]["note"].get<std::string>().find("large removal"), std::string::npos) << report[0]["note"];
}
