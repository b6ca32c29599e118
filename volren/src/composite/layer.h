// layer.h - premultiplied pixels of one screen rectangle, and their messages.
//
// T is the channel type: float, or uint8_t for the seed thesis's 8-bit
// compositing, which sends a quarter of the bytes.
//
// A layer is dense (every pixel of its rectangle) or sparse (IceT's
// run-length encoded images): per row, pairs of (empty, active) pixel
// counts, and only the active pixels. A pixel is empty when all its bytes
// are zero, which blends as nothing, so skipping it changes no bit.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "composite/over_kernels.h"
#include "composite/transport.h"
#include "core/image.h"

namespace volren {

// How layers travel (--composite-sparse): every pixel, runs, or runs while
// the active share is at most sparse_crossover<T>.
enum class LayerFormat { dense, sparse, automatic };

LayerFormat parse_layer_format(const std::string& s);  // auto|on|off; throws InputError
const char* layer_format_name(LayerFormat f);

// The active share above which dense layers composite faster than sparse
// ones: bench-composite's crossover sweep (1024^2, every strategy). Since
// dense parts travel without a copy (sent from where they are, received
// where they go), sparse layers win only on the bytes they do not send:
// float crossed between 0.1 and 0.2 at N = 2 and 0.3 and 0.5 at N = 4; 8-bit
// pixels, a quarter of the bytes, were no faster sparse down to 0.02 at
// N = 2 (within noise at N = 4), so auto sends them sparse only when nearly
// empty.
template <typename T>
constexpr double sparse_crossover = sizeof(T) == 1 ? 0.05 : 0.2;

// Every message starts with the rectangle and the number of run pairs
// (0: dense), int32 each; then the runs (uint32 pairs), then the pixels.
constexpr size_t kLayerHeaderBytes = 5 * sizeof(int32_t);

// A layer is its message: crop writes the pixels once, straight into the
// bytes that travel, and a received message is read where it arrived.
template <typename T>
class Layer {
 public:
  Layer();  // empty: nothing to draw
  // A received message as a layer, not copied. Throws std::runtime_error on
  // a malformed one (sizes, and runs that do not add up to each row).
  explicit Layer(Message m);

  const ScreenRect& rect() const { return rect_; }
  bool sparse() const { return pairs_ > 0; }
  // Per row, (empty, active) pairs that add up to the row's width.
  size_t run_pairs() const { return pairs_; }
  const uint32_t* runs() const { return reinterpret_cast<const uint32_t*>(m_.data() + kLayerHeaderBytes); }
  // Dense: rect's pixels, rows bottom up; sparse: the active pixels, in order.
  const T* pixels() const { return reinterpret_cast<const T*>(m_.data() + pixels_offset()); }
  long long active_pixels() const { return static_cast<long long>((m_.size() - pixels_offset()) / (4 * sizeof(T))); }
  const Message& message() const { return m_; }
  Message take_message() && { return std::move(m_); }

  // An uninitialised layer of this shape, for crop to fill.
  Layer(const ScreenRect& rect, size_t pairs, long long active);
  uint32_t* mutable_runs() { return reinterpret_cast<uint32_t*>(m_.data() + kLayerHeaderBytes); }
  T* mutable_pixels() { return reinterpret_cast<T*>(m_.data() + pixels_offset()); }

 private:
  size_t pixels_offset() const { return kLayerHeaderBytes + pairs_ * 2 * sizeof(uint32_t); }
  Message m_;
  ScreenRect rect_;
  size_t pairs_ = 0;
};

// Pixels of a screen rectangle in memory, rows `stride` pixels apart: a
// whole image, a band of one, or a dense layer. Strategies blend into and
// send from these in place.
template <typename T>
struct PixelView {
  T* data = nullptr;  // the pixel at (rect.x0, rect.y0)
  size_t stride = 0;  // pixels from one row to the next
  ScreenRect rect;
  T* pixel(int x, int y) const { return data + ((size_t(y - rect.y0)) * stride + size_t(x - rect.x0)) * 4; }
  operator PixelView<const T>() const { return {data, stride, rect}; }
};
template <typename T>
PixelView<T> view_of(ImageOf<T>& img) { return {img.rgba.data(), size_t(img.width), {0, 0, img.width, img.height}}; }
template <typename T>
PixelView<const T> view_of(const ImageOf<T>& img) {
  return {img.rgba.data(), size_t(img.width), {0, 0, img.width, img.height}};
}
// The header of a dense layer of `rect`, whose pixels travel apart
// (Transport::send_rows), and whether a header is that of one.
Message dense_layer_header(const ScreenRect& rect);
bool is_dense_header(const Message& header, const ScreenRect& rect);

// The part of v inside r.
template <typename T>
PixelView<T> clip(const PixelView<T>& v, const ScreenRect& r) {
  const ScreenRect c = intersect(v.rect, r);
  return {c.empty() ? v.data : v.pixel(c.x0, c.y0), v.stride, c};
}
// A dense layer's pixels.
template <typename T>
PixelView<const T> view_of(const Layer<T>& dense) {
  return {dense.pixels(), size_t(dense.rect().x1 - dense.rect().x0), dense.rect()};
}

// How the part of `src` inside `r` travels in `format`: dense or sparse.
template <typename T>
LayerFormat resolve_format(PixelView<const T> src, const ScreenRect& r, LayerFormat format);
// The part of `src` inside `r` (an empty rect gives an empty layer).
template <typename T>
Layer<T> crop(PixelView<const T> src, const ScreenRect& r, LayerFormat format = LayerFormat::dense);
template <typename T>
Layer<T> crop(const ImageOf<T>& img, const ScreenRect& r, LayerFormat format = LayerFormat::dense) {
  return crop(view_of(img), r, format);
}
// Per row of a canvas, the columns [x0, x1) that may hold active pixels:
// every pixel of the row outside them is empty (or is cleared before it is
// drawn on). A source's active pixel that lands outside them is the
// result as it is, copied rather than blended: empty runs are skipped on
// the canvas's side too, not only on the source's.
struct ColumnSpan {
  int x0 = 0, x1 = 0;
  bool empty() const { return x0 >= x1; }
};
// The smallest span holding both (an empty one holds nothing).
inline ColumnSpan united(const ColumnSpan& a, const ColumnSpan& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::max(a.x1, b.x1)};
}
class ActiveColumns {
 public:
  explicit ActiveColumns(const ScreenRect& canvas)
      : y0_(canvas.y0), rows_(static_cast<size_t>(std::max(0, canvas.y1 - canvas.y0))) {}
  ColumnSpan& row(int y) { return rows_[static_cast<size_t>(y - y0_)]; }
  // Row y may now hold active pixels in [x0, x1) too.
  void add(int y, int x0, int x1) {
    if (x0 >= x1) return;
    ColumnSpan& s = row(y);
    s = united(s, {x0, x1});
  }

 private:
  int y0_;
  std::vector<ColumnSpan> rows_;
};

// The kernels to blend with, and how many threads share the rows (the
// seed thesis blended on both CPUs of its dual-processor nodes).
struct Blender {
  const OverKernels* kernels;
  int threads = 1;
};

// Blending a layer, or dense pixels, into dst (clipped to dst's rect).
// Behind: dst's pixels inside the source's rect become dst over source (dst
// is in front). In front: they become source over dst. Only the source's
// active pixels are read: a sparse layer's active runs, a dense row from
// its first active pixel to its last. With `active` (dst's active columns,
// updated), those outside dst's active columns are copied, not blended.
template <typename T>
void composite_behind(PixelView<T> dst, const Layer<T>& back, const Blender& b, ActiveColumns* active = nullptr);
template <typename T>
void composite_behind(PixelView<T> dst, PixelView<const T> back, const Blender& b, ActiveColumns* active = nullptr);
template <typename T>
void composite_in_front(PixelView<T> dst, const Layer<T>& front, const Blender& b, ActiveColumns* active = nullptr);
template <typename T>
void composite_in_front(PixelView<T> dst, PixelView<const T> front, const Blender& b,
                        ActiveColumns* active = nullptr);
template <typename T>
void composite_behind(ImageOf<T>& dst, const Layer<T>& back, const Blender& b) {
  composite_behind(view_of(dst), back, b);
}
template <typename T>
void composite_in_front(ImageOf<T>& dst, const Layer<T>& front, const Blender& b) {
  composite_in_front(view_of(dst), front, b);
}
// dst's pixels inside front's rect (which must be back's) become front over
// back: two sources blended in one pass, without reading dst.
template <typename T>
void composite_pair(PixelView<T> dst, PixelView<const T> front, PixelView<const T> back, const Blender& b,
                    ActiveColumns* active = nullptr);
// dst's pixels inside the source's rect (clipped to dst's) become the
// source's (a sparse layer's empty runs: transparent).
template <typename T>
void paste(PixelView<T> dst, const Layer<T>& l, ActiveColumns* active = nullptr);
template <typename T>
void paste(PixelView<T> dst, PixelView<const T> src, ActiveColumns* active = nullptr);
template <typename T>
void paste(ImageOf<T>& dst, const Layer<T>& l) { paste(view_of(dst), l); }
// Makes dst's pixels inside r transparent; the second, those inside `outer`
// but outside `inner` (clipped to `outer`).
template <typename T>
void clear(PixelView<T> dst, const ScreenRect& r);
template <typename T>
void clear_around(PixelView<T> dst, const ScreenRect& outer, const ScreenRect& inner);

}  // namespace volren
