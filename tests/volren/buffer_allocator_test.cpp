// The buffer pool: a freed large buffer comes back for the same size only,
// the pool holds at most its limit, and small buffers never enter it.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "core/buffer_allocator.h"

namespace volren {
namespace {

TEST(BufferPool, AFreedBufferComesBackForItsSizeOnly) {
  if (!buffer_pool_enabled()) GTEST_SKIP() << "no pooling under AddressSanitizer";
  const size_t bytes = 3 * kPooledBytes + 16;
  void* p = pool_allocate(bytes);
  const size_t held = pooled_bytes();
  pool_release(p, bytes);
  EXPECT_EQ(pooled_bytes(), held + bytes);
  void* other = pool_allocate(bytes + 1);
  EXPECT_NE(other, p) << "another size gets another buffer";
  EXPECT_EQ(pool_allocate(bytes), p);
  EXPECT_EQ(pooled_bytes(), held);
  pool_release(other, bytes + 1);
  pool_release(p, bytes);
}

TEST(BufferPool, HoldsAtMostItsLimit) {
  if (!buffer_pool_enabled()) GTEST_SKIP() << "no pooling under AddressSanitizer";
  const size_t bytes = kPoolLimitBytes / 5;
  std::vector<void*> buffers;
  for (int i = 0; i < 8; ++i) buffers.push_back(pool_allocate(bytes + size_t(i)));  // eight sizes
  for (int i = 0; i < 8; ++i) pool_release(buffers[size_t(i)], bytes + size_t(i));
  EXPECT_LE(pooled_bytes(), kPoolLimitBytes);
  EXPECT_GE(pooled_bytes(), 4 * bytes) << "the newest are kept";
}

// Vectors of the allocator: small ones bypass the pool; threads share it.
TEST(BufferPool, VectorsAndThreads) {
  const size_t before = pooled_bytes();
  { std::vector<float, BufferAllocator<float>> small(100); }
  EXPECT_EQ(pooled_bytes(), before);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t] {
      for (int i = 0; i < 50; ++i) {
        std::vector<uint8_t, BufferAllocator<uint8_t>> v(kPooledBytes + size_t(t) * 64);
        v.front() = v.back() = uint8_t(i);
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_LE(pooled_bytes(), kPoolLimitBytes);
}

}  // namespace
}  // namespace volren
