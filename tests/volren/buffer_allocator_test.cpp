// The buffer pool: a freed large buffer comes back for its size class only
// (eight per doubling), the pool holds at most its limit, and small buffers
// never enter it.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "core/buffer_allocator.h"

namespace volren {
namespace {

TEST(BufferPool, SizeClassesAreEighthsOfTheirPowerOfTwo) {
  const size_t mib = size_t(1) << 20;
  EXPECT_EQ(pooled_capacity(mib), mib);
  EXPECT_EQ(pooled_capacity(mib + 1), mib + mib / 8);
  EXPECT_EQ(pooled_capacity(3 * mib + 16), 13 * (mib / 4));  // steps of 2 MiB / 8 from 2 MiB
  EXPECT_EQ(pooled_capacity(4 * mib - 1), 4 * mib);
  for (size_t bytes = mib; bytes < 64 * mib; bytes = bytes * 9 / 7 + 12345) {
    EXPECT_GE(pooled_capacity(bytes), bytes);
    EXPECT_LE(double(pooled_capacity(bytes)), 1.125 * double(bytes)) << bytes;
  }
}

TEST(BufferPool, AFreedBufferComesBackForItsSizeClassOnly) {
  if (!buffer_pool_enabled()) GTEST_SKIP() << "no pooling under AddressSanitizer";
  const size_t bytes = 3 * kPooledBytes + 16;
  void* p = pool_allocate(bytes);
  const size_t held = pooled_bytes();
  pool_release(p, bytes);
  EXPECT_EQ(pooled_bytes(), held + pooled_capacity(bytes));
  void* other = pool_allocate(pooled_capacity(bytes) + 1);
  EXPECT_NE(other, p) << "another class gets another buffer";
  EXPECT_EQ(pool_allocate(bytes + 1000), p) << "a request of the same class gets it back";
  EXPECT_EQ(pooled_bytes(), held);
  pool_release(other, pooled_capacity(bytes) + 1);
  pool_release(p, bytes + 1000);
}

TEST(BufferPool, HoldsAtMostItsLimit) {
  if (!buffer_pool_enabled()) GTEST_SKIP() << "no pooling under AddressSanitizer";
  const size_t bytes = kPoolLimitBytes / 5;
  std::vector<void*> buffers;
  for (int i = 0; i < 8; ++i) buffers.push_back(pool_allocate(bytes + size_t(i)));  // one class, eight buffers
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
