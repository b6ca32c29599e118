#include "core/image.h"

namespace volren {

void add_background(Image& img, const std::array<double, 3>& rgb) {
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    const double t = 1.0 - img.rgba[i + 3];
    for (int c = 0; c < 3; ++c) img.rgba[i + c] = static_cast<float>(img.rgba[i + c] + t * rgb[c]);
    img.rgba[i + 3] = 1.0f;
  }
}

}  // namespace volren
