// A std::vector whose resize leaves new elements of trivial types uninitialised, for the
// per-voxel arrays that a pass writes whole right after it sizes them: value-initialising one
// first (a memset of every page, on one core) cost as much as the pass that then fills it.
#pragma once

#include <memory>
#include <type_traits>
#include <vector>

namespace lwv::kernel {

/// std::allocator, except that value-initialisation (resize(n), vector(n)) of a trivial type
/// default-initialises, leaving the memory as it comes.
template <typename T>
struct UninitializedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <typename U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    std::construct_at(p, std::forward<Args>(args)...);
  }
};

/// Every element must be written before it is read.
template <typename T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

}  // namespace lwv::kernel
