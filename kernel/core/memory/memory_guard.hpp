// The check made before every large allocation (preprocessing's arrays, a bundle's sections, a
// volume file's voxels): a volume that does not fit is refused with one line naming the need and
// the limit, before anything is allocated, instead of the process being killed half-way
// (issue 28). The budget is lwv/memory_budget.hpp's, which the renderer plugins ask too.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace lwv::kernel::memory {

/// Throws InputError(subject, "not enough memory: WHAT needs N, M available (SOURCE)") unless
/// `bytes` fit in the memory available now.
void ensureFits(const std::string& subject, std::string_view what, std::uint64_t bytes);

/// Throws InputError("LWV_MEMORY_LIMIT", reason) for a setting that is not a size; the CLI asks
/// first, so that a typo is not taken for a limit of 0 bytes.
void checkMemoryLimitSetting();

}  // namespace lwv::kernel::memory
