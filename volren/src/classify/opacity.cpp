#include "classify/opacity.h"

#include <cmath>
#include <limits>

namespace volren {

double correct_opacity(double alpha, double ratio) {
  if (!(alpha > 0.0) || !(ratio > 0.0)) return 0.0;
  if (alpha >= 1.0) return 1.0;
  // 1 - pow(1 - alpha, r) loses all digits of a small alpha in 1 - alpha.
  return -std::expm1(ratio * std::log1p(-alpha));
}

double extinction(double alpha) {
  if (!(alpha > 0.0)) return 0.0;
  if (alpha >= 1.0) return std::numeric_limits<double>::infinity();
  return -std::log1p(-alpha);
}

}  // namespace volren
