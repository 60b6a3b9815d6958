#include "core/memory/memory_guard.hpp"

#include <lwv/memory_budget.hpp>

#include "core/common/input_error.hpp"

namespace lwv::kernel::memory {

void ensureFits(const std::string& subject, std::string_view what, std::uint64_t bytes) {
  const lwv::MemoryBudget budget = lwv::availableMemory();
  if (!budget.fits(bytes)) throw InputError(subject, lwv::memoryRefusal(what, bytes, budget));
}

void checkMemoryLimitSetting() {
  const lwv::MemoryLimitSetting setting = lwv::memoryLimitSetting();
  if (!setting.valid)
    throw InputError("LWV_MEMORY_LIMIT", "not a size: '" + setting.text + "' (bytes, or with K, M, G or T: 512M, 2G)");
}

}  // namespace lwv::kernel::memory
