// How the apps allocate the arrays of a volume's size: tens to hundreds of MiB each, allocated
// and freed stage after stage (preprocessing, the renderer's set-up, bundle I/O).
//
// Two costs are at stake. Resident memory: glibc raises its mmap threshold after the first large
// block is freed and serves the next ones from a heap it keeps resident, so the apps fix the
// threshold. Time: every fresh 4 KiB page costs a fault on first touch, and on the virtual
// machines this is measured on a fault costs microseconds (a 32 MiB array took ~0.1 s to fill);
// 2 MiB transparent huge pages take 512× fewer faults. Linux only; elsewhere both are no-ops.
#pragma once

#include <cstddef>

namespace lwv::kernel::memory {

/// The transparent huge page of x86-64 and of most arm64 kernels.
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/// Blocks of at least this many bytes get the huge-page advice from the apps' operator new.
inline constexpr std::size_t kHugePageAdviceBytes = kHugePageBytes;

/// Asks the OS to back the 2 MiB-aligned pages inside [data, data + bytes) by transparent huge
/// pages (madvise MADV_HUGEPAGE). Call before the pages are first touched. Advice only: where
/// transparent huge pages are off or unavailable nothing changes, and nothing fails. Thread-safe.
void adviseHugePages(void* data, std::size_t bytes) noexcept;

/// Call first in main: blocks of 1 MiB or more are mmapped and go back to the system when freed
/// (glibc's dynamic threshold kept up to a third more resident in preprocessing).
void configureLargeAllocations() noexcept;

}  // namespace lwv::kernel::memory
