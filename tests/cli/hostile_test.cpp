// Issue 21: hostile inputs and faults. Nothing a user points lwv at is destroyed, nothing hangs,
// nothing aborts: every case exits 0, 1 (bad input, one line naming it) or 2 (bad usage), never by
// a signal. Device nodes are made with mknod in the test's own folder, never the machine's /dev.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

using lwv::test::readFile;
using lwv::test::quoted;
using lwv::test::runLwv;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace fs = std::filesystem;

namespace {

/// Two smooth blobs on 12³ voxels: a volume that preprocesses in a blink.
fs::path writeBlobs(const TempDir& dir) {
  std::string bytes;
  for (int z = 0; z < 12; ++z)
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 12; ++x) {
        const double a = std::exp(-((x - 3) * (x - 3) + (y - 4) * (y - 4) + (z - 5) * (z - 5)) / 6.0);
        const double b = std::exp(-((x - 8) * (x - 8) + (y - 7) * (y - 7) + (z - 6) * (z - 6)) / 6.0);
        bytes.push_back(static_cast<char>(static_cast<unsigned char>(std::lround(200 * a + 150 * b))));
      }
  const fs::path p = dir / "blobs_12x12x12_uint8.raw";
  writeFile(p, bytes);
  return p;
}

fs::path preprocess(const TempDir& dir) {
  const fs::path bundle = dir / "blobs.lwv";
  const auto r = runLwv("preprocess " + quoted(writeBlobs(dir)) + " -o " + quoted(bundle));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return bundle;
}

/// Exit 1 with one line on stderr naming `subject` and containing `reason`.
void expectRefused(const std::string& args, const std::string& subject, const std::string& reason) {
  const auto r = runLwv(args);
  EXPECT_EQ(r.signal, 0) << args;
  EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(subject), std::string::npos) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << args << "\n" << r.err;
}

bool makeFullDevice(const fs::path& p) { return ::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, 7)) == 0; }

const char* kEmptySession = R"({"version":1,"operations":[]})";

}  // namespace

TEST(CliHostileOutputs, ADeviceNodeAsOutputIsWrittenInPlaceNotReplaced) {
  TempDir dir;
  const fs::path bundle = preprocess(dir), full = dir / "full";
  if (!makeFullDevice(full)) GTEST_SKIP() << "mknod not allowed here";
  expectRefused("preprocess " + quoted(dir / "blobs_12x12x12_uint8.raw") + " -o " + quoted(full), full.string(), "No space left");
  expectRefused("render " + quoted(bundle) + " --width 16 --height 16 -o " + quoted(full), full.string(), "No space left");
  expectRefused("labels " + quoted(bundle) + " -o " + quoted(full), full.string(), "No space left");
  EXPECT_TRUE(fs::is_character_file(full)) << "the node survives";
  // A node like /dev/null takes the output and stays a node.
  ASSERT_EQ(::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  EXPECT_EQ(runLwv("labels " + quoted(bundle) + " -o " + quoted(dir / "null")).exitCode, 0);
  EXPECT_TRUE(fs::is_character_file(dir / "null"));
}

TEST(CliHostileOutputs, ASymbolicLinkAsOutputStaysALink) {
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  fs::create_directories(dir / "elsewhere");
  writeFile(dir / "elsewhere" / "image.png", "old");
  fs::create_symlink(dir / "elsewhere" / "image.png", dir / "link.png");
  const auto r = runLwv("render " + quoted(bundle) + " --width 16 --height 16 -o " + quoted(dir / "link.png"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
  EXPECT_EQ(readFile(dir / "elsewhere" / "image.png").substr(1, 3), "PNG");
}

TEST(CliHostileOutputs, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  TempDir dir;
  const fs::path bundle = preprocess(dir), volume = dir / "blobs_12x12x12_uint8.raw";
  const std::string volumeBytes = readFile(volume), bundleBytes = readFile(bundle);
  expectRefused("preprocess " + quoted(volume) + " -o " + quoted(volume), volume.string(), "is the input");
  expectRefused("labels " + quoted(bundle) + " -o " + quoted(bundle), bundle.string(), "is the input");
  expectRefused("render " + quoted(bundle) + " -o " + quoted(bundle), bundle.string(), "is the input");
  expectRefused("histogram2d " + quoted(bundle) + " --space igm -o " + quoted(bundle), bundle.string(), "is the input");
  writeFile(dir / "s.json", kEmptySession);
  expectRefused("apply " + quoted(bundle) + " --session " + quoted(dir / "s.json") + " -o " + quoted(dir / "a.png") +
                    " --dump-tf " + quoted(dir / "s.json"),
                (dir / "s.json").string(), "is the input");
  fs::create_symlink(volume, dir / "alias.raw");
  expectRefused("preprocess " + quoted(volume) + " -o " + quoted(dir / "alias.raw"), "alias.raw", "is the input");
  EXPECT_EQ(readFile(volume), volumeBytes);
  EXPECT_EQ(readFile(bundle), bundleBytes);
  EXPECT_EQ(readFile(dir / "s.json"), kEmptySession);
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  // relabel's documented default replaces its bundle; that stays allowed.
  EXPECT_EQ(runLwv("relabel " + quoted(bundle) + " --branches 2").exitCode, 0);
}

TEST(CliHostileOutputs, ApplyWritesNoImageWhenItsDumpFails) {
  TempDir dir;
  const fs::path bundle = preprocess(dir), full = dir / "full";
  if (!makeFullDevice(full)) GTEST_SKIP() << "mknod not allowed here";
  writeFile(dir / "s.json", kEmptySession);
  expectRefused("apply " + quoted(bundle) + " --session " + quoted(dir / "s.json") + " --width 16 --height 16 -o " +
                    quoted(dir / "a.png") + " --dump-tf " + quoted(full),
                full.string(), "No space left");
  EXPECT_FALSE(fs::exists(dir / "a.png")) << "all outputs or none";
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "a temporary left: " << e.path();
}

TEST(CliHostileOutputs, AStaleTemporaryOfAKilledRunIsRemoved) {
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  writeFile(dir / "labels.raw.tmp-999999999", "left by a kill");  // no process has this PID (above pid_max)
  ASSERT_EQ(runLwv("labels " + quoted(bundle) + " -o " + quoted(dir / "labels.raw")).exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "labels.raw.tmp-999999999"));
  EXPECT_EQ(fs::file_size(dir / "labels.raw"), 2u * 12 * 12 * 12);
}

namespace {

/// lwv under a time limit: a hang fails the test (exit 124) instead of stalling the suite.
lwv::test::CommandResult runLwvBounded(const std::string& args) {
  return lwv::test::runCommand("timeout 60 '" LWV_EXE "' " + args);
}

/// Exit 2 (bad usage) with the option named on stderr.
void expectUsageError(const std::string& args, const std::string& option) {
  const auto r = runLwvBounded(args);
  EXPECT_EQ(r.signal, 0) << args;
  EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(option), std::string::npos) << args << "\n" << r.err;
}

}  // namespace

TEST(CliHostileNumbers, NaNAndOutOfRangeOptionsAreUsageErrors) {
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  const std::string render = "render " + quoted(bundle) + " --width 8 --height 8 -o " + quoted(dir / "r.png");
  for (const std::string option : {"--zoom", "--ert", "--image-scale", "--azimuth", "--elevation", "--step"})
    for (const std::string value : {"nan", "inf", "-inf"}) expectUsageError(render + " " + option + " " + value, option);
  expectUsageError(render + " --background 5,-5,1e308,2", "--background");
  expectUsageError(render + " --background nan,0,0,1", "--background");
  expectUsageError(render + " --zoom 1e308", "--zoom");
  EXPECT_FALSE(fs::exists(dir / "r.png"));
  EXPECT_EQ(runLwvBounded(render + " --background 0,0.5,1,1 --zoom 2 --azimuth -720").exitCode, 0);
}

TEST(CliHostileNumbers, ANaNPersistenceNeverReachesABundle) {
  // relabel --persistence nan wrote "persistence":null, and every later command failed on the bundle.
  TempDir dir;
  const fs::path bundle = preprocess(dir), volume = dir / "blobs_12x12x12_uint8.raw";
  const std::string before = readFile(bundle);
  for (const std::string& args : {"relabel " + quoted(bundle) + " --persistence nan",
                                  "preprocess " + quoted(volume) + " --persistence nan -o " + quoted(dir / "n.lwv")}) {
    const auto r = runLwvBounded(args);
    EXPECT_EQ(r.signal, 0) << args;
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;  // a usage error, refused before any work
    EXPECT_NE(r.err.find("--persistence"), std::string::npos) << r.err;
  }
  for (const std::string option : {"--noise-sigmas", "--min-blob-depth"})
    expectUsageError("preprocess " + quoted(volume) + " " + option + " nan -o " + quoted(dir / "n.lwv"), option);
  EXPECT_TRUE(readFile(bundle) == before) << "the bundle is untouched";
  EXPECT_EQ(runLwvBounded("topology " + quoted(bundle)).exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "n.lwv"));
}

TEST(CliHostileNumbers, SessionViewsAreCheckedAgainstTheSameRanges) {
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  writeFile(dir / "s.json", R"({"version":1,"operations":[{"view":{"zoom":1e300}}]})");
  expectRefused("apply " + quoted(bundle) + " --session " + quoted(dir / "s.json") + " -o " + quoted(dir / "a.png"),
                (dir / "s.json").string() + ": operation 0", "view 'zoom' must be a finite number in [0.001, 1000]");
  EXPECT_FALSE(fs::exists(dir / "a.png"));
}

TEST(CliHostileReads, JsonInputsAreRegularFilesOfBoundedSize) {
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const std::string render = "render " + quoted(bundle) + " --width 8 --height 8 -o " + quoted(dir / "r.png");
  const std::string apply = "apply " + quoted(bundle) + " --width 8 --height 8 -o " + quoted(dir / "a.png");
  // Each of these hung (a FIFO waits for a writer) or grew without bound (/dev/zero).
  for (const std::string& args : {render + " --tf " + quoted(dir / "fifo"), render + " --tf2d " + quoted(dir / "fifo"),
                                  apply + " --session " + quoted(dir / "fifo")}) {
    const auto r = runLwvBounded(args);
    EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find((dir / "fifo").string() + ": not a regular file"), std::string::npos) << r.err;
  }
  if (::mknod((dir / "zero").c_str(), S_IFCHR | 0666, makedev(1, 5)) == 0) {
    const auto r = runLwvBounded(render + " --tf " + quoted(dir / "zero"));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  }
  {
    std::ofstream touch(dir / "huge.json");
  }
  ASSERT_EQ(::truncate((dir / "huge.json").c_str(), std::int64_t{1} << 36), 0);
  expectRefused(render + " --tf " + quoted(dir / "huge.json"), (dir / "huge.json").string(), "over the limit");
}

TEST(CliHostileThreads, AHugeThreadCountIsClampedNotAnAbort) {
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  for (const std::string threads : {"50000", "300", "4294967295"}) {
    const auto r = runLwvBounded("render " + quoted(bundle) + " --width 16 --height 16 -o " + quoted(dir / "r.png") + " --threads " + threads);
    EXPECT_EQ(r.signal, 0) << threads;
    EXPECT_EQ(r.exitCode, 0) << threads << "\n" << r.err;
  }
  // Under a memory limit too (it aborted with "terminate called without an active exception").
#ifdef LWV_SANITIZED
  GTEST_SKIP() << "an address-space limit leaves AddressSanitizer no room for its shadow memory";
#endif
  const auto limited = lwv::test::runCommand("ulimit -v 4000000; timeout 60 '" LWV_EXE "' render " + quoted(bundle) +
                                             " --width 16 --height 16 -o " + quoted(dir / "r.png") + " --threads 300");
  EXPECT_EQ(limited.signal, 0);
  EXPECT_TRUE(limited.exitCode == 0 || limited.exitCode == 1) << limited.exitCode << "\n" << limited.err;
}

TEST(CliHostileSessions, BranchIdsOutOfRangeAreRefusedBeforeAnythingApplies) {
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  writeFile(dir / "s.json", R"({"version":1,"operations":[{"command":"select","branches":[0]},{"command":"select","branches":[999]}]})");
  expectRefused("apply " + quoted(bundle) + " --session " + quoted(dir / "s.json") + " -o " + quoted(dir / "a.png"),
                (dir / "s.json").string() + ": operation 1", "branch 999 does not exist");
  EXPECT_FALSE(fs::exists(dir / "a.png"));
}

TEST(CliHostileAnalysis, TheSusanCacheGoesBesideTheBundleNeverIntoIt) {
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  const std::string before = readFile(bundle);
  const std::string args = "histogram2d " + quoted(bundle) + " --space is --radius 2 -o " + quoted(dir / "h.png") + " --json";
  const auto first = runLwvBounded(args);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_TRUE(readFile(bundle) == before) << "an analysis only reads its bundle";
  ASSERT_TRUE(fs::exists(bundle.string() + ".susan")) << "the cache lies beside it";
  const auto second = runLwvBounded(args);
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_EQ(nlohmann::json::parse(first.out), nlohmann::json::parse(second.out)) << "the cached field gives the same histogram";
  // A cache that does not match the bundle (another volume, damaged) is not used.
  std::string damaged = readFile(bundle.string() + ".susan");
  damaged[damaged.size() / 2] = static_cast<char>(damaged[damaged.size() / 2] ^ 0x40);
  writeFile(bundle.string() + ".susan", damaged);
  const auto third = runLwvBounded(args);
  ASSERT_EQ(third.exitCode, 0) << third.err;
  EXPECT_EQ(nlohmann::json::parse(first.out), nlohmann::json::parse(third.out));
  EXPECT_TRUE(readFile(bundle) == before);
}

TEST(CliHostileMessages, EscapeSequencesFromAFileAreNotEchoedRaw) {
  TempDir dir;
  writeFile(dir / "esc.nrrd", "NRRD0004\ntype: \x1b[31mred\x1b]0;owned\x07\ndimension: 3\n\n");
  const auto r = runLwvBounded("info " + quoted(dir / "esc.nrrd"));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "ESC reached the terminal";
  EXPECT_EQ(r.err.find('\x07'), std::string::npos);
  EXPECT_NE(r.err.find("\\x1b[31mred"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliHostileMessages, AnOverlongHeaderIsReportedAsSuch) {
  TempDir dir;
  // It was reported as lacking its 'type' field: the reader cut it at 1 MiB.
  writeFile(dir / "long.nrrd", "NRRD0004\n# " + std::string(2 << 20, 'c') + "\ntype: uint8\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\nx");
  expectRefused("info " + quoted(dir / "long.nrrd"), (dir / "long.nrrd").string(), "NRRD header is longer than 1 MiB");
}

TEST(CliHostileMessages, OutOfMemoryNamesTheInput) {
#ifdef LWV_SANITIZED
  GTEST_SKIP() << "an address-space limit leaves AddressSanitizer no room for its shadow memory";
#endif
  // Under a small address-space limit preprocessing cannot get its arrays: the message still
  // names the file (it said only "lwv: out of memory").
  const std::string sample = std::string(LWV_PROJECT_DATA_DIR) + "/tooth_103x94x161_uint8.raw.gz";
  TempDir dir;
  const auto r = lwv::test::runCommand("ulimit -v 45000; timeout 60 '" LWV_EXE "' preprocess '" + sample + "' -o " + quoted(dir / "t.lwv"));
  EXPECT_EQ(r.signal, 0);
  ASSERT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err.rfind("lwv: " + sample + ": ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliHostileStrokes, AMillionPointStrokeCostsWhatItsPathDoes) {
  // Points closer than a pixel are dropped before inference: a stroke of 10^6 points along a
  // 40-pixel line gives the tables its 41 pixel-spaced points give (it took minutes, now seconds).
  TempDir dir;
  const fs::path bundle = preprocess(dir);
  auto session = [](const std::vector<double>& xs) {
    std::string points;
    char buffer[64];
    for (double x : xs) {
      std::snprintf(buffer, sizeof buffer, "%s[%.17g,32]", points.empty() ? "" : ",", x);
      points += buffer;
    }
    return R"({"version":1,"operations":[{"tool":"colorize","color":[0,0,1],"strength":0.8,"points":[)" + points + "]}]}";
  };
  std::vector<double> dense, sparse;
  constexpr int kPoints = 1000000;
  for (int i = 0; i <= kPoints; ++i) dense.push_back(10 + 40.0 * i / kPoints);
  for (int x = 10; x <= 50; ++x) sparse.push_back(x);
  writeFile(dir / "dense.json", session(dense));
  writeFile(dir / "sparse.json", session(sparse));
  for (const char* name : {"dense", "sparse"}) {
    const auto r = runLwvBounded("apply " + quoted(bundle) + " --width 64 --height 64 --session " + quoted(dir / (std::string(name) + ".json")) +
                                 " -o " + quoted(dir / (std::string(name) + ".png")) + " --dump-tf " + quoted(dir / (std::string(name) + ".tf")));
    ASSERT_EQ(r.exitCode, 0) << name << "\n" << r.err;
  }
  EXPECT_TRUE(readFile(dir / "dense.tf") == readFile(dir / "sparse.tf"));
  EXPECT_FALSE(readFile(dir / "sparse.tf").empty());
}

TEST(CliHostileThreads, ARefusedThreadLeavesItsWorkToTheOthersAndChangesNoResult) {
  // The system refuses threads past a process limit (RLIMIT_NPROC counts threads). Root is exempt,
  // so lwv runs as nobody, limited to the one task it is: every thread it asks for is refused.
#ifdef LWV_SANITIZED
  GTEST_SKIP() << "the sanitizers start threads of their own (LeakSanitizer at exit)";
#endif
  if (::geteuid() != 0) GTEST_SKIP() << "needs root, to run lwv as another user under a process limit";
  if (lwv::test::runCommand("command -v runuser && command -v prlimit").exitCode != 0) GTEST_SKIP() << "no runuser or prlimit (util-linux)";
  if (lwv::test::runCommand("runuser -u nobody -- prlimit --nproc=1:1 sh -c 'true & wait'").exitCode == 0)
    GTEST_SKIP() << "the process limit is not enforced here";
  TempDir dir;
  fs::permissions(dir.path(), fs::perms::all);
  // Large enough that every parallel pass of the topology asks for its threads (64 Ki-voxel chunks).
  std::string bytes;
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const double a = std::exp(-((x - 20) * (x - 20) + (y - 30) * (y - 30) + (z - 30) * (z - 30)) / 80.0);
        const double b = std::exp(-((x - 44) * (x - 44) + (y - 34) * (y - 34) + (z - 32) * (z - 32)) / 60.0);
        bytes.push_back(static_cast<char>(static_cast<unsigned char>(std::lround(200 * a + 150 * b + ((x * 7 + y * 13 + z * 5) % 3)))));
      }
  const fs::path volume = dir / "blobs_64x64x64_uint8.raw", bundle = dir / "all.lwv", limitedBundle = dir / "limited.lwv";
  writeFile(volume, bytes);
  ASSERT_EQ(runLwv("preprocess " + quoted(volume) + " -o " + quoted(bundle)).exitCode, 0);
  ASSERT_EQ(runLwv("render " + quoted(bundle) + " --width 48 --height 40 -o " + quoted(dir / "all.png")).exitCode, 0);
  auto asNobody = [&](const std::string& args) {
    return lwv::test::runCommand("runuser -u nobody -- timeout 60 prlimit --nproc=1:1 '" LWV_EXE "' " + args);
  };
  const auto pre = asNobody("preprocess " + quoted(volume) + " -o " + quoted(limitedBundle));
  ASSERT_EQ(pre.signal, 0);
  ASSERT_EQ(pre.exitCode, 0) << pre.err;
  const auto render = asNobody("render " + quoted(bundle) + " --width 48 --height 40 -o " + quoted(dir / "limited.png"));
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_EQ(readFile(dir / "limited.png"), readFile(dir / "all.png")) << "the same image on one thread";
  const auto susan = asNobody("histogram2d " + quoted(bundle) + " --space is -o " + quoted(dir / "h.png"));
  EXPECT_EQ(susan.exitCode, 0) << susan.err;
  ASSERT_EQ(runLwv("labels " + quoted(bundle) + " -o " + quoted(dir / "all.raw")).exitCode, 0);
  ASSERT_EQ(runLwv("labels " + quoted(limitedBundle) + " -o " + quoted(dir / "limited.raw")).exitCode, 0);
  EXPECT_EQ(readFile(dir / "limited.raw"), readFile(dir / "all.raw")) << "the same regions on one thread";
}
