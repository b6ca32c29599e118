#include "core/image.h"

#include <cmath>

namespace volren {

Image8 to_rgba8(const Image& img, const ScreenRect& within) {
  Image8 out(img.width, img.height);
  const ScreenRect r = intersect(within, {0, 0, img.width, img.height});
  for (int y = r.y0; y < r.y1; ++y) {
    const float* in = img.pixel(r.x0, y);
    uint8_t* to = out.pixel(r.x0, y);
    for (int i = 0; i < (r.x1 - r.x0) * 4; ++i) {
      const float c = in[i] * 255.0f;
      to[i] = static_cast<uint8_t>(c >= 255.0f ? 255 : c > 0.0f ? std::lround(c) : 0);  // NaN -> 0
    }
  }
  return out;
}

Image to_float(const Image8& img) {
  Image out(img.width, img.height);
  for (size_t i = 0; i < img.rgba.size(); ++i) out.rgba[i] = img.rgba[i] / 255.0f;
  return out;
}

void add_background(Image& img, const std::array<double, 3>& rgb) {
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    const double t = 1.0 - img.rgba[i + 3];
    for (int c = 0; c < 3; ++c) img.rgba[i + c] = static_cast<float>(img.rgba[i + c] + t * rgb[c]);
    img.rgba[i + 3] = 1.0f;
  }
}

}  // namespace volren
