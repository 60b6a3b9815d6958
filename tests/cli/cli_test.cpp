// End-to-end tests of the `lwv` executable against ../shared/CLI.md: exit codes, one-line errors,
// JSON documents.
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
