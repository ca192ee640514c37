// std::allocator, except that a new element is left as it is, not value-initialised.
#pragma once

#include <memory>
#include <new>
#include <utility>

namespace raycast {

// An allocator that leaves new elements uninitialised, for arrays whose every element is written
// later anyway, perhaps by several threads: filling them first would be a pass of its own, on one
// thread. The BVH's builder also makes room for the 2n nodes a tree over n shapes may need and
// writes only those it uses, so memory it never reaches is never touched (and never resident);
// shrinking the vector to the nodes used then copies nothing.
template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* at) noexcept {
    ::new (static_cast<void*>(at)) U;  // default-initialised: nothing written
  }
  template <typename U, typename... Args>
  void construct(U* at, Args&&... args) {
    ::new (static_cast<void*>(at)) U(std::forward<Args>(args)...);
  }
};

}  // namespace raycast
