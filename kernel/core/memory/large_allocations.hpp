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

/// How an app allocates. A batch command (lwv) allocates volume-sized arrays stage after stage;
/// an interactive one (lwv-studio) also allocates frame-sized buffers many times a second — a
/// frame, its upscaled copy, its 8-bit conversion: 8 MB each at 700×730, 33 MB at 1920×1080.
enum class AllocationProfile { Batch, Interactive };

/// Blocks below this are served from the heap in the interactive profile (a 1920×1080 frame fits).
inline constexpr std::size_t kInteractiveMmapBytes = std::size_t{48} << 20;
/// The free memory the heap keeps for the next frames in the interactive profile.
inline constexpr std::size_t kInteractiveTrimBytes = std::size_t{128} << 20;

/// Call first in main. Batch: blocks of 1 MiB or more are mmapped and go back to the system when
/// freed (glibc's dynamic threshold kept up to a third more resident in preprocessing).
/// Interactive: blocks below kInteractiveMmapBytes come from the heap, which keeps up to
/// kInteractiveTrimBytes free, so that a frame reuses the pages of the one before instead of
/// faulting in fresh ones — on the chest a coarse frame spent more time in those faults than in
/// marching (docs/decisions.md); volume-sized arrays still go back when freed.
void configureLargeAllocations(AllocationProfile profile = AllocationProfile::Batch) noexcept;

}  // namespace lwv::kernel::memory
