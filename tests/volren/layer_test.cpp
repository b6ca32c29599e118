// Layers, dense and sparse: the runs of a known image, their messages, what
// a malformed message does, and blending a sparse layer against a dense one.
#include <gtest/gtest.h>
#include <malloc.h>

#include <utility>

#include <cstring>
#include <random>

#include "composite/layer.h"

namespace volren {
namespace {

// Heap memory comes filled with 0xa5 bytes, not zeros (glibc's perturb): a
// pixel the compositing reads before writing it shows in the image.
[[maybe_unused]] const int kHeapPerturbed = mallopt(M_PERTURB, 0xa5);

template <typename T>
std::vector<uint32_t> runs_of(const Layer<T>& l) {
  return std::vector<uint32_t>(l.runs(), l.runs() + 2 * l.run_pairs());
}
template <typename T>
std::vector<T> pixels_of(const Layer<T>& l) {
  return std::vector<T>(l.pixels(), l.pixels() + 4 * l.active_pixels());
}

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
  EXPECT_EQ(runs_of(l), (std::vector<uint32_t>{2, 3, 3, 0, /**/ 8, 0, /**/ 0, 1, 6, 1}));
  EXPECT_EQ(l.active_pixels(), 5);
  EXPECT_EQ(l.pixels()[3], 21);   // (2, 0)
  EXPECT_EQ(l.pixels()[19], 73);  // (7, 2)
  const Message m = l.message();
  EXPECT_EQ(m.size(), kLayerHeaderBytes + 10 * sizeof(uint32_t) + 5 * 4);
  const Layer<uint8_t> back(m);
  EXPECT_EQ(runs_of(back), runs_of(l));
  EXPECT_EQ(pixels_of(back), pixels_of(l));
}

// A layer is its message: sent without a copy, and read where it arrived.
TEST(Layer, IsItsMessageWithoutCopies) {
  Layer<uint8_t> l = crop(known_image(), {0, 0, 8, 3}, LayerFormat::dense);
  const uint8_t* pixels = reinterpret_cast<const uint8_t*>(l.pixels());
  Message m = std::move(l).take_message();
  EXPECT_EQ(m.data() + kLayerHeaderBytes, pixels);
  const uint8_t* arrived = m.data();
  const Layer<uint8_t> received(std::move(m));
  EXPECT_EQ(reinterpret_cast<const uint8_t*>(received.pixels()), arrived + kLayerHeaderBytes);
  EXPECT_EQ(pixels_of(received), pixels_of(crop(known_image(), {0, 0, 8, 3})));
}

TEST(Layer, AutomaticIsSparseUpToTheCrossoverOnly) {
  Image8 img(10, 10);
  EXPECT_EQ(crop(img, {0, 0, 10, 10}, LayerFormat::automatic).active_pixels(), 0);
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

// Pasting overwrites the layer's rectangle, its empty runs included, and
// nothing outside it; clipped to the view it pastes into.
TEST(Layer, PasteOverwritesItsRectangleOnly) {
  const Image8 img = known_image();
  Image8 out(8, 3);
  std::fill(out.rgba.begin(), out.rgba.end(), uint8_t(99));  // stale pixels
  paste(view_of(out), crop(img, {1, 0, 8, 3}, LayerFormat::sparse));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 4; ++c) EXPECT_EQ(out.pixel(x, y)[c], x == 0 ? 99 : img.pixel(x, y)[c]) << x << "," << y;
  Image8 band(8, 3);
  paste(clip(view_of(band), {0, 1, 8, 3}), crop(img, {0, 0, 8, 3}, LayerFormat::sparse));
  EXPECT_EQ(band.pixel(2, 0)[3], 0) << "row 0 is outside the view";
  EXPECT_EQ(band.pixel(7, 2)[3], img.pixel(7, 2)[3]);
}

TEST(Layer, ClearAroundClearsTheFrameBetweenTwoRectangles) {
  Image8 img(6, 5);
  std::fill(img.rgba.begin(), img.rgba.end(), uint8_t(7));
  clear_around(view_of(img), {1, 1, 6, 5}, {2, 2, 4, 3});
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) {
      const bool outer = x >= 1 && y >= 1, inner = x >= 2 && x < 4 && y == 2;
      EXPECT_EQ(img.pixel(x, y)[0], outer && !inner ? 0 : 7) << x << "," << y;
    }
}

// Two sources in one pass give the bits of a copy of the first and a blend
// of the second behind it.
TEST(Layer, APairBlendsLikeACopyAndABlend) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> u(0, 255);
  Image8 front(9, 4), back(9, 4);
  for (Image8* img : {&front, &back})
    for (size_t p = 0; p < img->rgba.size(); p += 4) {
      img->rgba[p + 3] = uint8_t(u(rng));
      for (int c = 0; c < 3; ++c) img->rgba[p + c] = uint8_t(u(rng) * img->rgba[p + 3] / 255);
    }
  const Blender b{&over_kernels(KernelIsa::scalar)};
  const ScreenRect r{1, 1, 8, 4};
  Image8 paired(9, 4), stepwise(9, 4);
  composite_pair(view_of(paired), clip(view_of(std::as_const(front)), r), clip(view_of(std::as_const(back)), r), b);
  paste(view_of(stepwise), clip(view_of(std::as_const(front)), r));
  composite_behind(view_of(stepwise), clip(view_of(std::as_const(back)), r), b);
  EXPECT_EQ(paired.rgba, stepwise.rgba);
  EXPECT_NE(paired.pixel(3, 2)[3], front.pixel(3, 2)[3]) << "the back must show through somewhere";
}

// A byte of a pixel other than alpha keeps it active: nothing is lost, past
// the first 16 pixels too (empty runs are found a chunk of 16 at a time),
// in sparse runs and in a dense layer's blend.
TEST(Layer, OnlyAllZeroPixelsAreEmpty) {
  Image img(64, 1);
  img.pixel(1, 0)[0] = -0.0f;    // a sign bit
  img.pixel(20, 0)[2] = 1e-40f;  // a denormal colour, alpha 0
  img.pixel(30, 0)[1] = 0.25f;   // a colour with alpha 0 (emission)
  EXPECT_EQ(runs_of(crop(img, {0, 0, 64, 1}, LayerFormat::sparse)), (std::vector<uint32_t>{1, 1, 18, 1, 9, 1, 33, 0}));
  Image8 img8(64, 1);
  img8.pixel(45, 0)[0] = 1;  // a red byte, alpha 0
  EXPECT_EQ(runs_of(crop(img8, {0, 0, 64, 1}, LayerFormat::sparse)), (std::vector<uint32_t>{45, 1, 18, 0}));

  const Blender b{&over_kernels(best_kernel_isa()), 1};
  Image acc(64, 1);
  composite_behind(acc, crop(img, {0, 0, 64, 1}, LayerFormat::dense), b);
  EXPECT_EQ(acc.pixel(30, 0)[1], 0.25f);
  Image8 acc8(64, 1);
  composite_behind(acc8, crop(img8, {0, 0, 64, 1}, LayerFormat::dense), b);
  EXPECT_EQ(acc8.pixel(45, 0)[0], 1);
}

Message with_runs(std::vector<int32_t> header, std::vector<uint32_t> runs, size_t data_bytes) {
  Message m(header.size() * 4 + runs.size() * 4 + data_bytes);
  std::memcpy(m.data(), header.data(), header.size() * 4);
  if (!runs.empty()) std::memcpy(m.data() + header.size() * 4, runs.data(), runs.size() * 4);
  return m;
}

TEST(Layer, MalformedMessagesThrow) {
  EXPECT_THROW(Layer<uint8_t>(Message(10)), std::runtime_error);                          // short
  EXPECT_THROW(Layer<uint8_t>(with_runs({0, 0, 2, 1, 0}, {}, 4)), std::runtime_error);    // a pixel short
  EXPECT_THROW(Layer<uint8_t>(with_runs({0, 0, 2, 1, -1}, {}, 8)), std::runtime_error);   // negative run count
  EXPECT_THROW(Layer<uint8_t>(with_runs({0, 0, 2, 1, 1}, {1, 0}, 0)), std::runtime_error); // row short
  EXPECT_THROW(Layer<uint8_t>(with_runs({0, 0, 2, 1, 1}, {1, 2}, 8)), std::runtime_error); // row long
  EXPECT_THROW(Layer<uint8_t>(with_runs({0, 0, 2, 1, 1}, {0, 2}, 4)), std::runtime_error); // data short
  EXPECT_THROW(Layer<uint8_t>(with_runs({0, 0, 2, 1, 2}, {0, 0}, 0)), std::runtime_error); // runs missing
  EXPECT_THROW(Layer<uint8_t>(with_runs({0, 0, 0, 0, 1}, {0, 0}, 0)), std::runtime_error); // runs of nothing
  EXPECT_THROW(Layer<uint8_t>(with_runs({0, 0, 2, 1, 1 << 30}, {}, 0)), std::runtime_error);
  EXPECT_NO_THROW(Layer<uint8_t>(with_runs({0, 0, 2, 1, 2}, {0, 0, 1, 1}, 4)));  // an empty pair is allowed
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
