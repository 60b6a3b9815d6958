// The one reader of JSON and text inputs (io/bounded_read.hpp): regular files of bounded size;
// FIFOs, devices and folders refused at once (never read forever, never waited on). Device nodes
// are made with mknod in the test's folder (skipped where that is not allowed), never /dev's.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/common/input_error.hpp"
#include "core/io/bounded_read.hpp"
#include "temp_dir.hpp"

using lwv::kernel::InputError;
using lwv::kernel::readBoundedFile;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace {

std::string refusal(const std::filesystem::path& p, std::uint64_t limit = lwv::kernel::kMaxTextFileBytes) {
  try {
    readBoundedFile(p, limit);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BoundedRead, ReadsARegularFileWhole) {
  TempDir dir;
  const std::string text = std::string(10000, 'j') + "{}";
  writeFile(dir / "a.json", text);
  EXPECT_EQ(readBoundedFile(dir / "a.json"), text);
  writeFile(dir / "empty.json", "");
  EXPECT_EQ(readBoundedFile(dir / "empty.json"), "");
}

TEST(BoundedRead, RefusesAFifoWithoutWaitingForAWriter) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const std::string message = refusal(dir / "fifo");  // would block forever in a plain open
  EXPECT_NE(message.find((dir / "fifo").string()), std::string::npos) << message;
  EXPECT_NE(message.find("not a regular file"), std::string::npos) << message;
}

TEST(BoundedRead, RefusesDevicesFoldersAndMissingFiles) {
  TempDir dir;
  if (::mknod((dir / "zero").c_str(), S_IFCHR | 0666, makedev(1, 5)) == 0) {  // like /dev/zero: endless
    EXPECT_NE(refusal(dir / "zero").find("not a regular file"), std::string::npos);
  }
  std::filesystem::create_directories(dir / "folder");
  EXPECT_NE(refusal(dir / "folder").find("is a folder"), std::string::npos);
  EXPECT_NE(refusal(dir / "missing.json").find("no such file"), std::string::npos);
}

TEST(BoundedRead, RefusesAFileOverTheLimitWithoutReadingIt) {
  TempDir dir;
  writeFile(dir / "big.json", std::string(101, ' '));
  EXPECT_EQ(readBoundedFile(dir / "big.json", 101).size(), 101u);
  EXPECT_NE(refusal(dir / "big.json", 100).find("over the limit of 100 bytes"), std::string::npos);
  // A sparse file far over the default limit costs nothing to refuse.
  {
    std::ofstream touch(dir / "huge.json");
  }
  ASSERT_EQ(::truncate((dir / "huge.json").c_str(), std::int64_t{1} << 40), 0);
  EXPECT_NE(refusal(dir / "huge.json").find("over the limit of 64 MiB"), std::string::npos);
}
