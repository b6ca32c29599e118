#include "core/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace volren {

ImageError compare_images(const Image& test, const Image& reference) {
  if (test.width != reference.width || test.height != reference.height)
    throw std::invalid_argument("compare_images: sizes differ");
  double sum = 0, worst = 0;
  for (size_t i = 0; i < test.rgba.size(); ++i) {
    const double d = std::abs(double(test.rgba[i]) - reference.rgba[i]);
    sum += d * d;
    worst = std::max(worst, d);
  }
  const double rms = test.rgba.empty() ? 0 : std::sqrt(sum / test.rgba.size());
  return {rms * 255, worst * 255, rms > 0 ? 20 * std::log10(1 / rms) : INFINITY};
}

}  // namespace volren
