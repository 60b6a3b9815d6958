// The apps' global operator new: a block of kHugePageAdviceBytes or more starts on a huge-page
// boundary and is advised into transparent huge pages before anyone touches it
// (large_allocations.hpp says why). Every std::vector of a volume's size in the kernel and the
// plugins comes through here, so no array type has to change. Linked into the apps' executables
// only (the object library lwv_huge_page_new): replacing operator new is a whole-program choice.
//
// The plain and array forms are replaced (a sanitizer's runtime brings its own array forms,
// which would not call these); libstdc++'s nothrow forms call them. The aligned forms stay as
// they are, with their own delete.
#include <stdlib.h>  // posix_memalign

#include <cstdlib>
#include <new>

#include "core/memory/large_allocations.hpp"

namespace {

// A large block starts on a huge-page boundary, so that only its tail is left in 4 KiB pages
// (a 3.9 MiB array of the engine's candidates: one huge page, not none). glibc serves it from
// its own mapping and leaves the unused lead untouched (virtual space, not memory); free() takes
// it back like any other block.
void* allocate(std::size_t bytes) noexcept {
  using lwv::kernel::memory::kHugePageAdviceBytes;
  if (bytes < kHugePageAdviceBytes) return std::malloc(bytes);
  void* block = nullptr;
  if (posix_memalign(&block, lwv::kernel::memory::kHugePageBytes, bytes) != 0) return nullptr;
  lwv::kernel::memory::adviseHugePages(block, bytes);
  return block;
}

}  // namespace

void* operator new(std::size_t bytes) {
  if (bytes == 0) bytes = 1;
  while (true) {
    if (void* block = allocate(bytes)) return block;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* operator new[](std::size_t bytes) { return ::operator new(bytes); }

// The nothrow forms too (std::stable_sort's temporary buffer takes one): every block these
// deletes free must come from the allocation above, or a sanitizer sees new/free mismatched.
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(bytes);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t bytes, const std::nothrow_t& tag) noexcept { return ::operator new(bytes, tag); }
void operator delete(void* block, const std::nothrow_t&) noexcept { std::free(block); }
void operator delete[](void* block, const std::nothrow_t&) noexcept { std::free(block); }

void operator delete(void* block) noexcept { std::free(block); }
void operator delete(void* block, std::size_t) noexcept { std::free(block); }
void operator delete[](void* block) noexcept { std::free(block); }
void operator delete[](void* block, std::size_t) noexcept { std::free(block); }
