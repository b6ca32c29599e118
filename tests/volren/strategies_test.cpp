// The compositing strategies on in-process ranks (threads over
// LocalTransportHub): every strategy, for 1 to 8 ranks, equals the serial
// over-composite in visibility order, and empty ranks send no pixels.
#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <random>
#include <thread>

#include "composite/strategies.h"

namespace volren {
namespace {

// Heap memory comes filled with 0xa5 bytes, not zeros (glibc's perturb): a
// pixel the compositing reads before writing it shows in the image.
[[maybe_unused]] const int kHeapPerturbed = mallopt(M_PERTURB, 0xa5);

struct RankImage {
  Image image;
  ScreenRect valid;
};

// Premultiplied noise inside a random rectangle (sometimes empty).
RankImage random_rank_image(int w, int h, std::mt19937& rng, bool empty) {
  RankImage r{Image(w, h), {}};
  if (empty) return r;
  std::uniform_int_distribution<int> x(0, w), y(0, h);
  int x0 = x(rng), x1 = x(rng), y0 = y(rng), y1 = y(rng);
  r.valid = {std::min(x0, x1), std::min(y0, y1), std::max(x0, x1) + 1, std::max(y0, y1) + 1};
  r.valid = intersect(r.valid, {0, 0, w, h});
  std::uniform_real_distribution<float> u(0, 1);
  for (int yy = r.valid.y0; yy < r.valid.y1; ++yy)
    for (int xx = r.valid.x0; xx < r.valid.x1; ++xx) {
      float* p = r.image.pixel(xx, yy);
      p[3] = u(rng) < 0.1f ? 1.0f : u(rng);
      for (int c = 0; c < 3; ++c) p[c] = p[3] * u(rng);
    }
  return r;
}

Image serial_composite(const std::vector<RankImage>& ranks, const std::vector<int>& order) {
  Image acc(ranks[0].image.width, ranks[0].image.height);
  const OverKernels& k = over_kernels(KernelIsa::scalar);
  for (int r : order) k.rgba32f(acc.rgba.data(), ranks[r].image.rgba.data(), acc.rgba.data(), acc.rgba.size() / 4);
  return acc;
}

// Each rank's image in T channels: float as given, or rounded to 8 bits.
const Image& pixels_of(const Image& img, const Image*) { return img; }
Image8 pixels_of(const Image& img, const Image8*) { return to_rgba8(img); }

template <typename T = float>
std::vector<ImageOf<T>> run_ranks(CompositeStrategy s, const std::vector<RankImage>& ranks, const std::vector<int>& order,
                                  std::vector<CompositeStats>& stats, int blend_threads = 1,
                                  LayerFormat format = LayerFormat::dense,
                                  const OverKernels& kernels = over_kernels(best_kernel_isa())) {
  const int n = static_cast<int>(ranks.size());
  LocalTransportHub hub(n);
  std::vector<ImageOf<T>> out(n);
  stats.assign(n, {});
  std::vector<std::thread> threads;
  for (int r = 0; r < n; ++r)
    threads.emplace_back([&, r] {
      const ImageOf<T> mine = pixels_of(ranks[r].image, static_cast<const ImageOf<T>*>(nullptr));
      CompositeJob<T> job{&mine, ranks[r].valid, order, format};
      out[r] = composite(s, hub.endpoint(r), job, Blender{&kernels, blend_threads}, &stats[r]);
    });
  for (auto& t : threads) t.join();
  return out;
}

float max_difference(const Image& a, const Image& b) {
  float d = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) d = std::max(d, std::abs(a.rgba[i] - b.rgba[i]));
  return d;
}

class StrategyTest : public ::testing::TestWithParam<CompositeStrategy> {};

TEST_P(StrategyTest, EqualsTheSerialCompositeForOneToEightRanks) {
  std::mt19937 rng(5);
  for (int n = 1; n <= 8; ++n)
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<RankImage> ranks;
      for (int r = 0; r < n; ++r) ranks.push_back(random_rank_image(37, 29, rng, r == 1 && trial == 1));
      std::vector<int> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), rng);
      std::vector<CompositeStats> stats;
      const std::vector<Image> out = run_ranks(GetParam(), ranks, order, stats);
      ASSERT_EQ(out[0].width, 37) << n;
      EXPECT_LE(max_difference(out[0], serial_composite(ranks, order)), 2e-6f) << n << " ranks, trial " << trial;
      for (int r = 1; r < n; ++r) EXPECT_TRUE(out[r].rgba.empty()) << "only rank 0 gets the image";

    }
}

// Every strategy of the table, and radix-k with groups of at most 2 and 3
// (binary-swap-like rounds for powers of two, mixed rounds for 6).
std::vector<CompositeStrategy> strategies_under_test() {
  std::vector<CompositeStrategy> out;
  for (const CompositeStrategyInfo& s : composite_strategies()) out.push_back({s.name});
  out.push_back({"radixk", 2});
  out.push_back({"radixk", 3});
  return out;
}

INSTANTIATE_TEST_SUITE_P(All, StrategyTest, ::testing::ValuesIn(strategies_under_test()), [](const auto& info) {
  return std::string(composite_strategy_name(info.param)) + (info.param.radix ? std::to_string(info.param.radix) : "");
});

// Only non-empty rectangles travel: with every rank empty, each message is a
// header and nothing else.
TEST_P(StrategyTest, EmptyRanksSendNoPixels) {
  std::mt19937 rng(2);
  for (int n : {2, 3, 5, 8}) {
    std::vector<RankImage> ranks;
    for (int r = 0; r < n; ++r) ranks.push_back(random_rank_image(40, 30, rng, true));
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::vector<CompositeStats> stats;
    const Image out = run_ranks(GetParam(), ranks, order, stats)[0];
    for (int r = 0; r < n; ++r) {
      EXPECT_EQ(stats[r].bytes_sent, static_cast<long long>(kLayerHeaderBytes) * stats[r].messages_sent) << n << " ranks, rank " << r;
    }
    EXPECT_EQ(*std::max_element(out.rgba.begin(), out.rgba.end()), 0.0f);
  }
}

// 8-bit pixels: direct send blends in the serial order, so it matches the
// serial 8-bit composite bit for bit; binary swap blends in a tree, and each
// of its roundings may land on the other side (8-bit over is not
// associative). Each pixel costs 4 bytes instead of 16.
TEST(Strategies, EightBitPixelsFollowTheSerial8BitComposite) {
  const long long kHeader = static_cast<long long>(kLayerHeaderBytes);
  std::mt19937 rng(21);
  for (int n : {2, 3, 5, 6, 8}) {
    std::vector<RankImage> ranks;
    for (int r = 0; r < n; ++r) ranks.push_back(random_rank_image(48, 40, rng, false));
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Image8 serial(48, 40);
    for (int r : order) {
      const Image8 layer = to_rgba8(ranks[r].image);
      over_kernels(KernelIsa::scalar).rgba8(serial.rgba.data(), layer.rgba.data(), serial.rgba.data(), serial.rgba.size() / 4);
    }
    std::vector<CompositeStats> stats8, stats32;
    EXPECT_EQ(run_ranks<uint8_t>(CompositeStrategy{"direct"}, ranks, order, stats8)[0].rgba, serial.rgba) << n;
    run_ranks(CompositeStrategy{"direct"}, ranks, order, stats32);
    for (int r = 0; r < n; ++r)
      EXPECT_EQ(stats32[r].bytes_sent - kHeader * stats32[r].messages_sent,
                4 * (stats8[r].bytes_sent - kHeader * stats8[r].messages_sent)) << n;
    // Radix-k's one round of all N ranks (its default k, 8) is direct send's
    // serial order; in rounds of 2 it blends as binary swap does.
    EXPECT_EQ(run_ranks<uint8_t>(CompositeStrategy{"radixk"}, ranks, order, stats8)[0].rgba, serial.rgba) << n;
    for (const CompositeStrategy& s : {CompositeStrategy{"bswap"}, CompositeStrategy{"radixk", 2}}) {
      const Image8 tree = run_ranks<uint8_t>(s, ranks, order, stats8)[0];
      int worst = 0;
      for (size_t i = 0; i < serial.rgba.size(); ++i) worst = std::max(worst, std::abs(tree.rgba[i] - serial.rgba[i]));
      EXPECT_LE(worst, n - 1) << n << " ranks, " << composite_strategy_name(s)
                              << ": each blend after the first may round the other way";
    }
  }
}

TEST(Strategies, AllStrategiesGiveTheSameImage) {
  std::mt19937 rng(9);
  std::vector<RankImage> ranks;
  for (int r = 0; r < 6; ++r) ranks.push_back(random_rank_image(64, 48, rng, false));
  const std::vector<int> order{3, 0, 5, 1, 4, 2};
  std::vector<CompositeStats> stats;
  const Image direct = run_ranks(CompositeStrategy{"direct"}, ranks, order, stats)[0];
  const Image bswap = run_ranks(CompositeStrategy{"bswap"}, ranks, order, stats)[0];
  EXPECT_LE(max_difference(direct, bswap), 2e-6f);
}

// Holes of empty pixels (every byte zero) in blobs, as a brick's image has
// around its silhouette, so that layers have runs of both kinds.
void punch_holes(RankImage& r, std::mt19937& rng) {
  std::uniform_real_distribution<double> phase(0, 6.3), freq(0.1, 0.6);
  const double px = phase(rng), py = phase(rng), fx = freq(rng), fy = freq(rng);
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x)
      if (std::sin(fx * x + px) * std::cos(fy * y + py) > 0.2) std::fill_n(r.image.pixel(x, y), 4, 0.0f);
}

// Sparse layers skip empty pixels, which blend as nothing: every strategy
// gives the same bits sparse, dense or automatic, in float and in 8 bits, and
// sends fewer bytes sparse.
TEST_P(StrategyTest, SparseAndDenseGiveTheSameBits) {
  std::mt19937 rng(31);
  for (int n = 1; n <= 8; ++n) {
    std::vector<RankImage> ranks;
    for (int r = 0; r < n; ++r) {
      ranks.push_back(random_rank_image(53, 41, rng, r == 2));
      punch_holes(ranks.back(), rng);
    }
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<CompositeStats> dense_stats, sparse_stats, auto_stats;
    const Image dense = run_ranks(GetParam(), ranks, order, dense_stats, 1, LayerFormat::dense)[0];
    const Image sparse = run_ranks(GetParam(), ranks, order, sparse_stats, 2, LayerFormat::sparse)[0];
    const Image automatic = run_ranks(GetParam(), ranks, order, auto_stats, 1, LayerFormat::automatic)[0];
    EXPECT_EQ(dense.rgba, sparse.rgba) << n << " ranks";
    EXPECT_EQ(dense.rgba, automatic.rgba) << n << " ranks";
    const Image8 dense8 = run_ranks<uint8_t>(GetParam(), ranks, order, dense_stats, 1, LayerFormat::dense)[0];
    const Image8 sparse8 = run_ranks<uint8_t>(GetParam(), ranks, order, sparse_stats, 1, LayerFormat::sparse)[0];
    EXPECT_EQ(dense8.rgba, sparse8.rgba) << n << " ranks, 8 bits";
    long long dense_bytes = 0, sparse_bytes = 0;
    for (int r = 0; r < n; ++r) {
      dense_bytes += dense_stats[r].bytes_sent;
      sparse_bytes += sparse_stats[r].bytes_sent;
    }
    if (n > 1) {
      EXPECT_LT(sparse_bytes, dense_bytes) << n << " ranks";
    }
  }
}

// Dense layers that all cover the whole image: each rank's first two
// sources blend in one pass (front over back straight into the canvas),
// in every position of the visibility order.
TEST_P(StrategyTest, PairedFirstSourcesKeepTheirOrder) {
  std::mt19937 rng(17);
  for (int n : {2, 3, 4, 5, 8}) {
    std::vector<RankImage> ranks;
    for (int r = 0; r < n; ++r) {
      ranks.push_back(random_rank_image(24, 16, rng, false));
      ranks.back().valid = {0, 0, 24, 16};  // noise only in its rectangle, but every pixel may be drawn
    }
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<int> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), rng);
      std::vector<CompositeStats> stats;
      const Image out = run_ranks(GetParam(), ranks, order, stats)[0];
      EXPECT_LE(max_difference(out, serial_composite(ranks, order)), 2e-6f) << n << " ranks, trial " << trial;
    }
  }
}

// Rank 0 receives a gathered region straight into the final image when its
// message is the size of the whole region dense. A sparse layer can be that
// size too (two run pairs cost as much as one empty float pixel): it must
// still land as runs.
TEST_P(StrategyTest, ASparseLayerTheSizeOfADenseRegionStillLandsRight) {
  for (int n : {2, 4}) {
    std::vector<RankImage> ranks(n, RankImage{Image(6, 2 * n), {0, 0, 6, 2 * n}});
    for (RankImage& r : ranks)
      for (size_t p = 0; p < r.image.rgba.size(); p += 4) r.image.rgba[p + 3] = r.image.rgba[p] = 0.25f;
    // Each rank's 2-row region: one empty pixel, at its start, in every rank.
    for (RankImage& r : ranks)
      for (int b = 0; b < n; ++b) std::fill_n(r.image.pixel(0, 2 * b), 4, 0.0f);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::vector<CompositeStats> stats;
    // Every strategy's final regions are 2 rows here, like direct send's bands.
    const Image out = run_ranks(GetParam(), ranks, order, stats, 1, LayerFormat::sparse)[0];
    EXPECT_LE(max_difference(out, serial_composite(ranks, order)), 2e-6f) << n << " ranks";
  }
}

// Over kernels that count the pixels they blend (summed over every rank).
std::atomic<long long> g_blended{0};
const OverKernels& counting_kernels() {
  static const OverKernels k{
      [](const uint8_t* f, const uint8_t* b, uint8_t* o, size_t n) {
        g_blended += static_cast<long long>(n);
        over_kernels(KernelIsa::scalar).rgba8(f, b, o, n);
      },
      [](const float* f, const float* b, float* o, size_t n) {
        g_blended += static_cast<long long>(n);
        over_kernels(KernelIsa::scalar).rgba32f(f, b, o, n);
      }};
  return k;
}

// Empty pixels are skipped on the accumulator's side too: where only one
// rank covers a pixel, it is copied, not blended. Two ranks whose active
// columns overlap in 10 of 64: only those 10 columns are blended, dense or
// sparse, in front or behind, whatever the strategy.
TEST_P(StrategyTest, PixelsThatOnlyOneRankCoversAreCopiedNotBlended) {
  const int w = 64, h = 16;
  std::vector<RankImage> ranks{{Image(w, h), {0, 0, 40, h}}, {Image(w, h), {30, 0, w, h}}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.05f, 1.0f);
  for (RankImage& r : ranks)
    for (int y = 0; y < h; ++y)
      for (int x = r.valid.x0; x < r.valid.x1; ++x) {
        float* p = r.image.pixel(x, y);
        p[3] = u(rng);
        for (int c = 0; c < 3; ++c) p[c] = p[3] * u(rng);
      }
  for (const std::vector<int>& order : {std::vector<int>{0, 1}, std::vector<int>{1, 0}})
    for (LayerFormat format : {LayerFormat::dense, LayerFormat::sparse}) {
      std::vector<CompositeStats> stats;
      g_blended = 0;
      const Image out = run_ranks(GetParam(), ranks, order, stats, 1, format, counting_kernels())[0];
      EXPECT_EQ(g_blended, 10 * h) << layer_format_name(format) << ", rank " << order[0] << " in front";
      EXPECT_EQ(max_difference(out, serial_composite(ranks, order)), 0.0f) << layer_format_name(format);
      g_blended = 0;
      const Image8 out8 = run_ranks<uint8_t>(GetParam(), ranks, order, stats, 1, format, counting_kernels())[0];
      EXPECT_EQ(g_blended, 10 * h) << "8 bits, " << layer_format_name(format);
    }
}

// --composite-threads splits rows, never pixels: any count gives the same bits.
TEST_P(StrategyTest, BlendingThreadsChangeNoBit) {
  std::mt19937 rng(13);
  std::vector<RankImage> ranks;
  for (int r = 0; r < 5; ++r) ranks.push_back(random_rank_image(640, 480, rng, false));  // bands of 61k pixels: 3 threads
  const std::vector<int> order{2, 4, 0, 3, 1};
  std::vector<CompositeStats> stats;
  const Image one = run_ranks(GetParam(), ranks, order, stats, 1)[0];
  const Image three = run_ranks(GetParam(), ranks, order, stats, 3)[0];
  EXPECT_EQ(one.rgba, three.rgba);
}

TEST(Strategies, NamesAndErrors) {
  EXPECT_EQ(parse_composite_strategy("direct"), CompositeStrategy{"direct"});
  EXPECT_EQ(parse_composite_strategy("bswap"), CompositeStrategy{"bswap"});
  EXPECT_EQ(parse_composite_strategy("radixk", 4), (CompositeStrategy{"radixk", 4}));
  EXPECT_ANY_THROW(parse_composite_strategy("radix"));
  EXPECT_ANY_THROW(parse_composite_strategy("direct", 4));  // --radix without radixk
  EXPECT_ANY_THROW(parse_composite_strategy("radixk", 1));
  LocalTransportHub hub(2);
  Image img(4, 4);
  CompositeJob job{&img, {0, 0, 4, 4}, {0, 0}};
  EXPECT_THROW(composite(CompositeStrategy{"direct"}, hub.endpoint(0), job, Blender{&over_kernels(KernelIsa::scalar)}),
               std::invalid_argument);
}

// The rounds multiply to N, each group at most k unless a prime above k
// forces it; k = N is direct send's one round, k = 2 binary swap's.
TEST(Strategies, RadixRounds) {
  EXPECT_EQ(radix_rounds(1, 0), std::vector<int>{});
  EXPECT_EQ(radix_rounds(8, 8), std::vector<int>{8});
  EXPECT_EQ(radix_rounds(8, 2), (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(radix_rounds(8, 4), (std::vector<int>{4, 2}));
  EXPECT_EQ(radix_rounds(6, 4), (std::vector<int>{3, 2}));
  EXPECT_EQ(radix_rounds(7, 4), std::vector<int>{7});
  EXPECT_EQ(radix_rounds(12, 0), (std::vector<int>{6, 2}));
  EXPECT_EQ(radix_rounds(64, 0), (std::vector<int>{8, 8}));
  for (int n = 1; n <= 64; ++n)
    for (int k = 2; k <= 9; ++k) {
      int product = 1;
      for (int f : radix_rounds(n, k)) product *= f;
      EXPECT_EQ(product, n) << n << " ranks, k " << k;
    }
}

}  // namespace
}  // namespace volren
