#include "composite/layer.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <thread>

#include "core/error.h"

namespace volren {

LayerFormat parse_layer_format(const std::string& s) {
  if (s == "auto") return LayerFormat::automatic;
  if (s == "on") return LayerFormat::sparse;
  if (s == "off") return LayerFormat::dense;
  throw InputError("--composite-sparse", "expected auto, on or off, not '" + s + "'");
}

const char* layer_format_name(LayerFormat f) {
  return f == LayerFormat::automatic ? "auto" : f == LayerFormat::sparse ? "on" : "off";
}

namespace {

// All bytes zero: a pixel that blends as nothing, in front or behind.
inline bool empty_pixel(const float* p) {
  uint64_t w[2];
  std::memcpy(w, p, sizeof w);
  return (w[0] | w[1]) == 0;
}
inline bool empty_pixel(const uint8_t* p) {
  uint32_t w;
  std::memcpy(&w, p, sizeof w);
  return w == 0;
}

// Runs of empty pixels are found a chunk at a time: OR-ing a chunk's bytes
// vectorizes, where a test per pixel reads a mostly empty 1024-pixel row at
// a quarter of the memory's speed (a 10% disc's rgba8 layer composited
// slower than a full one).
constexpr int kEmptyChunk = 16;

template <typename T>
bool chunk_empty(const T* p) {
  constexpr size_t kWords = kEmptyChunk * 4 * sizeof(T) / sizeof(uint64_t);
  uint64_t any = 0;
  for (size_t i = 0; i < kWords; ++i) {
    uint64_t w;
    std::memcpy(&w, reinterpret_cast<const unsigned char*>(p) + i * sizeof w, sizeof w);
    any |= w;
  }
  return any == 0;
}

// The first of the n pixels from p that is active; n if none is.
template <typename T>
int first_active(const T* p, int n) {
  int i = 0;
  while (i + kEmptyChunk <= n && chunk_empty(p + size_t(i) * 4)) i += kEmptyChunk;
  while (i < n && empty_pixel(p + size_t(i) * 4)) ++i;
  return i;
}

// One past the last of the n pixels from p that is active; 0 if none is.
template <typename T>
int end_of_active(const T* p, int n) {
  int e = n;
  while (e >= kEmptyChunk && chunk_empty(p + size_t(e - kEmptyChunk) * 4)) e -= kEmptyChunk;
  while (e > 0 && empty_pixel(p + size_t(e - 1) * 4)) --e;
  return e;
}

template <typename T>
Layer<T> crop_dense(PixelView<const T> img, const ScreenRect& rect) {
  Layer<T> l(rect, 0, rect.pixels());
  const int w = rect.x1 - rect.x0;
  T* out = l.mutable_pixels();
  for (int y = rect.y0; y < rect.y1; ++y)
    std::memcpy(out + size_t(y - rect.y0) * w * 4, img.pixel(rect.x0, y), size_t(w) * 4 * sizeof(T));
  return l;
}

// Two passes: the runs first, so that the message is allocated once at its
// size, then the active pixels straight into it.
template <typename T>
Layer<T> crop_sparse(PixelView<const T> img, const ScreenRect& rect) {
  std::vector<uint32_t> runs;
  runs.reserve(static_cast<size_t>(rect.y1 - rect.y0) * 2);
  long long active = 0;
  const int w = rect.x1 - rect.x0;
  for (int y = rect.y0; y < rect.y1; ++y) {
    const T* row = img.pixel(rect.x0, y);
    for (int x = 0; x < w;) {
      const int start = x;
      x += first_active(row + size_t(x) * 4, w - x);
      const int active_start = x;
      while (x < w && !empty_pixel(row + size_t(x) * 4)) ++x;
      runs.push_back(static_cast<uint32_t>(active_start - start));
      runs.push_back(static_cast<uint32_t>(x - active_start));
      active += x - active_start;
    }
  }
  Layer<T> l(rect, runs.size() / 2, active);
  std::memcpy(l.mutable_runs(), runs.data(), runs.size() * sizeof(uint32_t));
  T* out = l.mutable_pixels();
  size_t pair = 0;
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = 0; x < w; ++pair) {
      x += static_cast<int>(runs[2 * pair]);
      const size_t n = runs[2 * pair + 1];
      if (n) std::memcpy(out, img.pixel(rect.x0 + x, y), n * 4 * sizeof(T));
      out += n * 4;
      x += static_cast<int>(n);
    }
  return l;
}

// At most `share` of rect's pixels active, estimated from 32 rows spread
// over it: the choice changes the speed, never the bits, so an estimate
// that reads a few rows beats an exact count that reads them all.
template <typename T>
bool few_enough_active(PixelView<const T> img, const ScreenRect& rect, double share) {
  const int rows = rect.y1 - rect.y0, sampled = std::min(rows, 32);
  long long active = 0;
  for (int i = 0; i < sampled; ++i) {
    const T* p = img.pixel(rect.x0, rect.y0 + static_cast<int>(int64_t(rows) * i / sampled));
    for (int x = rect.x0; x < rect.x1; ++x, p += 4) active += !empty_pixel(p);
  }
  return active <= share * sampled * (rect.x1 - rect.x0);
}

// Where each row of a sparse layer starts: its first run pair and pixel.
struct RowStart {
  size_t pair, pixel;
};

template <typename T>
std::vector<RowStart> row_starts(const Layer<T>& l) {
  std::vector<RowStart> rows;
  const uint32_t w = static_cast<uint32_t>(l.rect().x1 - l.rect().x0);
  const uint32_t* runs = l.runs();
  size_t pair = 0, pixel = 0;
  for (int y = l.rect().y0; y < l.rect().y1; ++y) {
    rows.push_back({pair, pixel});
    for (uint32_t x = 0; x < w; ++pair) {
      x += runs[2 * pair] + runs[2 * pair + 1];
      pixel += runs[2 * pair + 1];
    }
  }
  rows.push_back({pair, pixel});
  return rows;
}

// The runs add up to each row's width exactly, and their active pixels to
// the pixels the message holds.
bool runs_fit(const ScreenRect& rect, const uint32_t* runs, size_t pairs, uint64_t pixels) {
  const uint64_t w = static_cast<uint64_t>(rect.x1 - rect.x0);
  size_t pair = 0;
  uint64_t active = 0;
  for (int y = rect.y0; y < rect.y1; ++y) {
    uint64_t x = 0;
    while (x < w) {
      if (pair >= pairs) return false;
      x += uint64_t(runs[2 * pair]) + runs[2 * pair + 1];
      active += runs[2 * pair + 1];
      ++pair;
    }
    if (x != w) return false;
  }
  return pair == pairs && active == pixels;
}

}  // namespace

template <typename T>
Layer<T>::Layer() : Layer(ScreenRect{}, 0, 0) {}

Message dense_layer_header(const ScreenRect& rect) {
  const int32_t h[5] = {rect.x0, rect.y0, rect.x1, rect.y1, 0};
  Message m(sizeof h);
  std::memcpy(m.data(), h, sizeof h);
  return m;
}

bool is_dense_header(const Message& header, const ScreenRect& rect) {
  int32_t h[5];
  if (header.size() < sizeof h) return false;
  std::memcpy(h, header.data(), sizeof h);
  return h[0] == rect.x0 && h[1] == rect.y0 && h[2] == rect.x1 && h[3] == rect.y1 && h[4] == 0;
}

template <typename T>
Layer<T>::Layer(const ScreenRect& rect, size_t pairs, long long active)
    : m_(kLayerHeaderBytes + pairs * 2 * sizeof(uint32_t) + size_t(active) * 4 * sizeof(T)), rect_(rect),
      pairs_(pairs) {
  const int32_t header[5] = {rect.x0, rect.y0, rect.x1, rect.y1, static_cast<int32_t>(pairs)};
  std::memcpy(m_.data(), header, sizeof header);
}

template <typename T>
Layer<T>::Layer(Message m) : m_(std::move(m)) {
  int32_t header[5];
  if (m_.size() < sizeof header) throw std::runtime_error("compositing: short message");
  std::memcpy(header, m_.data(), sizeof header);
  rect_ = {header[0], header[1], header[2], header[3]};
  if (rect_.empty()) rect_ = {};
  if (header[4] < 0 || (header[4] > 0 && rect_.empty())) throw std::runtime_error("compositing: run count");
  pairs_ = static_cast<size_t>(header[4]);
  if (m_.size() < pixels_offset()) throw std::runtime_error("compositing: message size");
  const size_t data_bytes = m_.size() - pixels_offset();
  if (data_bytes % (4 * sizeof(T)) != 0) throw std::runtime_error("compositing: message size");
  const uint64_t pixels = data_bytes / (4 * sizeof(T));
  if (sparse() ? !runs_fit(rect_, runs(), pairs_, pixels) : pixels != uint64_t(rect_.pixels()))
    throw std::runtime_error("compositing: message size");
}

template <typename T>
LayerFormat resolve_format(PixelView<const T> img, const ScreenRect& r, LayerFormat format) {
  const ScreenRect rect = intersect(r, img.rect);
  if (format == LayerFormat::dense || rect.empty()) return LayerFormat::dense;
  if (format == LayerFormat::automatic && !few_enough_active(img, rect, sparse_crossover<T>))
    return LayerFormat::dense;
  return LayerFormat::sparse;
}

template <typename T>
Layer<T> crop(PixelView<const T> img, const ScreenRect& r, LayerFormat format) {
  const ScreenRect rect = intersect(r, img.rect);
  return resolve_format(img, rect, format) == LayerFormat::dense ? crop_dense(img, rect) : crop_sparse(img, rect);
}

namespace {

template <bool kSourceInFront, typename T>
void blend_run(const OverKernels& k, T* d, const T* s, size_t n) {
  if (kSourceInFront)
    over_row(k, s, d, d, n);
  else
    over_row(k, d, s, d, n);
}

template <typename T>
void copy_run(T* d, const T* s, int n) {
  if (n > 0) std::memcpy(d, s, size_t(n) * 4 * sizeof(T));
}

// The source's active pixels [x0, x1) of row y (s: the one at x0) into dst:
// blended where dst's row may be active, copied where it is empty.
template <bool kSourceInFront, typename T>
void blend_span(const OverKernels& k, PixelView<T> dst, ActiveColumns* active, int y, int x0, int x1, const T* s) {
  if (x0 >= x1) return;
  if (!active) return blend_run<kSourceInFront>(k, dst.pixel(x0, y), s, size_t(x1 - x0));
  const ColumnSpan d = active->row(y);
  const int b0 = std::clamp(d.x0, x0, x1), b1 = std::clamp(d.x1, b0, x1);
  copy_run(dst.pixel(x0, y), s, b0 - x0);
  if (b0 < b1) blend_run<kSourceInFront>(k, dst.pixel(b0, y), s + size_t(b0 - x0) * 4, size_t(b1 - b0));
  copy_run(dst.pixel(b1, y), s + size_t(b1 - x0) * 4, x1 - b1);
  active->add(y, x0, x1);
}

// Row y of src from its first active pixel to its last, inside [x0, x1).
template <typename T>
ColumnSpan active_span(PixelView<const T> src, int y, int x0, int x1) {
  if (x0 >= x1) return {x0, x0};
  const int a = x0 + first_active(src.pixel(x0, y), x1 - x0);
  return {a, a + end_of_active(src.pixel(a, y), x1 - a)};
}

// Rows [y0, y1) of r, shared among b.threads threads when there are enough
// pixels to pay for them; each takes a band of rows, so the result does not
// depend on the thread count.
template <typename F>
void for_rows(const ScreenRect& r, long long pixels, const Blender& b, F rows) {
  const int height = r.y1 - r.y0;
  if (height <= 0) return;
  const int threads = std::min(b.threads, static_cast<int>(pixels / 16384) + 1);
  if (threads <= 1 || height < threads) return rows(r.y0, r.y1);
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i)
    pool.emplace_back(rows, r.y0 + height * i / threads, r.y0 + height * (i + 1) / threads);
  for (auto& t : pool) t.join();
}

template <bool kSourceInFront, typename T>
void composite_dense(PixelView<T> dst, PixelView<const T> src, const Blender& b, ActiveColumns* active) {
  const ScreenRect r = intersect(src.rect, dst.rect);
  for_rows(r, r.pixels(), b, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const ColumnSpan a = active_span(src, y, r.x0, r.x1);
      blend_span<kSourceInFront>(*b.kernels, dst, active, y, a.x0, a.x1, src.pixel(a.x0, y));
    }
  });
}

}  // namespace

template <typename T>
void composite_pair(PixelView<T> dst, PixelView<const T> front, PixelView<const T> back, const Blender& b,
                    ActiveColumns* active) {
  const ScreenRect r = intersect(front.rect, dst.rect);
  for_rows(r, r.pixels(), b, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      // The whole row, empty pixels too: the kernel streams at the memory's
      // speed, where finding both sources' spans first made a 10% disc's
      // pair 2.5 times slower than a full one.
      over_row(*b.kernels, front.pixel(r.x0, y), back.pixel(r.x0, y), dst.pixel(r.x0, y), size_t(r.x1 - r.x0));
      if (active) active->add(y, r.x0, r.x1);
    }
  });
}

namespace {

// Walks the runs of l inside r (clipped to it), rows [y0, y1) of r only:
// on_empty(y, x0, x1) for each empty run, on_active(y, x0, x1, pixels) for
// each active one.
template <typename T, typename Empty, typename Active>
void for_runs(const Layer<T>& l, const std::vector<RowStart>& rows, const ScreenRect& r, int y0, int y1,
              Empty on_empty, Active on_active) {
  const ScreenRect& lr = l.rect();
  const uint32_t* runs = l.runs();
  for (int y = y0; y < y1; ++y) {
    const RowStart& row = rows[size_t(y - lr.y0)];
    const T* s = l.pixels() + row.pixel * 4;
    int x = lr.x0;
    for (size_t pair = row.pair; pair < rows[size_t(y - lr.y0) + 1].pair; ++pair) {
      const int empty = static_cast<int>(runs[2 * pair]), n = static_cast<int>(runs[2 * pair + 1]);
      const int e0 = std::max(x, r.x0), e1 = std::min(x + empty, r.x1);
      if (e0 < e1) on_empty(y, e0, e1);
      x += empty;
      // (an empty run may end the row, and a layer of empty runs has no pixels at all)
      const int from = std::max(x, r.x0), to = std::min(x + n, r.x1);
      if (from < to) on_active(y, from, to, s + size_t(from - x) * 4);
      s += size_t(n) * 4;
      x += n;
    }
  }
}

template <typename T, typename F>
void for_active_runs(const Layer<T>& l, const std::vector<RowStart>& rows, const ScreenRect& r, int y0, int y1, F f) {
  for_runs(l, rows, r, y0, y1, [](int, int, int) {}, f);
}

// Blends only the active runs: empty pixels blend as nothing.
template <bool kSourceInFront, typename T>
void composite_sparse(PixelView<T> dst, const Layer<T>& l, const Blender& b, ActiveColumns* active) {
  const ScreenRect r = intersect(l.rect(), dst.rect);
  if (r.empty()) return;
  const std::vector<RowStart> rows = row_starts(l);
  for_rows(r, l.active_pixels(), b, [&](int y0, int y1) {
    for_active_runs(l, rows, r, y0, y1, [&](int y, int from, int to, const T* s) {
      blend_span<kSourceInFront>(*b.kernels, dst, active, y, from, to, s);
    });
  });
}

template <bool kSourceInFront, typename T>
void composite_layer(PixelView<T> dst, const Layer<T>& l, const Blender& b, ActiveColumns* active) {
  if (l.sparse())
    composite_sparse<kSourceInFront>(dst, l, b, active);
  else if (!l.rect().empty())
    composite_dense<kSourceInFront>(dst, view_of(l), b, active);
}

}  // namespace

template <typename T>
void composite_behind(PixelView<T> dst, const Layer<T>& back, const Blender& b, ActiveColumns* active) {
  composite_layer<false>(dst, back, b, active);
}
template <typename T>
void composite_behind(PixelView<T> dst, PixelView<const T> back, const Blender& b, ActiveColumns* active) {
  composite_dense<false>(dst, back, b, active);
}
template <typename T>
void composite_in_front(PixelView<T> dst, const Layer<T>& front, const Blender& b, ActiveColumns* active) {
  composite_layer<true>(dst, front, b, active);
}
template <typename T>
void composite_in_front(PixelView<T> dst, PixelView<const T> front, const Blender& b, ActiveColumns* active) {
  composite_dense<true>(dst, front, b, active);
}

template <typename T>
void paste(PixelView<T> dst, PixelView<const T> src, ActiveColumns* active) {
  const ScreenRect r = intersect(src.rect, dst.rect);
  for (int y = r.y0; y < r.y1; ++y) {
    std::memcpy(dst.pixel(r.x0, y), src.pixel(r.x0, y), size_t(r.x1 - r.x0) * 4 * sizeof(T));
    if (active) {
      const ColumnSpan a = active_span(src, y, r.x0, r.x1);
      active->add(y, a.x0, a.x1);
    }
  }
}

template <typename T>
void paste(PixelView<T> dst, const Layer<T>& l, ActiveColumns* active) {
  if (!l.sparse()) {
    if (!l.rect().empty()) paste(dst, view_of(l), active);
    return;
  }
  const ScreenRect r = intersect(l.rect(), dst.rect);
  if (r.empty()) return;
  for_runs(
      l, row_starts(l), r, r.y0, r.y1,
      [&](int y, int x0, int x1) { std::memset(dst.pixel(x0, y), 0, size_t(x1 - x0) * 4 * sizeof(T)); },
      [&](int y, int from, int to, const T* s) {
        copy_run(dst.pixel(from, y), s, to - from);
        if (active) active->add(y, from, to);
      });
}

template <typename T>
void clear(PixelView<T> dst, const ScreenRect& r) {
  const ScreenRect c = intersect(r, dst.rect);
  for (int y = c.y0; y < c.y1; ++y) std::memset(dst.pixel(c.x0, y), 0, size_t(c.x1 - c.x0) * 4 * sizeof(T));
}

template <typename T>
void clear_around(PixelView<T> dst, const ScreenRect& outer, const ScreenRect& inner_rect) {
  const ScreenRect inner = intersect(inner_rect, outer);
  if (inner.empty()) return clear(dst, outer);
  clear(dst, {outer.x0, outer.y0, outer.x1, inner.y0});  // below
  clear(dst, {outer.x0, inner.y1, outer.x1, outer.y1});  // above
  clear(dst, {outer.x0, inner.y0, inner.x0, inner.y1});  // left
  clear(dst, {inner.x1, inner.y0, outer.x1, inner.y1});  // right
}

#define VOLREN_LAYER_FOR(T)                                                                               \
  template class Layer<T>;                                                                                \
  template Layer<T> crop(PixelView<const T>, const ScreenRect&, LayerFormat);                             \
  template void composite_behind(PixelView<T>, const Layer<T>&, const Blender&, ActiveColumns*);          \
  template void composite_behind(PixelView<T>, PixelView<const T>, const Blender&, ActiveColumns*);       \
  template void composite_in_front(PixelView<T>, const Layer<T>&, const Blender&, ActiveColumns*);        \
  template void composite_in_front(PixelView<T>, PixelView<const T>, const Blender&, ActiveColumns*);     \
  template void composite_pair(PixelView<T>, PixelView<const T>, PixelView<const T>, const Blender&,      \
                               ActiveColumns*);                                                           \
  template void paste(PixelView<T>, const Layer<T>&, ActiveColumns*);                                     \
  template void paste(PixelView<T>, PixelView<const T>, ActiveColumns*);                                  \
  template void clear(PixelView<T>, const ScreenRect&);                                                   \
  template void clear_around(PixelView<T>, const ScreenRect&, const ScreenRect&);                         \
  template LayerFormat resolve_format(PixelView<const T>, const ScreenRect&, LayerFormat);
VOLREN_LAYER_FOR(float)
VOLREN_LAYER_FOR(uint8_t)

}  // namespace volren
