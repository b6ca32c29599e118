#include "composite/layer.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <thread>
#include <stdexcept>

namespace volren {

template <typename T>
Layer<T> crop(const ImageOf<T>& img, const ScreenRect& r) {
  Layer<T> l{intersect(r, {0, 0, img.width, img.height}), {}};
  const int w = l.rect.x1 - l.rect.x0;
  l.rgba.resize(static_cast<size_t>(l.rect.pixels()) * 4);
  for (int y = l.rect.y0; y < l.rect.y1; ++y)
    std::memcpy(&l.rgba[size_t(y - l.rect.y0) * w * 4], img.pixel(l.rect.x0, y), size_t(w) * 4 * sizeof(T));
  return l;
}

template <typename T>
Message encode(const Layer<T>& l) {
  const int32_t header[4] = {l.rect.x0, l.rect.y0, l.rect.x1, l.rect.y1};
  Message m(sizeof header + l.rgba.size() * sizeof(T));
  std::memcpy(m.data(), header, sizeof header);
  if (!l.rgba.empty()) std::memcpy(m.data() + sizeof header, l.rgba.data(), l.rgba.size() * sizeof(T));
  return m;
}

template <typename T>
Layer<T> decode(const Message& m) {
  int32_t header[4];
  if (m.size() < sizeof header) throw std::runtime_error("compositing: short message");
  std::memcpy(header, m.data(), sizeof header);
  Layer<T> l{{header[0], header[1], header[2], header[3]}, {}};
  if (l.rect.empty()) l.rect = {};
  const size_t channels = static_cast<size_t>(l.rect.pixels()) * 4;
  if (m.size() != sizeof header + channels * sizeof(T)) throw std::runtime_error("compositing: message size");
  l.rgba.resize(channels);
  if (channels) std::memcpy(l.rgba.data(), m.data() + sizeof header, channels * sizeof(T));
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
void composite_rows(ImageOf<T>& dst, const Layer<T>& l, const ScreenRect& r, const OverKernels& k, int y0, int y1) {
  const int w = l.rect.x1 - l.rect.x0, n = r.x1 - r.x0;
  for (int y = y0; y < y1; ++y) {
    T* d = dst.pixel(r.x0, y);
    const T* s = &l.rgba[(size_t(y - l.rect.y0) * w + (r.x0 - l.rect.x0)) * 4];
    if (kLayerInFront)
      over_row(k, s, d, d, size_t(n));
    else
      over_row(k, d, s, d, size_t(n));
  }
}

template <bool kLayerInFront, typename T>
void composite(ImageOf<T>& dst, const Layer<T>& l, const Blender& b) {
  const ScreenRect r = intersect(l.rect, {0, 0, dst.width, dst.height});
  const int rows = r.y1 - r.y0;
  // Threads only pay off for enough pixels; each takes a band of rows, so
  // the result does not depend on the thread count.
  const int threads = std::min(b.threads, static_cast<int>(r.pixels() / 16384) + 1);
  if (threads <= 1 || rows < threads) return composite_rows<kLayerInFront>(dst, l, r, *b.kernels, r.y0, r.y1);
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i)
    pool.emplace_back(composite_rows<kLayerInFront, T>, std::ref(dst), std::cref(l), r, std::cref(*b.kernels),
                      r.y0 + rows * i / threads, r.y0 + rows * (i + 1) / threads);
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
  for (int y = l.rect.y0; y < l.rect.y1; ++y)
    std::memcpy(dst.pixel(l.rect.x0, y), &l.rgba[size_t(y - l.rect.y0) * w * 4], size_t(w) * 4 * sizeof(T));
}

#define VOLREN_LAYER_FOR(T)                                                            \
  template Layer<T> crop(const ImageOf<T>&, const ScreenRect&);                        \
  template Message encode(const Layer<T>&);                                            \
  template Layer<T> decode<T>(const Message&);                                         \
  template void composite_behind(ImageOf<T>&, const Layer<T>&, const Blender&);        \
  template void composite_in_front(ImageOf<T>&, const Layer<T>&, const Blender&);      \
  template void paste(ImageOf<T>&, const Layer<T>&);
VOLREN_LAYER_FOR(float)
VOLREN_LAYER_FOR(uint8_t)

}  // namespace volren
