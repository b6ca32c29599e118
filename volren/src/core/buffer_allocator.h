// buffer_allocator.h - the allocator of pixel buffers and messages: not
// zero-filled when sized, and large ones kept for reuse when freed.
//
// Compositing and rendering need the same few full-image buffers every frame
// (images, layers, messages). Fresh ones from the system are mapped pages
// that fault in and are zeroed on first touch, every frame; a freed buffer
// of at least kPooledBytes goes to a pool instead, and the next request of
// the same size class gets it back with its pages still in place. Classes
// are eight steps per doubling (a buffer is at most 12.5% larger than asked):
// a layer's rectangle and a sparse message change size from frame to frame
// as the view turns, and an exact match would miss the pool every frame.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>

namespace volren {

constexpr size_t kPooledBytes = size_t(1) << 20;
// What the pool keeps at most; beyond it the oldest buffers are freed, and
// a larger buffer goes straight back to the system.
constexpr size_t kPoolLimitBytes = size_t(256) << 20;

size_t pooled_capacity(size_t bytes);          // the size class of a request: what its buffer holds
void* pool_allocate(size_t bytes);             // a pooled buffer of bytes' class, or a new one
void pool_release(void* p, size_t bytes);      // keeps it for the next request of that class
size_t pooled_bytes();                         // what the pool holds now
bool buffer_pool_enabled();                    // false under AddressSanitizer

template <typename T>
struct BufferAllocator {
  using value_type = T;
  BufferAllocator() = default;
  template <typename U>
  BufferAllocator(const BufferAllocator<U>&) noexcept {}
  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    return static_cast<T*>(bytes >= kPooledBytes ? pool_allocate(bytes) : ::operator new(bytes));
  }
  void deallocate(T* p, size_t n) noexcept {
    const size_t bytes = n * sizeof(T);
    if (bytes >= kPooledBytes)
      pool_release(p, bytes);
    else
      ::operator delete(p);
  }
  // Sizing a vector leaves its elements uninitialised: buffers are written
  // whole before they are read. Given a value, an element takes it.
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <typename U>
  bool operator==(const BufferAllocator<U>&) const noexcept { return true; }
};

}  // namespace volren
