// Layers, dense and sparse: the runs of a known image, their messages, what
// a malformed message does, and blending a sparse layer against a dense one.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "composite/layer.h"

namespace volren {
namespace {

// 8 wide, 3 high: row 0 active at x 2..4, row 1 empty, row 2 active at 0 and 7.
Image8 known_image() {
  Image8 img(8, 3);
  auto set = [&](int x, int y) { img.pixel(x, y)[3] = static_cast<uint8_t>(10 * x + y + 1); };
  for (int x = 2; x < 5; ++x) set(x, 0);
  set(0, 2);
  set(7, 2);
  return img;
}

TEST(Layer, RunsOfAKnownImage) {
  const Layer<uint8_t> l = crop(known_image(), {0, 0, 8, 3}, LayerFormat::sparse);
  ASSERT_TRUE(l.sparse());
  // (empty, active) per row; a row ends when its runs reach its width.
  EXPECT_EQ(l.runs, (std::vector<uint32_t>{2, 3, 3, 0, /**/ 8, 0, /**/ 0, 1, 6, 1}));
  EXPECT_EQ(l.active_pixels(), 5);
  EXPECT_EQ(l.rgba[3], 21);   // (2, 0)
  EXPECT_EQ(l.rgba[19], 73);  // (7, 2)
  const Message m = encode(l);
  EXPECT_EQ(m.size(), kLayerHeaderBytes + 10 * sizeof(uint32_t) + 5 * 4);
  const Layer<uint8_t> back = decode<uint8_t>(m);
  EXPECT_EQ(back.runs, l.runs);
  EXPECT_EQ(back.rgba, l.rgba);
}

TEST(Layer, AutomaticIsSparseUpToTheCrossoverOnly) {
  Image8 img(10, 10);
  EXPECT_TRUE(crop(img, {0, 0, 10, 10}, LayerFormat::automatic).rgba.empty());
  const int at_crossover = static_cast<int>(sparse_crossover<uint8_t> * 100);
  for (int i = 0; i < at_crossover; ++i) img.rgba[size_t(i) * 4 + 3] = 1;
  EXPECT_TRUE(crop(img, {0, 0, 10, 10}, LayerFormat::automatic).sparse());
  img.rgba[size_t(at_crossover) * 4 + 3] = 1;  // one pixel over
  EXPECT_FALSE(crop(img, {0, 0, 10, 10}, LayerFormat::automatic).sparse());
  EXPECT_TRUE(crop(img, {0, 0, 10, 10}, LayerFormat::sparse).sparse());
  EXPECT_FALSE(crop(img, {0, 0, 10, 10}, LayerFormat::dense).sparse());
}

TEST(Layer, PastingASparseLayerRestoresTheImage) {
  const Image8 img = known_image();
  Image8 out(8, 3);
  paste(out, crop(img, {0, 0, 8, 3}, LayerFormat::sparse));
  EXPECT_EQ(out.rgba, img.rgba);
}

// A byte of a pixel other than alpha keeps it active: nothing is lost.
TEST(Layer, OnlyAllZeroPixelsAreEmpty) {
  Image img(3, 1);
  img.pixel(1, 0)[0] = -0.0f;  // a sign bit
  img.pixel(2, 0)[2] = 1e-40f;  // a denormal colour, alpha 0
  const Layer<float> l = crop(img, {0, 0, 3, 1}, LayerFormat::sparse);
  EXPECT_EQ(l.runs, (std::vector<uint32_t>{1, 2}));
}

Message with_runs(std::vector<int32_t> header, std::vector<uint32_t> runs, size_t data_bytes) {
  Message m(header.size() * 4 + runs.size() * 4 + data_bytes);
  std::memcpy(m.data(), header.data(), header.size() * 4);
  if (!runs.empty()) std::memcpy(m.data() + header.size() * 4, runs.data(), runs.size() * 4);
  return m;
}

TEST(Layer, MalformedMessagesThrow) {
  EXPECT_THROW(decode<uint8_t>(Message(10)), std::runtime_error);                          // short
  EXPECT_THROW(decode<uint8_t>(with_runs({0, 0, 2, 1, 0}, {}, 4)), std::runtime_error);    // a pixel short
  EXPECT_THROW(decode<uint8_t>(with_runs({0, 0, 2, 1, -1}, {}, 8)), std::runtime_error);   // negative run count
  EXPECT_THROW(decode<uint8_t>(with_runs({0, 0, 2, 1, 1}, {1, 0}, 0)), std::runtime_error); // row short
  EXPECT_THROW(decode<uint8_t>(with_runs({0, 0, 2, 1, 1}, {1, 2}, 8)), std::runtime_error); // row long
  EXPECT_THROW(decode<uint8_t>(with_runs({0, 0, 2, 1, 1}, {0, 2}, 4)), std::runtime_error); // data short
  EXPECT_THROW(decode<uint8_t>(with_runs({0, 0, 2, 1, 2}, {0, 0}, 0)), std::runtime_error); // runs missing
  EXPECT_THROW(decode<uint8_t>(with_runs({0, 0, 0, 0, 1}, {0, 0}, 0)), std::runtime_error); // runs of nothing
  EXPECT_THROW(decode<uint8_t>(with_runs({0, 0, 2, 1, 1 << 30}, {}, 0)), std::runtime_error);
  EXPECT_NO_THROW(decode<uint8_t>(with_runs({0, 0, 2, 1, 2}, {0, 0, 1, 1}, 4)));  // an empty pair is allowed
}

// Random pixels with empty holes: blending the sparse layer behind and in
// front gives the dense layer's bits, on every thread count.
TEST(Layer, SparseBlendsLikeDense) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  Image layer_img(400, 300), acc(400, 300);  // enough active pixels for 3 threads
  for (size_t p = 0; p < acc.rgba.size(); p += 4) {
    acc.rgba[p + 3] = u(rng);
    for (int c = 0; c < 3; ++c) acc.rgba[p + c] = acc.rgba[p + 3] * u(rng);
    if (u(rng) < 0.4f) continue;  // empty in the layer
    layer_img.rgba[p + 3] = u(rng);
    for (int c = 0; c < 3; ++c) layer_img.rgba[p + c] = layer_img.rgba[p + 3] * u(rng);
  }
  const ScreenRect r{5, 3, 391, 297};
  const Layer<float> dense = crop(layer_img, r, LayerFormat::dense), sparse = crop(layer_img, r, LayerFormat::sparse);
  ASSERT_TRUE(sparse.sparse());
  for (int threads : {1, 3}) {
    const Blender b{&over_kernels(best_kernel_isa()), threads};
    Image a = acc, c = acc;
    composite_behind(a, dense, b);
    composite_behind(c, sparse, b);
    EXPECT_EQ(a.rgba, c.rgba) << threads << " threads, behind";
    composite_in_front(a, dense, b);
    composite_in_front(c, sparse, b);
    EXPECT_EQ(a.rgba, c.rgba) << threads << " threads, in front";
  }
}

}  // namespace
}  // namespace volren
