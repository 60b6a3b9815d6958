// The one writer of every output (io/atomic_file.hpp): files replaced atomically, links followed,
// devices and FIFOs written in place, temporaries never left behind. Device nodes are made in a
// temporary folder with mknod (the tests run as root; they skip where that is not allowed), never
// the machine's /dev entries.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include <gtest/gtest.h>

#include "core/common/input_error.hpp"
#include "core/io/atomic_file.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using lwv::kernel::InputError;
using lwv::kernel::OutputBatch;
using lwv::kernel::OutputFile;
using lwv::kernel::writeOutputFile;
using lwv::test::readFile;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace {

/// The names in `dir`, sorted (to see that no temporary is left).
std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// A character device node like /dev/null (1,3) or /dev/full (1,7), made in the test's folder.
bool makeCharDevice(const fs::path& p, unsigned major, unsigned minor) {
  return ::mknod(p.c_str(), S_IFCHR | 0666, makedev(major, minor)) == 0;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(AtomicFile, ReplacesARegularFileAndKeepsItsPermissions) {
  TempDir dir;
  writeFile(dir / "out.txt", "old");
  ::chmod((dir / "out.txt").c_str(), 0600);
  writeOutputFile(dir / "out.txt", "new contents");
  EXPECT_EQ(readFile(dir / "out.txt"), "new contents");
  struct stat st {};
  ASSERT_EQ(::stat((dir / "out.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, FollowsASymbolicLinkAndKeepsTheLink) {
  TempDir dir;
  fs::create_directories(dir / "real");
  writeFile(dir / "real" / "target.png", "old");
  fs::create_symlink(dir / "real" / "target.png", dir / "link.png");
  writeOutputFile(dir / "link.png", "through the link");
  EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
  EXPECT_EQ(readFile(dir / "real" / "target.png"), "through the link");
  EXPECT_EQ(namesIn(dir / "real"), std::vector<std::string>{"target.png"}) << "the temporary lies beside the target";
  // A dangling link names the file to create.
  fs::create_symlink("made.png", dir / "dangling.png");
  writeOutputFile(dir / "dangling.png", "made");
  EXPECT_TRUE(fs::is_symlink(dir / "dangling.png"));
  EXPECT_EQ(readFile(dir / "made.png"), "made");
}

TEST(AtomicFile, WritesACharacterDeviceInPlaceAndReportsAFullOne) {
  TempDir dir;
  if (!makeCharDevice(dir / "null", 1, 3) || !makeCharDevice(dir / "full", 1, 7)) GTEST_SKIP() << "mknod not allowed here";
  writeOutputFile(dir / "null", "discarded");
  EXPECT_TRUE(fs::is_character_file(dir / "null")) << "the node was replaced by a file";
  const std::string message = messageOf([&] { writeOutputFile(dir / "full", "no room"); });
  EXPECT_NE(message.find((dir / "full").string()), std::string::npos) << message;
  EXPECT_NE(message.find("No space left"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_character_file(dir / "full"));
  // Through a link to the node, too.
  fs::create_symlink(dir / "null", dir / "to-null");
  writeOutputFile(dir / "to-null", "discarded");
  EXPECT_TRUE(fs::is_symlink(dir / "to-null"));
  EXPECT_TRUE(fs::is_character_file(dir / "null"));
}

TEST(AtomicFile, AFifoIsWrittenInPlaceOrRefusedWhenNothingReadsIt) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const std::string message = messageOf([&] { writeOutputFile(dir / "fifo", "nobody listens"); });
  EXPECT_NE(message.find("a FIFO that nothing reads"), std::string::npos) << message;
  std::string received;
  const int reader = ::open((dir / "fifo").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  writeOutputFile(dir / "fifo", "to the reader");
  char buffer[64];
  const ssize_t n = ::read(reader, buffer, sizeof buffer);
  ::close(reader);
  ASSERT_GT(n, 0);
  EXPECT_EQ(std::string(buffer, static_cast<std::size_t>(n)), "to the reader");
  EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
}

TEST(AtomicFile, AFolderIsRefused) {
  TempDir dir;
  fs::create_directories(dir / "folder");
  EXPECT_NE(messageOf([&] { writeOutputFile(dir / "folder", "x"); }).find("is a folder"), std::string::npos);
}

TEST(AtomicFile, AFailedWriteLeavesTheTargetAndNoTemporary) {
  TempDir dir;
  writeFile(dir / "out.raw", "old");
  {
    OutputFile out(dir / "out.raw");
    out.write("never committed");
  }
  EXPECT_EQ(readFile(dir / "out.raw"), "old");
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out.raw"});
  // A write the file system refuses (as a full disk does): here, past the process's file-size limit.
  struct rlimit old {};
  ::getrlimit(RLIMIT_FSIZE, &old);
  const auto previous = ::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 16;
  ::setrlimit(RLIMIT_FSIZE, &small);
  const std::string message = messageOf([&] { writeOutputFile(dir / "out.raw", std::string(4096, 'x')); });
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, previous);
  EXPECT_NE(message.find("write failed"), std::string::npos) << message;
  EXPECT_EQ(readFile(dir / "out.raw"), "old");
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out.raw"});
}

TEST(AtomicFile, TemporariesOfDeadProcessesAreRemoved) {
  TempDir dir;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // a PID that no longer runs (as after a kill mid-write)
  const std::string dead = "out.png.tmp-" + std::to_string(child), alive = "out.png.tmp-" + std::to_string(::getppid());
  writeFile(dir / dead, "left by a killed lwv");
  writeFile(dir / alive, "still being written");
  writeFile(dir / "other.png.tmp-1", "another target's");
  writeOutputFile(dir / "out.png", "png");
  EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"other.png.tmp-1", "out.png", alive}));
}

TEST(AtomicFile, AnOutputThatIsAnInputIsRefused) {
  TempDir dir;
  writeFile(dir / "in.raw", "input");
  writeFile(dir / "other.raw", "other");
  fs::create_hard_link(dir / "in.raw", dir / "hard.raw");
  fs::create_symlink(dir / "in.raw", dir / "soft.raw");
  const std::vector<fs::path> inputs{dir / "in.raw", ""};
  for (const char* name : {"in.raw", "hard.raw", "soft.raw"}) {
    const std::string message = messageOf([&] { lwv::kernel::refuseOutputOverInput(dir / name, inputs); });
    EXPECT_NE(message.find("is the input"), std::string::npos) << name << ": " << message;
  }
  EXPECT_NO_THROW(lwv::kernel::refuseOutputOverInput(dir / "other.raw", inputs));
  EXPECT_NO_THROW(lwv::kernel::refuseOutputOverInput(dir / "new.raw", inputs));
  EXPECT_EQ(readFile(dir / "in.raw"), "input");
}

TEST(AtomicFile, ABatchCommitsAllOutputsOrNone) {
  TempDir dir;
  writeFile(dir / "image.png", "old image");
  fs::create_directories(dir / "folder");
  {
    OutputBatch batch;
    batch.add(dir / "image.png", "new image");
    EXPECT_THROW(batch.add(dir / "folder", "tables"), InputError);
  }
  EXPECT_EQ(readFile(dir / "image.png"), "old image");
  EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"folder", "image.png"}));
  OutputBatch batch;
  batch.add(dir / "image.png", "new image");
  batch.add(dir / "tables.json", "{}");
  EXPECT_THROW(batch.add(dir / "image.png", "twice"), InputError);
  batch.commit();
  EXPECT_EQ(readFile(dir / "image.png"), "new image");
  EXPECT_EQ(readFile(dir / "tables.json"), "{}");
}
