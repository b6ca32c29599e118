#include "core/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace volren {

ImageError compare_images(const Image& test, const Image& reference) {
  if (test.width != reference.width || test.height != reference.height || test.rgba.size() != reference.rgba.size())
    throw std::invalid_argument("compare_images: sizes differ");
  if (test.rgba.empty()) throw std::invalid_argument("compare_images: empty images");
  double sum = 0, worst = 0;
  bool nan = false;  // std::max would skip it: a NaN is never a small difference
  for (size_t i = 0; i < test.rgba.size(); ++i) {
    const double d = std::abs(double(test.rgba[i]) - reference.rgba[i]);
    nan = nan || std::isnan(d);
    sum += d * d;
    worst = std::max(worst, d);
  }
  if (nan) return {NAN, NAN, NAN};
  const double rms = std::sqrt(sum / test.rgba.size());
  return {rms * 255, worst * 255, rms > 0 ? 20 * std::log10(1 / rms) : INFINITY};
}

}  // namespace volren
