#include "core/image.h"

#include <cmath>

namespace volren {

Image8 to_rgba8(const Image& img) {
  Image8 out(img.width, img.height);
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    const float c = img.rgba[i] * 255.0f;
    out.rgba[i] = static_cast<uint8_t>(c >= 255.0f ? 255 : c > 0.0f ? std::lround(c) : 0);  // NaN -> 0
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
