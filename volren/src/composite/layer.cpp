#include "composite/layer.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <thread>
#include <stdexcept>

namespace volren {

Layer crop(const Image& img, const ScreenRect& r) {
  Layer l{intersect(r, {0, 0, img.width, img.height}), {}};
  const int w = l.rect.x1 - l.rect.x0;
  l.rgba.resize(static_cast<size_t>(l.rect.pixels()) * 4);
  for (int y = l.rect.y0; y < l.rect.y1; ++y)
    std::memcpy(&l.rgba[size_t(y - l.rect.y0) * w * 4], img.pixel(l.rect.x0, y), size_t(w) * 4 * sizeof(float));
  return l;
}

Message encode(const Layer& l) {
  const int32_t header[4] = {l.rect.x0, l.rect.y0, l.rect.x1, l.rect.y1};
  Message m(sizeof header + l.rgba.size() * sizeof(float));
  std::memcpy(m.data(), header, sizeof header);
  if (!l.rgba.empty()) std::memcpy(m.data() + sizeof header, l.rgba.data(), l.rgba.size() * sizeof(float));
  return m;
}

Layer decode(const Message& m) {
  int32_t header[4];
  if (m.size() < sizeof header) throw std::runtime_error("compositing: short message");
  std::memcpy(header, m.data(), sizeof header);
  Layer l{{header[0], header[1], header[2], header[3]}, {}};
  if (l.rect.empty()) l.rect = {};
  const size_t floats = static_cast<size_t>(l.rect.pixels()) * 4;
  if (m.size() != sizeof header + floats * sizeof(float)) throw std::runtime_error("compositing: message size");
  l.rgba.resize(floats);
  if (floats) std::memcpy(l.rgba.data(), m.data() + sizeof header, floats * sizeof(float));
  return l;
}

namespace {

template <bool kLayerInFront>
void composite_rows(Image& dst, const Layer& l, const ScreenRect& r, const OverKernels& k, int y0, int y1) {
  const int w = l.rect.x1 - l.rect.x0, n = r.x1 - r.x0;
  for (int y = y0; y < y1; ++y) {
    float* d = dst.pixel(r.x0, y);
    const float* s = &l.rgba[(size_t(y - l.rect.y0) * w + (r.x0 - l.rect.x0)) * 4];
    if (kLayerInFront)
      k.rgba32f(s, d, d, size_t(n));
    else
      k.rgba32f(d, s, d, size_t(n));
  }
}

template <bool kLayerInFront>
void composite(Image& dst, const Layer& l, const Blender& b) {
  const ScreenRect r = intersect(l.rect, {0, 0, dst.width, dst.height});
  const int rows = r.y1 - r.y0;
  // Threads only pay off for enough pixels; each takes a band of rows, so
  // the result does not depend on the thread count.
  const int threads = std::min(b.threads, static_cast<int>(r.pixels() / 16384) + 1);
  if (threads <= 1 || rows < threads) return composite_rows<kLayerInFront>(dst, l, r, *b.kernels, r.y0, r.y1);
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i)
    pool.emplace_back(composite_rows<kLayerInFront>, std::ref(dst), std::cref(l), r, std::cref(*b.kernels),
                      r.y0 + rows * i / threads, r.y0 + rows * (i + 1) / threads);
  for (auto& t : pool) t.join();
}

}  // namespace

void composite_behind(Image& dst, const Layer& back, const Blender& b) { composite<false>(dst, back, b); }
void composite_in_front(Image& dst, const Layer& front, const Blender& b) { composite<true>(dst, front, b); }

void paste(Image& dst, const Layer& l) {
  const int w = l.rect.x1 - l.rect.x0;
  for (int y = l.rect.y0; y < l.rect.y1; ++y)
    std::memcpy(dst.pixel(l.rect.x0, y), &l.rgba[size_t(y - l.rect.y0) * w * 4], size_t(w) * 4 * sizeof(float));
}

}  // namespace volren
