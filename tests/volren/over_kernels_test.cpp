// The over kernels: the x/255 formula for every product, and every
// instruction set bit-identical to the scalar kernel.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "composite/over_kernels.h"

namespace volren {
namespace {

TEST(Div255, MatchesRoundToNearestForAll65536Products) {
  for (uint32_t a = 0; a < 256; ++a)
    for (uint32_t b = 0; b < 256; ++b) {
      const uint32_t x = a * b;
      const uint32_t nearest = (2 * x + 255) / 510;  // floor(x / 255 + 1/2)
      ASSERT_EQ(div255(x), nearest) << a << " * " << b;
    }
}

// Premultiplied random pixels (colour <= alpha), with runs of alpha 0 and
// alpha 255 and an odd count so that every kernel's scalar tail runs too.
std::vector<uint8_t> random_rgba8(size_t pixels, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> v(pixels * 4);
  for (size_t p = 0; p < pixels; ++p) {
    const uint8_t a = p % 7 == 0 ? 0 : (p % 7 == 1 ? 255 : static_cast<uint8_t>(rng() & 255));
    for (int c = 0; c < 3; ++c) v[p * 4 + c] = a ? static_cast<uint8_t>(rng() % (a + 1u)) : 0;
    v[p * 4 + 3] = a;
  }
  return v;
}

std::vector<float> random_rgba32f(size_t pixels, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<float> v(pixels * 4);
  for (size_t p = 0; p < pixels; ++p) {
    const float a = p % 7 == 0 ? 0.0f : (p % 7 == 1 ? 1.0f : u(rng));
    for (int c = 0; c < 3; ++c) v[p * 4 + c] = a * u(rng);
    v[p * 4 + 3] = a;
  }
  return v;
}

class KernelTest : public ::testing::TestWithParam<KernelIsa> {
 protected:
  void SetUp() override {
    if (!cpu_supports(GetParam())) GTEST_SKIP() << kernel_isa_name(GetParam()) << " is not supported by this CPU";
  }
};

TEST_P(KernelTest, Rgba8IsBitIdenticalToScalar) {
  constexpr size_t n = 1003;
  const auto f = random_rgba8(n, 1), b = random_rgba8(n, 2);
  std::vector<uint8_t> expect(n * 4), got(n * 4);
  over_kernels(KernelIsa::scalar).rgba8(f.data(), b.data(), expect.data(), n);
  over_kernels(GetParam()).rgba8(f.data(), b.data(), got.data(), n);
  EXPECT_EQ(std::memcmp(expect.data(), got.data(), got.size()), 0);
  // Front alpha 255 hides the back exactly; front alpha 0 shows it exactly.
  for (size_t p = 0; p < n; ++p) {
    if (f[p * 4 + 3] == 255) {
      EXPECT_EQ(std::memcmp(&got[p * 4], &f[p * 4], 4), 0) << p;
    }
    if (f[p * 4 + 3] == 0) {
      EXPECT_EQ(std::memcmp(&got[p * 4], &b[p * 4], 4), 0) << p;
    }
  }
}

TEST_P(KernelTest, Rgba8AllTransparentAndAllOpaqueImages) {
  constexpr size_t n = 257;
  const auto b = random_rgba8(n, 3);
  std::vector<uint8_t> clear(n * 4, 0), opaque(n * 4, 255), out(n * 4);
  over_kernels(GetParam()).rgba8(clear.data(), b.data(), out.data(), n);
  EXPECT_EQ(out, b);
  over_kernels(GetParam()).rgba8(opaque.data(), b.data(), out.data(), n);
  EXPECT_EQ(out, opaque);
}

TEST_P(KernelTest, Rgba32fIsBitIdenticalToScalar) {
  constexpr size_t n = 1001;
  const auto f = random_rgba32f(n, 4), b = random_rgba32f(n, 5);
  std::vector<float> expect(n * 4), got(n * 4);
  over_kernels(KernelIsa::scalar).rgba32f(f.data(), b.data(), expect.data(), n);
  over_kernels(GetParam()).rgba32f(f.data(), b.data(), got.data(), n);
  EXPECT_EQ(std::memcmp(expect.data(), got.data(), got.size() * sizeof(float)), 0);
}

TEST_P(KernelTest, OutputMayAliasTheBackImage) {
  constexpr size_t n = 99;
  const auto f = random_rgba8(n, 6);
  auto b = random_rgba8(n, 7);
  std::vector<uint8_t> expect(n * 4);
  over_kernels(KernelIsa::scalar).rgba8(f.data(), b.data(), expect.data(), n);
  over_kernels(GetParam()).rgba8(f.data(), b.data(), b.data(), n);
  EXPECT_EQ(b, expect);
}

INSTANTIATE_TEST_SUITE_P(Isa, KernelTest,
                         ::testing::Values(KernelIsa::scalar, KernelIsa::sse2, KernelIsa::avx2, KernelIsa::avx512),
                         [](const auto& info) { return std::string(kernel_isa_name(info.param)); });

TEST(KernelDispatch, TheBestSupportedIsaIsTheWidest) {
  const auto isas = supported_kernel_isas();
  ASSERT_FALSE(isas.empty());
  EXPECT_EQ(isas.front(), KernelIsa::scalar);
  EXPECT_EQ(best_kernel_isa(), isas.back());
  EXPECT_EQ(fastest_over_kernels().rgba8, over_kernels(fastest_isa_rgba8()).rgba8);
  EXPECT_EQ(fastest_over_kernels().rgba32f, over_kernels(fastest_isa_rgba32f()).rgba32f);
  EXPECT_NE(fastest_isa_rgba32f(), KernelIsa::avx512);
}

}  // namespace
}  // namespace volren
