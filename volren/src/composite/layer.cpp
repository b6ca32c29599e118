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

template <typename T>
Layer<T> crop_dense(const ImageOf<T>& img, const ScreenRect& rect) {
  Layer<T> l{rect, {}, {}};
  const int w = rect.x1 - rect.x0;
  l.rgba.resize(static_cast<size_t>(rect.pixels()) * 4);
  for (int y = rect.y0; y < rect.y1; ++y)
    std::memcpy(&l.rgba[size_t(y - rect.y0) * w * 4], img.pixel(rect.x0, y), size_t(w) * 4 * sizeof(T));
  return l;
}

template <typename T>
Layer<T> crop_sparse(const ImageOf<T>& img, const ScreenRect& rect) {
  Layer<T> l{rect, {}, {}};
  l.runs.reserve(static_cast<size_t>(rect.y1 - rect.y0) * 2);
  for (int y = rect.y0; y < rect.y1; ++y) {
    const T* row = img.pixel(rect.x0, y);
    const int w = rect.x1 - rect.x0;
    for (int x = 0; x < w;) {
      const int start = x;
      while (x < w && empty_pixel(row + size_t(x) * 4)) ++x;
      const int active_start = x;
      while (x < w && !empty_pixel(row + size_t(x) * 4)) ++x;
      l.runs.push_back(static_cast<uint32_t>(active_start - start));
      l.runs.push_back(static_cast<uint32_t>(x - active_start));
      l.rgba.insert(l.rgba.end(), row + size_t(active_start) * 4, row + size_t(x) * 4);
    }
  }
  return l;
}

// At most `share` of rect's pixels active, estimated from 32 rows spread
// over it: the choice changes the speed, never the bits, so an estimate
// that reads a few rows beats an exact count that reads them all.
template <typename T>
bool few_enough_active(const ImageOf<T>& img, const ScreenRect& rect, double share) {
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
  const uint32_t w = static_cast<uint32_t>(l.rect.x1 - l.rect.x0);
  size_t pair = 0, pixel = 0;
  for (int y = l.rect.y0; y < l.rect.y1; ++y) {
    rows.push_back({pair, pixel});
    for (uint32_t x = 0; x < w; ++pair) {
      x += l.runs[2 * pair] + l.runs[2 * pair + 1];
      pixel += l.runs[2 * pair + 1];
    }
  }
  rows.push_back({pair, pixel});
  return rows;
}

// The runs add up to each row's width exactly, and their active pixels to the data.
template <typename T>
bool runs_fit(const Layer<T>& l) {
  const uint64_t w = static_cast<uint64_t>(l.rect.x1 - l.rect.x0);
  size_t pair = 0;
  uint64_t active = 0;
  const size_t pairs = l.runs.size() / 2;
  for (int y = l.rect.y0; y < l.rect.y1; ++y) {
    uint64_t x = 0;
    while (x < w) {
      if (pair >= pairs) return false;
      x += uint64_t(l.runs[2 * pair]) + l.runs[2 * pair + 1];
      active += l.runs[2 * pair + 1];
      ++pair;
    }
    if (x != w) return false;
  }
  return pair == pairs && active * 4 == l.rgba.size();
}

}  // namespace

template <typename T>
long long Layer<T>::active_pixels() const {
  return static_cast<long long>(rgba.size() / 4);
}

template <typename T>
Layer<T> crop(const ImageOf<T>& img, const ScreenRect& r, LayerFormat format) {
  const ScreenRect rect = intersect(r, {0, 0, img.width, img.height});
  if (format == LayerFormat::dense || rect.empty()) return crop_dense(img, rect);
  if (format == LayerFormat::automatic && !few_enough_active(img, rect, sparse_crossover<T>))
    return crop_dense(img, rect);
  return crop_sparse(img, rect);
}

template <typename T>
Message encode(const Layer<T>& l) {
  const int32_t header[5] = {l.rect.x0, l.rect.y0, l.rect.x1, l.rect.y1, static_cast<int32_t>(l.runs.size() / 2)};
  const size_t run_bytes = l.runs.size() * sizeof(uint32_t);
  Message m(sizeof header + run_bytes + l.rgba.size() * sizeof(T));
  std::memcpy(m.data(), header, sizeof header);
  if (run_bytes) std::memcpy(m.data() + sizeof header, l.runs.data(), run_bytes);
  if (!l.rgba.empty()) std::memcpy(m.data() + sizeof header + run_bytes, l.rgba.data(), l.rgba.size() * sizeof(T));
  return m;
}

template <typename T>
Layer<T> decode(const Message& m) {
  int32_t header[5];
  if (m.size() < sizeof header) throw std::runtime_error("compositing: short message");
  std::memcpy(header, m.data(), sizeof header);
  Layer<T> l{{header[0], header[1], header[2], header[3]}, {}, {}};
  if (l.rect.empty()) l.rect = {};
  if (header[4] < 0 || (header[4] > 0 && l.rect.empty())) throw std::runtime_error("compositing: run count");
  const size_t run_bytes = size_t(header[4]) * 2 * sizeof(uint32_t);
  if (m.size() < sizeof header + run_bytes) throw std::runtime_error("compositing: message size");
  l.runs.resize(size_t(header[4]) * 2);
  if (run_bytes) std::memcpy(l.runs.data(), m.data() + sizeof header, run_bytes);
  const size_t data_bytes = m.size() - sizeof header - run_bytes;
  if (data_bytes % (4 * sizeof(T)) != 0) throw std::runtime_error("compositing: message size");
  l.rgba.resize(data_bytes / sizeof(T));
  if (data_bytes) std::memcpy(l.rgba.data(), m.data() + sizeof header + run_bytes, data_bytes);
  if (l.sparse() ? !runs_fit(l) : l.rgba.size() != size_t(l.rect.pixels()) * 4)
    throw std::runtime_error("compositing: message size");
  return l;
}

namespace {

void over_row(const OverKernels& k, const float* front, const float* back, float* out, size_t n) {
  k.rgba32f(front, back, out, n);
}
void over_row(const OverKernels& k, const uint8_t* front, const uint8_t* back, uint8_t* out, size_t n) {
  k.rgba8(front, back, out, n);
}

template <bool kLayerInFront, typename T>
void blend_run(const OverKernels& k, T* d, const T* s, size_t n) {
  if (kLayerInFront)
    over_row(k, s, d, d, n);
  else
    over_row(k, d, s, d, n);
}

// Rows [y0, y1) of the layer, clipped to r (which is inside l.rect).
template <bool kLayerInFront, typename T>
void composite_rows(ImageOf<T>& dst, const Layer<T>& l, const std::vector<RowStart>& rows, const ScreenRect& r,
                    const OverKernels& k, int y0, int y1) {
  const int w = l.rect.x1 - l.rect.x0;
  for (int y = y0; y < y1; ++y) {
    if (!l.sparse()) {
      const T* s = &l.rgba[(size_t(y - l.rect.y0) * w + (r.x0 - l.rect.x0)) * 4];
      blend_run<kLayerInFront>(k, dst.pixel(r.x0, y), s, size_t(r.x1 - r.x0));
      continue;
    }
    const RowStart& row = rows[size_t(y - l.rect.y0)];
    const T* s = l.rgba.data() + row.pixel * 4;
    int x = l.rect.x0;
    for (size_t pair = row.pair; pair < rows[size_t(y - l.rect.y0) + 1].pair; ++pair) {
      x += static_cast<int>(l.runs[2 * pair]);
      const int n = static_cast<int>(l.runs[2 * pair + 1]);
      const int from = std::max(x, r.x0), to = std::min(x + n, r.x1);
      if (from < to) blend_run<kLayerInFront>(k, dst.pixel(from, y), s + size_t(from - x) * 4, size_t(to - from));
      s += size_t(n) * 4;
      x += n;
    }
  }
}

template <bool kLayerInFront, typename T>
void composite(ImageOf<T>& dst, const Layer<T>& l, const Blender& b) {
  const ScreenRect r = intersect(l.rect, {0, 0, dst.width, dst.height});
  const int rows = r.y1 - r.y0;
  if (rows <= 0) return;
  const std::vector<RowStart> starts = l.sparse() ? row_starts(l) : std::vector<RowStart>{};
  // Threads only pay off for enough pixels; each takes a band of rows, so
  // the result does not depend on the thread count.
  const int threads = std::min(b.threads, static_cast<int>(l.active_pixels() / 16384) + 1);
  if (threads <= 1 || rows < threads)
    return composite_rows<kLayerInFront>(dst, l, starts, r, *b.kernels, r.y0, r.y1);
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i)
    pool.emplace_back(composite_rows<kLayerInFront, T>, std::ref(dst), std::cref(l), std::cref(starts), r,
                      std::cref(*b.kernels), r.y0 + rows * i / threads, r.y0 + rows * (i + 1) / threads);
  for (auto& t : pool) t.join();
}

}  // namespace

template <typename T>
void composite_behind(ImageOf<T>& dst, const Layer<T>& back, const Blender& b) {
  composite<false>(dst, back, b);
}
template <typename T>
void composite_in_front(ImageOf<T>& dst, const Layer<T>& front, const Blender& b) {
  composite<true>(dst, front, b);
}

template <typename T>
void paste(ImageOf<T>& dst, const Layer<T>& l) {
  const int w = l.rect.x1 - l.rect.x0;
  if (!l.sparse()) {
    for (int y = l.rect.y0; y < l.rect.y1; ++y)
      std::memcpy(dst.pixel(l.rect.x0, y), &l.rgba[size_t(y - l.rect.y0) * w * 4], size_t(w) * 4 * sizeof(T));
    return;
  }
  const T* s = l.rgba.data();
  size_t pair = 0;
  for (int y = l.rect.y0; y < l.rect.y1; ++y)
    for (int x = 0; x < w; ++pair) {
      x += static_cast<int>(l.runs[2 * pair]);
      const size_t n = l.runs[2 * pair + 1];
      // (an empty run may end the row, and a layer of empty runs has no pixels at all)
      if (n) std::memcpy(dst.pixel(l.rect.x0 + x, y), s, n * 4 * sizeof(T));
      s += n * 4;
      x += static_cast<int>(n);
    }
}

#define VOLREN_LAYER_FOR(T)                                                            \
  template struct Layer<T>;                                                            \
  template Layer<T> crop(const ImageOf<T>&, const ScreenRect&, LayerFormat);           \
  template Message encode(const Layer<T>&);                                            \
  template Layer<T> decode<T>(const Message&);                                         \
  template void composite_behind(ImageOf<T>&, const Layer<T>&, const Blender&);        \
  template void composite_in_front(ImageOf<T>&, const Layer<T>&, const Blender&);      \
  template void paste(ImageOf<T>&, const Layer<T>&);
VOLREN_LAYER_FOR(float)
VOLREN_LAYER_FOR(uint8_t)

}  // namespace volren
