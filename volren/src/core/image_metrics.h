// image_metrics.h - how far an image is from a reference, in 8-bit LSB.
#pragma once

#include "core/image.h"

namespace volren {

struct ImageError {
  double rms_lsb = 0;   // root mean square over every channel of every pixel
  double max_lsb = 0;   // the largest single channel difference
  double psnr_db = 0;   // 20 log10(1 / rms), rms in [0,1] units; inf when equal
};

// Both images premultiplied, same size and not empty (throws std::invalid_argument
// if not). A NaN in either makes every figure NaN, so no bound passes.
ImageError compare_images(const Image& test, const Image& reference);

}  // namespace volren
