// The apps' allocation policy (kernel/memory): huge-page advice on large blocks, through the
// replaced operator new this test links (lwv_huge_page_new) as the apps do. The advice is read
// back from the kernel's own record of it, the "hg" flag of a mapping in /proc/self/smaps, which
// is set whether or not huge pages are free at the time.
#include <gtest/gtest.h>

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/memory/large_allocations.hpp"

#if defined(__SANITIZE_ADDRESS__)
// An impossible allocation is refused with a null (then std::bad_alloc), as without the
// sanitizer, instead of ending the test.
extern "C" const char* __asan_default_options();
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }
#endif

namespace {

using lwv::kernel::memory::adviseHugePages;
using lwv::kernel::memory::kHugePageAdviceBytes;

constexpr std::uintptr_t kHugePage = lwv::kernel::memory::kHugePageBytes;

// The VmFlags of the mapping holding `address`, or nothing where smaps cannot be read.
std::optional<std::string> mappingFlags(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  if (!smaps) return std::nullopt;
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream fields(line);
    if (fields >> std::hex >> begin >> dash >> end && dash == '-' && line.find(':') > line.find(' ')) {
      inside = begin <= at && at < end;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line.substr(8) + " ";
    }
  }
  return std::nullopt;
}

bool advised(const void* address) {
  const auto flags = mappingFlags(address);
  return flags && flags->find(" hg ") != std::string::npos;
}

void* firstWholeHugePage(void* block) {
  return reinterpret_cast<void*>((reinterpret_cast<std::uintptr_t>(block) + kHugePage - 1) & ~(kHugePage - 1));
}

class LargeAllocations : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!mappingFlags(this)) GTEST_SKIP() << "/proc/self/smaps cannot be read here";
    if (!std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"))
      GTEST_SKIP() << "this kernel has no transparent huge pages (the advice is refused)";
  }
};

TEST_F(LargeAllocations, AdviceCoversTheWholeHugePagesInsideABlockAndNothingAround) {
  const std::size_t bytes = 4 * kHugePage;
  char* block = static_cast<char*>(mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
  ASSERT_NE(block, MAP_FAILED);
  char* first = static_cast<char*>(firstWholeHugePage(block + 1));
  ASSERT_FALSE(advised(first));
  adviseHugePages(block + 1, bytes - 1);
  EXPECT_TRUE(advised(first));
  EXPECT_TRUE(advised(first + kHugePage - 1));
  if (first > block + 1) {
    EXPECT_FALSE(advised(block)) << "the partial page before the first whole one";
  }
  munmap(block, bytes);
}

TEST_F(LargeAllocations, ABlockWithoutAWholeHugePageIsLeftAlone) {
  const std::size_t bytes = 2 * kHugePage;
  char* block = static_cast<char*>(mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
  ASSERT_NE(block, MAP_FAILED);
  // One huge page's worth that straddles a 2 MiB boundary holds no whole huge page.
  char* straddling = static_cast<char*>(firstWholeHugePage(block + 1)) - kHugePage / 2;
  if (straddling < block) straddling += kHugePage;
  adviseHugePages(straddling, kHugePage);
  EXPECT_FALSE(advised(straddling));
  EXPECT_FALSE(advised(straddling + kHugePage - 1));
  munmap(block, bytes);
}

TEST_F(LargeAllocations, OperatorNewAlignsAndAdvisesLargeBlocksOnly) {
  // Just over the threshold: without the alignment it would hold no whole huge page. Through
  // std::vector (the plain operator new) and new[].
  const std::vector<char> large(kHugePageAdviceBytes + 1);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large.data()) % kHugePage, 0u);
  EXPECT_TRUE(advised(large.data()));
  const auto array = std::make_unique<char[]>(kHugePageAdviceBytes + 1);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(array.get()) % kHugePage, 0u);
  EXPECT_TRUE(advised(array.get()));
  const std::vector<char> small(kHugePageAdviceBytes - 1);
  EXPECT_FALSE(advised(small.data()));
  EXPECT_FALSE(advised(small.data() + kHugePageAdviceBytes - 2));
}

// The profiles' thresholds, read back from glibc's own counts: mmapped blocks (hblks) and the
// main heap's free bytes (fordblks). malloc, not new, whose large blocks take the aligned path.
TEST(AllocationProfiles, InteractiveKeepsFrameSizedBlocksInTheHeapAndBatchMapsThem) {
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#if __GLIBC_PREREQ(2, 35)
#define LWV_PROFILES_TESTABLE 1
#endif
#endif
#if !defined(LWV_PROFILES_TESTABLE)
  GTEST_SKIP() << "the policy is glibc's allocator's (2.35 or later: thresholds above 32 MiB)";
#else
  using namespace lwv::kernel::memory;
  const std::size_t frame = std::size_t{8} << 20, volume = kInteractiveMmapBytes + (std::size_t{16} << 20);
  const auto mapped = [] { return mallinfo2().hblks; };
  const std::size_t before = mapped();
  configureLargeAllocations(AllocationProfile::Batch);  // (first: a free heap chunk would serve it)
  void* b = std::malloc(frame);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(mapped(), before + 1) << "batch: a block of 1 MiB or more is mapped";
  std::free(b);
  EXPECT_EQ(mapped(), before) << "and given back when freed";

  configureLargeAllocations(AllocationProfile::Interactive);
  void* f = std::malloc(frame);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(mapped(), before) << "interactive: a frame comes from the heap";
  std::memset(f, 1, frame);
  std::free(f);
  EXPECT_GE(mallinfo2().fordblks, frame) << "and its pages stay there for the next frame";
  void* v = std::malloc(volume);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(mapped(), before + 1) << "a volume-sized array is still mapped, and given back when freed";
  std::free(v);
  EXPECT_EQ(mapped(), before);
  configureLargeAllocations(AllocationProfile::Batch);  // (the other tests' policy)
#endif
}

TEST(LargeAllocationsNew, AFailedAllocationCallsTheNewHandlerThenThrows) {
  static int calls = 0;
  calls = 0;
  std::set_new_handler([] {
    ++calls;
    std::set_new_handler(nullptr);  // nothing to give back: the next try throws
  });
  const std::size_t impossible = std::size_t{1} << 62;
  EXPECT_THROW((void)::operator new(impossible), std::bad_alloc);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(::operator new(impossible, std::nothrow), nullptr);
  std::set_new_handler(nullptr);
}

}  // namespace
