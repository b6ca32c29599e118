// image.h - a premultiplied RGBA float image, row 0 at the bottom (GL order).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace volren {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;  // width*height*4, premultiplied by alpha

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0.0f) {}
  float* pixel(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const float* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Adds the background once, behind everything: c += (1 - a) * bg, a = 1.
void add_background(Image& img, const std::array<double, 3>& rgb);

}  // namespace volren
