// End-to-end tests of the `lwv` executable against ../shared/CLI.md: exit codes, one-line errors,
// JSON documents.
#include <set>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

using lwv::test::runLwv;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace {

const std::string kSample = std::string(LWV_PROJECT_DATA_DIR) + "/tooth_103x94x161_uint8.raw.gz";

int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

void expectBadInput(const std::string& args, const std::string& reason) {
  const auto r = runLwv(args);
  EXPECT_EQ(r.signal, 0) << args;
  EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("lwv: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << args << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace

TEST(CliInfo, ReportsTheShippedSampleAsJson) {
  const auto r = runLwv("info '" + kSample + "' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["dims"], nlohmann::json({103, 94, 161}));
  EXPECT_EQ(j["type"], "uint8");
  EXPECT_EQ(j["spacing"], nlohmann::json({1.0, 1.0, 1.0}));
  EXPECT_EQ(j["range"], nlohmann::json({0.0, 255.0}));
  EXPECT_EQ(j["nonfinite"], 0);
}

TEST(CliInfo, FlagsDescribeARawFileWithoutANameConvention) {
  TempDir dir;
  writeFile(dir / "plain.bin", std::string("\x00\x01\x00\x02\x00\x03", 6));
  const auto r =
      runLwv("info '" + (dir / "plain.bin").string() + "' --dims 3 1 1 --type uint16 --big-endian --spacing 1 2 3 --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["range"], nlohmann::json({1.0, 3.0}));
  EXPECT_EQ(j["spacing"], nlohmann::json({1.0, 2.0, 3.0}));
}

TEST(CliInfo, BadVolumesGetOneLineAndExitOne) {
  TempDir dir;
  writeFile(dir / "v_4x4x4_uint8.raw", std::string(10, 'x'));
  writeFile(dir / "v.nrrd", "NRRD0004\ntype: complex\n\n");
  writeFile(dir / "v_4x4x4_uint8.raw.gz", "not gzip at all");
  writeFile(dir / "f_2x1x1_float32.raw", std::string("\x00\x00\xc0\x7f\x00\x00\x80\x3f", 8));
  expectBadInput("info '" + (dir / "missing.raw").string() + "'", "no such file");
  expectBadInput("info '" + (dir / "v_4x4x4_uint8.raw").string() + "'", "does not match");
  expectBadInput("info '" + (dir / "v.nrrd").string() + "'", "unsupported NRRD type 'complex'");
  expectBadInput("info '" + (dir / "v_4x4x4_uint8.raw.gz").string() + "'", "corrupt compressed data");
  expectBadInput("info '" + (dir / "v_4x4x4_uint8.raw").string() + "' --dims 100000 100000 100000",
                 "exceeds the limit");
  expectBadInput("info '" + (dir / "v_4x4x4_uint8.raw").string() + "' --dims 0 4 4", "dimension 0 is 0");
  expectBadInput("info '" + (dir / "f_2x1x1_float32.raw").string() + "' --nonfinite reject", "NaN or infinite");
  const auto replaced = runLwv("info '" + (dir / "f_2x1x1_float32.raw").string() + "' --json");
  ASSERT_EQ(replaced.exitCode, 0) << replaced.err;
  EXPECT_EQ(nlohmann::json::parse(replaced.out)["nonfinite"], 1);
}

TEST(CliUsage, BadUsageExitsTwoAndHelpExitsZero) {
  for (const std::string args : {"", "bogus", "info", "info a.raw --type uint32", "info a.raw --dims 1 2",
                                 "plugins --frobnicate"}) {
    const auto r = runLwv(args);
    EXPECT_EQ(r.signal, 0) << args;
    EXPECT_EQ(r.exitCode, 2) << "'" << args << "'\n" << r.err;
  }
  for (const std::string args : {"--help", "info --help", "plugins --help"}) {
    const auto r = runLwv(args);
    EXPECT_EQ(r.exitCode, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
}

TEST(CliPlugins, ListsEveryFixtureWithStatusAndReason) {
  const auto r = runLwv("plugins --json", "LWV_PLUGIN_PATH='" LWV_FIXTURE_PLUGIN_DIR "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::map<std::string, nlohmann::json> byFile;
  for (const auto& p : j["plugins"]) byFile[std::filesystem::path(p["file"].get<std::string>()).filename()] = p;
  ASSERT_TRUE(byFile.count("fixture_good_tool.so") && byFile.count("fixture_not_a_library.so"));
  const auto& broken = byFile["fixture_not_a_library.so"];
  EXPECT_EQ(broken["status"], "error");
  EXPECT_TRUE(broken["kind"].is_null());
  EXPECT_NE(broken["error"].get<std::string>().find("not a loadable library"), std::string::npos);
  EXPECT_EQ(byFile["fixture_wrong_abi_major.so"]["abi"], "99.0");
  EXPECT_EQ(byFile["fixture_no_entry.so"]["status"], "error");
  // How far each got: the loader, the entry, the ABI, the factory.
  EXPECT_EQ(broken["state"], "found");
  EXPECT_EQ(byFile["fixture_no_entry.so"]["state"], "opened");
  EXPECT_EQ(byFile["fixture_wrong_abi_major.so"]["state"], "described");
  EXPECT_EQ(byFile["fixture_throwing_factory.so"]["state"], "accepted");
  EXPECT_EQ(byFile["fixture_abi_1_2_renderer.so"]["state"], "ready");
  EXPECT_EQ(byFile["fixture_legacy_alias.so"]["state"], "ready");
  int ok = 0;
  for (const auto& [file, p] : byFile) {
    EXPECT_TRUE(p.contains("file") && p.contains("kind") && p.contains("name") && p.contains("version") &&
                p.contains("abi") && p.contains("status") && p.contains("error"));
    if (p["status"] == "ok") {
      EXPECT_TRUE(p["error"].is_null());
      ++ok;
    }
  }
  EXPECT_GE(ok, 1);
  // Each broken plugin is reported once on stderr, by file.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), static_cast<long>(byFile.size() - ok)) << r.err;
}

TEST(CliTopology, PreprocessTopologyLabelsAndRelabelOnTheSample) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string();
  const auto pre = runLwv("preprocess '" + kSample + "' --branches 24 -o '" + bundle + "' --json --progress");
  ASSERT_EQ(pre.exitCode, 0) << pre.err;
  const auto timings = nlohmann::json::parse(pre.out)["timings"];
  for (const char* stage : {"read", "sort", "merge_trees", "contour_tree", "branches", "labels", "write", "total"})
    EXPECT_TRUE(timings.contains(stage) && timings[stage].get<double>() >= 0.0) << stage;
  EXPECT_FALSE(pre.err.empty()) << "progress goes to stderr";

  const auto topo = runLwv("topology '" + bundle + "' --json");
  ASSERT_EQ(topo.exitCode, 0) << topo.err;
  const auto branches = nlohmann::json::parse(topo.out)["branches"];
  ASSERT_EQ(branches.size(), 24u);
  const auto& root = branches[0];
  EXPECT_EQ(root["kind"], "root");
  EXPECT_EQ(root["extremum"]["value"], 255.0);
  EXPECT_EQ(root["saddle"]["value"], 0.0);
  std::uint64_t voxels = 0;
  for (const auto& b : branches) {
    for (const char* key : {"id", "parent", "kind", "extremum", "saddle", "persistence", "voxels"})
      EXPECT_TRUE(b.contains(key)) << key;
    EXPECT_NEAR(b["persistence"].get<double>(),
                std::abs(b["extremum"]["value"].get<double>() - b["saddle"]["value"].get<double>()), 1e-9);
    voxels += b["voxels"].get<std::uint64_t>();
  }
  EXPECT_EQ(voxels, 103u * 94u * 161u);

  const auto labels = runLwv("labels '" + bundle + "' -o '" + (dir / "labels.raw").string() + "'");
  ASSERT_EQ(labels.exitCode, 0) << labels.err;
  const std::string raw = lwv::test::readFile(dir / "labels.raw");
  ASSERT_EQ(raw.size(), 2u * 103 * 94 * 161);

  // Relabelling to 8 branches gives the labels preprocessing with 8 gives.
  ASSERT_EQ(runLwv("relabel '" + bundle + "' --branches 8").exitCode, 0);
  ASSERT_EQ(runLwv("labels '" + bundle + "' -o '" + (dir / "relabelled.raw").string() + "'").exitCode, 0);
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 8 -o '" + (dir / "eight.lwv").string() + "'").exitCode, 0);
  ASSERT_EQ(runLwv("labels '" + (dir / "eight.lwv").string() + "' -o '" + (dir / "eight.raw").string() + "'").exitCode, 0);
  EXPECT_TRUE(lwv::test::readFile(dir / "relabelled.raw") == lwv::test::readFile(dir / "eight.raw"));
}

TEST(CliTopology, BadBundlesAndVolumesGetOneLineAndExitOne) {
  TempDir dir;
  writeFile(dir / "fake.lwv", "not a bundle at all");
  expectBadInput("topology '" + (dir / "fake.lwv").string() + "'", "not an lwv bundle");
  expectBadInput("labels '" + (dir / "missing.lwv").string() + "' -o '" + (dir / "l.raw").string() + "'",
                 "no such file");
  expectBadInput("relabel '" + (dir / "fake.lwv").string() + "' --branches 3", "not an lwv bundle");
  expectBadInput("preprocess '" + (dir / "missing.raw").string() + "' -o '" + (dir / "x.lwv").string() + "'",
                 "no such file");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.lwv"));
  EXPECT_EQ(runLwv("preprocess '" + kSample + "'").exitCode, 2) << "-o is required";
  EXPECT_EQ(runLwv("preprocess '" + kSample + "' -o x.lwv --branches -3").exitCode, 2);
}

TEST(CliRender, RendersTheSampleToAPngWithAlpha) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string(), png = (dir / "tooth.png").string();
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 8 -o '" + bundle + "'").exitCode, 0);
  const auto r = runLwv("render '" + bundle + "' -o '" + png + "' --width 64 --height 48 --frames 3 --stats");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["renderer"], "cpu");
  EXPECT_EQ(stats["frames"], 3);
  EXPECT_GT(stats["median_ms"].get<double>(), 0.0);
  EXPECT_EQ(stats["rays"], 64 * 48);
  EXPECT_EQ(stats["layout"], "float") << "issue 28: the renderer's layout, chosen from the memory available";
  EXPECT_EQ(stats["gradients"], "on the fly");
  EXPECT_EQ(stats["voxel_bytes"], 7 * 103 * 94 * 161) << "float scalars, labels and cell maxima";
  const std::string bytes = lwv::test::readFile(png);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(bytes[25], 6) << "colour type 6: RGBA";
  const std::string map = (dir / "map.png").string();
  ASSERT_EQ(runLwv("render '" + bundle + "' -o '" + png + "' --width 64 --height 48 --branch-map '" + map + "'").exitCode, 0);
  EXPECT_EQ(lwv::test::readFile(map).substr(1, 3), "PNG") << "--branch-map writes the topology picture";
  // A TF file, reference quality, a background, and the other knobs.
  writeFile(dir / "tf.json", "{\"points\":[[0,0,0,0,0],[0.5,1,0.5,0.2,0.1],[1,1,1,1,0.8]]}");
  const auto ref = runLwv("render '" + bundle + "' -o '" + png + "' --width 32 --height 24 --tf '" +
                          (dir / "tf.json").string() +
                          "' --quality reference --background 0,0,0,1 --label-mode classified --gradient precomputed --ortho");
  EXPECT_EQ(ref.exitCode, 0) << ref.err;
}

TEST(CliBench, TheRenderSweepMeasuresEveryKnobAgainstTheReference) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string(), csv = (dir / "sweep.csv").string();
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 8 -o '" + bundle + "'").exitCode, 0);
  const auto r = runLwv("bench render '" + bundle + "' --width 48 --height 36 --steps 0.5,2 --ert 1 --scales 1 "
                        "--label-modes nearest --skipping on --gradients on-the-fly,precomputed --frames 1 "
                        "--reference-step 0.5 --json --csv '" + csv + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["settings"].size(), 4u) << "2 steps × 2 gradient modes";
  std::set<std::string> gradients;
  for (const auto& row : j["settings"]) {
    gradients.insert(row["gradients"].get<std::string>());
    EXPECT_GE(row["rmse"].get<double>(), 0.0);
    EXPECT_GT(row["samples"].get<double>(), 0.0);
    if (row["step"] == 0.5 && row["gradients"] == "on-the-fly") {
      EXPECT_LT(row["rmse"].get<double>(), 1e-4) << "the reference's own step and gradients: float against double only";
    }
    if (row["step"] == 2.0) {
      EXPECT_GT(row["rmse"].get<double>(), 1e-4) << "a coarser step costs accuracy";
    }
  }
  EXPECT_EQ(gradients, (std::set<std::string>{"on-the-fly", "precomputed"}));
  EXPECT_EQ(lwv::test::readFile(csv).substr(0, 44), "step,label_mode,ert,skipping,gradients,image");
  const auto bad = runLwv("bench render '" + bundle + "' --gradients sideways");
  EXPECT_EQ(bad.exitCode, 2) << "a usage error";
  EXPECT_NE(bad.err.find("--gradients"), std::string::npos) << bad.err;
}

TEST(CliRender, BadRenderInputGetsOneLine) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string();
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 4 -o '" + bundle + "'").exitCode, 0);
  writeFile(dir / "bad.json", "{\"points\":[[0.5,1,1,1,2]]}");
  expectBadInput("render '" + bundle + "' -o x.png --tf '" + (dir / "bad.json").string() + "'", "outside [0,1]");
  writeFile(dir / "order.json", "{\"points\":[[0.5,1,1,1,1],[0.2,0,0,0,0]]}");
  expectBadInput("render '" + bundle + "' -o x.png --tf '" + (dir / "order.json").string() + "'", "ascending");
  expectBadInput("render '" + bundle + "' -o x.png --renderer nope", "renderer plugin 'nope': not found");
  expectBadInput("render '" + (dir / "none.lwv").string() + "' -o x.png", "no such file");
  EXPECT_FALSE(std::filesystem::exists("x.png"));
}

TEST(CliApply, AScriptedEditIsDeterministicAndBadSessionsAreRefused) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string();
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 16 -o '" + bundle + "'").exitCode, 0);
  const std::string session = std::string(LWV_PROJECT_DATA_DIR) + "/sessions/tooth-crown-blue.json";
  for (const char* name : {"a", "b"}) {
    const auto r = runLwv("apply '" + bundle + "' --session '" + session + "' -o '" + (dir / (std::string(name) + ".png")).string() +
                          "' --azimuth 30 --elevation 20 --dump-tf '" + (dir / (std::string(name) + ".json")).string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const std::string a = lwv::test::readFile(dir / "a.json");
  EXPECT_EQ(a, lwv::test::readFile(dir / "b.json")) << "--dump-tf is deterministic";
  EXPECT_EQ(nlohmann::json::parse(a)["branches"].size(), 16u);
  writeFile(dir / "bad.json", R"({"version":1,"operations":[{"tool":"colorize","points":[[9000,1]]}]})");
  expectBadInput("apply '" + bundle + "' --session '" + (dir / "bad.json").string() + "' -o '" + (dir / "c.png").string() + "'",
                 "operation 0");
  EXPECT_FALSE(std::filesystem::exists(dir / "c.png"));
}

TEST(CliHistogram2d, WritesTheIsAndIgmSpacesAndCachesTheSusanFieldBesideTheBundle) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string(), png = (dir / "is.png").string();
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 4 -o '" + bundle + "'").exitCode, 0);
  const auto before = std::filesystem::file_size(bundle);
  const auto r = runLwv("histogram2d '" + bundle + "' --space is -o '" + png + "' --json --radius 2");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["space"], "is");
  EXPECT_EQ(j["x"], "intensity");
  EXPECT_EQ(j["y"], "susan");
  ASSERT_EQ(j["counts"].size(), 256u);
  ASSERT_EQ(j["counts"][0].size(), 256u);
  std::uint64_t total = 0;
  for (const auto& row : j["counts"])
    for (const auto& c : row) total += c.get<std::uint64_t>();
  EXPECT_EQ(total + j["excluded"]["border"].get<std::uint64_t>(), 103u * 94u * 161u) << "every voxel counted once or left out";
  EXPECT_EQ(j["excluded"]["border"].get<std::uint64_t>(), 103u * 94u * 161u - 101u * 92u * 159u) << "δ = 2: one voxel deep";
  EXPECT_TRUE(j["background_columns"].is_array());
  EXPECT_EQ(std::filesystem::file_size(bundle), before) << "the bundle is only read (issue 21)";
  EXPECT_TRUE(std::filesystem::exists(bundle + ".susan")) << "the SUSAN field is cached beside the bundle";
  EXPECT_EQ(lwv::test::readFile(png).substr(1, 3), "PNG");
  const auto igm = runLwv("histogram2d '" + bundle + "' --space igm -o '" + png + "' --json");
  ASSERT_EQ(igm.exitCode, 0) << igm.err;
  EXPECT_EQ(nlohmann::json::parse(igm.out)["y"], "gradient");
  EXPECT_EQ(runLwv("histogram2d '" + bundle + "' --space xyz -o '" + png + "'").exitCode, 2);
  const auto one = runLwv("histogram2d '" + bundle + "' --space igm -o '" + png + "' --json --branches 1");
  ASSERT_EQ(one.exitCode, 0) << one.err;
  EXPECT_GT(nlohmann::json::parse(one.out)["excluded"]["outside_branches"].get<std::uint64_t>(), 0u);
  expectBadInput("histogram2d '" + bundle + "' --space igm -o '" + png + "' --branches 9", "no branch 9");
  EXPECT_EQ(runLwv("histogram2d '" + bundle + "' --space igm -o '" + png + "' --branches x").exitCode, 2);
  expectBadInput("histogram2d '" + (dir / "none.lwv").string() + "' --space is -o x.png", "no such file");
}

TEST(CliGallery, WritesSixCandidatesAndRefinesAChosenOne) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string(), first = (dir / "g0").string(), second = (dir / "g1").string();
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 4 -o '" + bundle + "'").exitCode, 0);
  auto r = runLwv("gallery '" + bundle + "' -o '" + first + "' --width 64 --height 48 --method vpt");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto summary = nlohmann::json::parse(lwv::test::readFile(dir / "g0" / "gallery.json"));
  EXPECT_EQ(summary["iteration"], 0);
  ASSERT_EQ(summary["peaks"].size(), 6u) << "the tooth's histogram has at least six separated peaks";
  ASSERT_EQ(summary["candidates"].size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(lwv::test::readFile(dir / "g0" / ("candidate-" + std::to_string(i) + ".png")).substr(1, 3), "PNG");
    EXPECT_GE(summary["candidates"][i]["frames"].get<int>(), 2) << "progressive: at least two frames to compare";
  }
  const auto candidate = (dir / "g0" / "candidate-2.json").string();
  const auto tf = nlohmann::json::parse(lwv::test::readFile(candidate));
  EXPECT_DOUBLE_EQ(tf["gallery"]["bumps"][2]["height"].get<double>(), 0.3) << "candidate 2 lowers bump 2";
  EXPECT_EQ(runLwv("render '" + bundle + "' -o '" + (dir / "c.png").string() + "' --width 32 --height 24 --tf '" + candidate + "'").exitCode, 0)
      << "every candidate is an ordinary --tf file, editable";
  r = runLwv("gallery '" + bundle + "' -o '" + second + "' --width 64 --height 48 --from '" + candidate + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto refined = nlohmann::json::parse(lwv::test::readFile(dir / "g1" / "gallery.json"));
  EXPECT_EQ(refined["iteration"], 1);
  EXPECT_EQ(refined["refined_bump"], 0);
  const auto last = nlohmann::json::parse(lwv::test::readFile(dir / "g1" / "candidate-5.json"));
  EXPECT_NEAR(last["gallery"]["bumps"][0]["height"].get<double>(), 0.0, 1e-9) << "the sixth height of the refined bump: gone";
  EXPECT_DOUBLE_EQ(last["gallery"]["bumps"][2]["height"].get<double>(), 0.3) << "the chosen candidate's other bumps stay";
  writeFile(dir / "junk.json", "{\"points\":[[0,0,0,0,0]]}");
  expectBadInput("gallery '" + bundle + "' -o '" + second + "' --from '" + (dir / "junk.json").string() + "'", "not a gallery candidate");
  EXPECT_EQ(runLwv("gallery '" + bundle + "' -o '" + second + "' --method paper").exitCode, 2) << "reveal or vpt";
}

TEST(CliGallery, TheRevealDefaultGivesDistinctCandidatesWithTheBackgroundTransparentAndAContactSheet) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string(), out = (dir / "g").string();
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 4 -o '" + bundle + "'").exitCode, 0);
  const auto r = runLwv("gallery '" + bundle + "' -o '" + out + "' --width 64 --height 48");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto summary = nlohmann::json::parse(lwv::test::readFile(dir / "g" / "gallery.json"));
  EXPECT_EQ(summary["method"], "reveal");
  ASSERT_EQ(summary["candidates"].size(), 6u);
  EXPECT_EQ(summary["distinct"], 6) << "pairwise image RMSE > 0.01";
  int backgrounds = 0;
  for (const auto& b : summary["bumps"])
    if (b["background"].get<bool>()) {
      ++backgrounds;
      EXPECT_DOUBLE_EQ(b["height"].get<double>(), 0.0) << "starts transparent";
    }
  EXPECT_EQ(backgrounds, 1) << "what surrounds the tooth fills the border";
  for (const auto& c : summary["candidates"]) EXPECT_NE(c["shows"], "flat");
  EXPECT_EQ(lwv::test::readFile(dir / "g" / "gallery.png").substr(1, 3), "PNG");
  const auto tf = nlohmann::json::parse(lwv::test::readFile(dir / "g" / "candidate-0.json"));
  for (const auto& b : tf["gallery"]["bumps"]) EXPECT_GE(b["thickness"].get<double>(), 1.0);
  writeFile(dir / "thin.json", R"({"gallery":{"iteration":0,"bumps":[{"center":0.5,"height":1,"color":[1,1,1],"thickness":0}]}})");
  expectBadInput("gallery '" + bundle + "' -o '" + out + "' --from '" + (dir / "thin.json").string() + "'", "thickness");
}

TEST(CliStyle, WritesASphereMapTransparentOutsideTheDiscAndRefusesBadStyles) {
  TempDir dir;
  const std::string png = (dir / "s.png").string();
  auto r = runLwv("style -o '" + png + "' --size 64 --color 0.2,0.4,0.8 --light 0.3,0.5,0.8 --contour 0,0,0,0.1 --central-transparency 0.5,0.2");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string bytes = lwv::test::readFile(png);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(bytes[25], 6) << "RGBA";
  expectBadInput("style -o '" + png + "' --light 0,0,0", "light direction");
  expectBadInput("style -o '" + png + "' --color 2,0,0", "colour components");
  expectBadInput("style -o '" + png + "' --texture '" + (dir / "none.png").string() + "'", "cannot read the texture");
}

// Issue 28: before a large allocation lwv checks that it fits in the memory available
// (LWV_MEMORY_LIMIT stands in for the system's figure here) and otherwise refuses in one line
// naming the need and the limit, exit 1, leaving no output. Fails first on the code before,
// which preprocessed whatever it was given (and was killed by the kernel when memory ran out).
TEST(CliMemory, AVolumeThatDoesNotFitIsRefusedInOneLineNamingTheNeedAndTheLimit) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string();
  const auto refused = [&](const std::string& args, const std::string& limit, const std::string& reason) {
    const auto r = runLwv(args, "LWV_MEMORY_LIMIT=" + limit);
    EXPECT_EQ(r.signal, 0) << args;
    EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << args << "\n" << r.err;
  };
  // The tooth: 1 558 802 voxels of 1 byte, preprocessing's peak at least 10 B per voxel.
  refused("preprocess '" + kSample + "' -o '" + bundle + "'", "1M",
          "not enough memory: reading the voxels needs 1.5 MiB, 1.0 MiB available (LWV_MEMORY_LIMIT)");
  refused("preprocess '" + kSample + "' -o '" + bundle + "'", "12M",
          "tooth_103x94x161_uint8.raw.gz: not enough memory: preprocessing needs 14.9 MiB, 12.0 MiB available (LWV_MEMORY_LIMIT)");
  EXPECT_FALSE(std::filesystem::exists(bundle)) << "no output from a refused run";
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 8 -o '" + bundle + "'").exitCode, 0);
  refused("render '" + bundle + "' -o '" + (dir / "t.png").string() + "'", "4M", "not enough memory: reading the bundle needs");
  EXPECT_FALSE(std::filesystem::exists(dir / "t.png"));
  const auto fits = runLwv("preprocess '" + kSample + "' --branches 8 -o '" + (dir / "again.lwv").string() + "'",
                           "LWV_MEMORY_LIMIT=64M");
  EXPECT_EQ(fits.exitCode, 0) << fits.err;
  // A limit that is no size is a usage error, not a limit of 0 bytes.
  for (const char* bad : {"12X", "M", "-5", "1.5G"}) {
    const auto r = runLwv("info '" + kSample + "'", std::string("LWV_MEMORY_LIMIT=") + bad);
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("LWV_MEMORY_LIMIT: not a size"), std::string::npos) << r.err;
  }
}

// lwv bench bundle (issue 28): both formats' sizes and times for a synthetic scan, which is made
// the same for a seed; one of VOLUME and --generate is a usage error's reason.
TEST(CliBench, TheBundleBenchReportsBothFormatsOfASyntheticScan) {
  TempDir dir;
  const auto r = runLwv("bench bundle --generate 20 --repeat 1 --json --dir '" + dir.path().string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["voxels"], 8000);
  EXPECT_GT(j["format_2"]["bytes"].get<double>(), j["format_3"]["bytes"].get<double>());
  EXPECT_GT(j["format_3"]["write_seconds"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "the bundles written are removed";
  const auto again = nlohmann::json::parse(runLwv("bench bundle --generate 20 --repeat 1 --json --dir '" + dir.path().string() + "'").out);
  EXPECT_EQ(again["format_3"]["bytes"], j["format_3"]["bytes"]) << "the same scan for the same seed";
  EXPECT_EQ(runLwv("bench bundle --repeat 1").exitCode, 2);
  EXPECT_EQ(runLwv("bench bundle '" + kSample + "' --generate 20").exitCode, 2);
  EXPECT_EQ(runLwv("bench bundle --generate 3").exitCode, 2) << "below the smallest size";
}

// lwv bench topology --generate (issue 28 item 3: the speed-up from 1 to 16 threads is measured
// on synthetic 512³ and 1024³ scans): the same scan's critical nodes and branches whatever the
// number of threads, since the preprocessing's result does not depend on how it was split.
TEST(CliBench, TheTopologyBenchPreprocessesASyntheticScanAlikeOnAnyNumberOfThreads) {
  const auto one = runLwv("bench topology --generate 24 --repeat 1 --threads 1 --json");
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const auto two = runLwv("bench topology --generate 24 --repeat 1 --threads 2 --json");
  ASSERT_EQ(two.exitCode, 0) << two.err;
  const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  EXPECT_EQ(a["voxels"], 24 * 24 * 24);
  EXPECT_EQ(a["threads"], 1);
  EXPECT_GT(a["critical_nodes"].get<int>(), 2) << "the scan has structure: more than one minimum and maximum";
  EXPECT_EQ(a["critical_nodes"], b["critical_nodes"]);
  EXPECT_EQ(a["full_branches"], b["full_branches"]);
  EXPECT_NE(a["volume"].get<std::string>().find("synthetic 24^3"), std::string::npos) << a["volume"];
  EXPECT_EQ(runLwv("bench topology --repeat 1").exitCode, 2) << "neither a volume nor --generate";
  EXPECT_EQ(runLwv("bench topology '" + kSample + "' --generate 24").exitCode, 2) << "both";
}

// lwv bricks (issue 28 item 4): the bundle cut into bricks as a distributed engine returns them;
// every command reads the folder as the bundle itself: the same branch list, the same image, the
// same tables after a scripted edit.
TEST(CliBricks, EveryCommandReadsTheAssembledBundleAsTheBundleItself) {
  TempDir dir;
  const std::string bundle = (dir / "tooth.lwv").string(), cut = (dir / "tooth.bricks").string();
  ASSERT_EQ(runLwv("preprocess '" + kSample + "' --branches 16 -o '" + bundle + "'").exitCode, 0);
  const auto r = runLwv("bricks '" + bundle + "' -o '" + cut + "' --brick 48");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("24 bricks of 48³ voxels, 16 branches"), std::string::npos) << r.out;  // 3 × 2 × 4
  const std::string session = std::string(LWV_PROJECT_DATA_DIR) + "/sessions/tooth-crown-blue.json";
  for (const std::string& source : {bundle, cut}) {
    const std::string tag = source == bundle ? "file" : "folder";
    const auto listed = runLwv("topology '" + source + "' --json");
    ASSERT_EQ(listed.exitCode, 0) << tag << ": " << listed.err;
    writeFile(dir / (tag + ".topology"), listed.out);
    ASSERT_EQ(runLwv("render '" + source + "' -o '" + (dir / (tag + ".png")).string() + "' --width 120 --height 90").exitCode, 0);
    const auto applied = runLwv("apply '" + source + "' --session '" + session + "' -o '" + (dir / (tag + "-edit.png")).string() +
                                "' --dump-tf '" + (dir / (tag + ".json")).string() + "'");
    ASSERT_EQ(applied.exitCode, 0) << tag << ": " << applied.err;
  }
  for (const char* suffix : {".topology", ".png", "-edit.png", ".json"})
    EXPECT_TRUE(lwv::test::readFile(dir / (std::string("file") + suffix)) == lwv::test::readFile(dir / (std::string("folder") + suffix)))
        << suffix;
  expectBadInput("bricks '" + bundle + "' -o '" + cut + "'", "exists already");
  expectBadInput("relabel '" + cut + "' --branches 4", "an assembled bundle is not rewritten in place");
  ASSERT_EQ(runLwv("relabel '" + cut + "' --branches 4 -o '" + (dir / "four.lwv").string() + "'").exitCode, 0);
  ASSERT_EQ(runLwv("relabel '" + bundle + "' --branches 4 -o '" + (dir / "four-file.lwv").string() + "'").exitCode, 0);
  EXPECT_TRUE(lwv::test::readFile(dir / "four.lwv") == lwv::test::readFile(dir / "four-file.lwv")) << "relabel reads it alike";
  EXPECT_EQ(runLwv("bricks '" + bundle + "' -o '" + (dir / "x").string() + "' --brick 7").exitCode, 2);
  expectBadInput("info '" + cut + "'", "an assembled lwv bundle");
}
