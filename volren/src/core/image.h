// image.h - a premultiplied RGBA image, row 0 at the bottom (GL order):
// float channels for rendering, 8-bit ones (0..255) for compact compositing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/buffer_allocator.h"

namespace volren {

template <typename T>
struct ImageOf {
  int width = 0, height = 0;
  std::vector<T, BufferAllocator<T>> rgba;  // width*height*4, premultiplied by alpha

  ImageOf() = default;
  ImageOf(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, T(0)) {}  // transparent
  // For a caller that writes every pixel it reads (compositing's canvases).
  static ImageOf uninitialized(int w, int h) {
    ImageOf img;
    img.width = w;
    img.height = h;
    img.rgba.resize(static_cast<size_t>(w) * h * 4);
    return img;
  }
  T* pixel(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const T* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

using Image = ImageOf<float>;
using Image8 = ImageOf<uint8_t>;

// A rectangle of pixels, [x0, x1) x [y0, y1).
struct ScreenRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long long pixels() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
  bool operator==(const ScreenRect&) const = default;
};

inline ScreenRect intersect(const ScreenRect& a, const ScreenRect& b) {
  ScreenRect r{a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0, a.x1 < b.x1 ? a.x1 : b.x1,
               a.y1 < b.y1 ? a.y1 : b.y1};
  return r.empty() ? ScreenRect{} : r;
}

// The smallest rectangle holding both (an empty one adds nothing).
inline ScreenRect bounding(const ScreenRect& a, const ScreenRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {a.x0 < b.x0 ? a.x0 : b.x0, a.y0 < b.y0 ? a.y0 : b.y0, a.x1 > b.x1 ? a.x1 : b.x1,
          a.y1 > b.y1 ? a.y1 : b.y1};
}

// Channels rounded to the nearest of 0..255 (clamped), and back to x/255.
// Only the pixels inside `within` are converted; the rest stay 0.
Image8 to_rgba8(const Image& img, const ScreenRect& within);
inline Image8 to_rgba8(const Image& img) { return to_rgba8(img, {0, 0, img.width, img.height}); }
Image to_float(const Image8& img);

// Adds the background once, behind everything: c += (1 - a) * bg, a = 1.
void add_background(Image& img, const std::array<double, 3>& rgb);

}  // namespace volren
