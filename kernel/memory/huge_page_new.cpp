// The apps' global operator new: a block of kHugePageAdviceBytes or more is advised into
// transparent huge pages before anyone touches it (large_allocations.hpp says why). Every
// std::vector of a volume's size in the kernel and the plugins goes through here, so no array
// type has to change. Linked into the apps' executables only (the object library
// lwv_huge_page_new): a replacement of operator new is a whole-program choice.
//
// Only the plain forms (and the sized delete) are replaced: libstdc++'s array and nothrow forms
// call these;
// the aligned forms (aligned_alloc) stay as they are, with their own delete.
#include <cstdlib>
#include <new>

#include "memory/large_allocations.hpp"

void* operator new(std::size_t bytes) {
  if (bytes == 0) bytes = 1;
  while (true) {
    if (void* block = std::malloc(bytes)) {
      if (bytes >= lwv::kernel::memory::kHugePageAdviceBytes) lwv::kernel::memory::adviseHugePages(block, bytes);
      return block;
    }
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void operator delete(void* block) noexcept { std::free(block); }
void operator delete(void* block, std::size_t) noexcept { std::free(block); }
