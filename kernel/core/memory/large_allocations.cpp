#include "core/memory/large_allocations.hpp"

#include <cstdint>

#if defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace lwv::kernel::memory {

void adviseHugePages(void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (start + kHugePageBytes - 1) & ~std::uintptr_t{kHugePageBytes - 1};
  const std::uintptr_t end = (start + bytes) & ~std::uintptr_t{kHugePageBytes - 1};
  // Only whole huge pages: the partial ones at either end may share their 4 KiB pages with
  // other blocks. A refusal (THP compiled out) leaves the block as it was.
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

void configureLargeAllocations(AllocationProfile profile) noexcept {
#if defined(__linux__)
  // (A glibc before 2.35 refuses a threshold above 32 MiB; the batch profile then, rather than a
  // trim threshold alone, which would pin the mmap threshold at glibc's 128 KiB.)
  if (profile == AllocationProfile::Interactive && mallopt(M_MMAP_THRESHOLD, static_cast<int>(kInteractiveMmapBytes)) == 1) {
    mallopt(M_TRIM_THRESHOLD, static_cast<int>(kInteractiveTrimBytes));
    return;
  }
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 10);  // (glibc's default)
#else
  (void)profile;
#endif
}

}  // namespace lwv::kernel::memory
