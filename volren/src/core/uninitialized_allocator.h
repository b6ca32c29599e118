// uninitialized_allocator.h - vectors that are not zero-filled when sized.
#pragma once

#include <memory>
#include <utility>

namespace volren {

// An allocator whose elements are left uninitialised when a vector is sized
// (value-initialised only when a value is given): for buffers written whole
// before they are read, where zero-filling first costs as much as writing.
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
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialised: no zeros for bytes
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace volren
