// The memory budget (lwv/memory_budget.hpp, issue 28): sizes as people write them, the one line
// of a refusal, and the kernel's guard.
#include <cstdlib>

#include <gtest/gtest.h>

#include <lwv/memory_budget.hpp>

#include "core/common/input_error.hpp"
#include "core/memory/memory_guard.hpp"

TEST(MemoryBudget, SizesAreBytesOrPowersOf1024AndNothingElse) {
  using lwv::memory_detail::parseSize;
  EXPECT_EQ(parseSize("0"), 0u);
  EXPECT_EQ(parseSize("812"), 812u);
  EXPECT_EQ(parseSize("812B"), 812u);
  EXPECT_EQ(parseSize("64K"), 64u << 10);
  EXPECT_EQ(parseSize("512M"), 512u << 20);
  EXPECT_EQ(parseSize("2GiB"), std::uint64_t{2} << 30);
  EXPECT_EQ(parseSize("3T"), std::uint64_t{3} << 40);
  for (const char* bad : {"", "M", "12X", "-5", "1.5G", "5 G", "5iB", "99999999999999999999", "20000000T"})
    EXPECT_FALSE(parseSize(bad).has_value()) << bad;
}

TEST(MemoryBudget, ARefusalIsOneLineNamingTheNeedTheLimitAndItsSource) {
  EXPECT_EQ(lwv::describeBytes(812), "812 B");
  EXPECT_EQ(lwv::describeBytes(1536), "1.5 KiB");
  EXPECT_EQ(lwv::describeBytes(std::uint64_t{7} << 30), "7.0 GiB");
  lwv::MemoryBudget budget;
  budget.bytes = std::uint64_t{3} << 30;
  budget.source = "MemAvailable";
  EXPECT_EQ(lwv::memoryRefusal("reading the bundle", std::uint64_t{15} << 29, budget),
            "not enough memory: reading the bundle needs 7.5 GiB, 3.0 GiB available (MemAvailable)");
}

TEST(MemoryBudget, TheEnvironmentsLimitReplacesTheSystemsFigure) {
  setenv("LWV_MEMORY_LIMIT", "2M", 1);
  EXPECT_EQ(lwv::availableMemory().bytes, 2u << 20);
  EXPECT_EQ(lwv::availableMemory().source, "LWV_MEMORY_LIMIT");
  EXPECT_NO_THROW(lwv::kernel::memory::ensureFits("scan.raw", "reading the voxels", 2u << 20));
  try {
    lwv::kernel::memory::ensureFits("scan.raw", "reading the voxels", (2u << 20) + 1);
    FAIL() << "2 MiB + 1 B fitted in 2 MiB";
  } catch (const lwv::kernel::InputError& e) {
    EXPECT_STREQ(e.what(), "scan.raw: not enough memory: reading the voxels needs 2.0 MiB, 2.0 MiB available (LWV_MEMORY_LIMIT)");
  }
  setenv("LWV_MEMORY_LIMIT", "lots", 1);
  EXPECT_EQ(lwv::availableMemory().bytes, 0u) << "an invalid limit refuses rather than guesses";
  EXPECT_THROW(lwv::kernel::memory::checkMemoryLimitSetting(), lwv::kernel::InputError);
  unsetenv("LWV_MEMORY_LIMIT");
  EXPECT_NO_THROW(lwv::kernel::memory::checkMemoryLimitSetting());
  EXPECT_GT(lwv::availableMemory().bytes, 0u) << "this machine reports some memory available";
}
