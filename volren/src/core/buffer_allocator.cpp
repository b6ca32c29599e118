#include "core/buffer_allocator.h"

#include <algorithm>
#include <cstdlib>
#include <list>
#include <mutex>
#include <new>

#include "core/sanitizers.h"

namespace volren {

namespace {

// Under AddressSanitizer every buffer is the system's, so that a use after
// free is still caught.
constexpr bool kPooling = !kAddressSanitizer;

struct Pool {
  struct Buffer {
    void* p;
    size_t bytes;
  };
  std::mutex mutex;
  std::list<Buffer> free;  // oldest first
  size_t held = 0;
};

Pool& pool() {
  static Pool* p = new Pool;  // never destroyed: buffers may be freed during exit
  return *p;
}

void* system_allocate(size_t bytes) {
  void* p = std::malloc(bytes);
  if (!p) throw std::bad_alloc();
  return p;
}

}  // namespace

size_t pooled_capacity(size_t bytes) {
  size_t power = 1;
  while (power <= bytes / 2) power *= 2;  // the largest power of two not above bytes
  const size_t step = std::max<size_t>(power / 8, 1);
  return (bytes + step - 1) / step * step;
}

void* pool_allocate(size_t requested) {
  const size_t bytes = pooled_capacity(requested);
  // A buffer that will never be pooled is the size asked: under
  // AddressSanitizer its redzone then starts where the buffer ends.
  if (!kPooling || bytes > kPoolLimitBytes) return system_allocate(requested);
  {
    Pool& pl = pool();
    std::lock_guard<std::mutex> lock(pl.mutex);
    for (auto it = pl.free.begin(); it != pl.free.end(); ++it)
      if (it->bytes == bytes) {
        void* p = it->p;
        pl.held -= bytes;
        pl.free.erase(it);
        return p;
      }
  }
  return system_allocate(bytes);
}

void pool_release(void* p, size_t requested) {
  const size_t bytes = pooled_capacity(requested);
  if (!kPooling || bytes > kPoolLimitBytes) return std::free(p);
  Pool& pl = pool();
  std::lock_guard<std::mutex> lock(pl.mutex);
  try {
    pl.free.push_back({p, bytes});
  } catch (const std::bad_alloc&) {  // (called from a noexcept deallocate)
    return std::free(p);
  }
  pl.held += bytes;
  while (pl.held > kPoolLimitBytes) {
    std::free(pl.free.front().p);
    pl.held -= pl.free.front().bytes;
    pl.free.pop_front();
  }
}

bool buffer_pool_enabled() { return kPooling; }

size_t pooled_bytes() {
  Pool& pl = pool();
  std::lock_guard<std::mutex> lock(pl.mutex);
  return pl.held;
}

}  // namespace volren
