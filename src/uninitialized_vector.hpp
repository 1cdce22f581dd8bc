#pragma once
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace curvesmooth {

/// An allocator whose value-less construct() leaves the element as the memory was: resize(n) and the size
/// constructor only reserve what a parallel loop then writes. A large array's pages are cleared by the kernel when
/// first touched (about 1 ms per MB here), so a zeroing constructor both does that on one thread and writes the
/// array twice; first written by the threads that later read it, the cost is shared.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "only for plain data that every reader writes first");
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U*) noexcept {}
  template <class U, class... Args>
  void construct(U* at, Args&&... args) {
    ::new (static_cast<void*>(at)) U(std::forward<Args>(args)...);
  }
};

/// A vector whose elements start unwritten (see UninitializedAllocator): every element must be written before it
/// is read.
template <class T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

}  // namespace curvesmooth
