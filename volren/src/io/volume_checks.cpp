#include "io/volume_checks.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/error.h"

namespace volren {

void check_finite(const Volume& v, const std::string& where) {
  const auto* floats = std::get_if<std::vector<float>>(&v.values);
  if (!floats) return;  // integers are finite
  size_t bad = 0, first = 0;
  for (size_t i = 0; i < floats->size(); ++i) {
    if (std::isfinite((*floats)[i])) continue;
    if (bad++ == 0) first = i;
  }
  if (bad == 0) return;
  const int64_t nx = v.dims[0], ny = v.dims[1];
  const int64_t x = static_cast<int64_t>(first) % nx;
  const int64_t y = static_cast<int64_t>(first) / nx % ny;
  const int64_t z = static_cast<int64_t>(first) / (nx * ny);
  throw InputError(where, std::to_string(bad) +
                              " voxel(s) are NaN or infinite, the first at x=" + std::to_string(x) +
                              " y=" + std::to_string(y) + " z=" + std::to_string(z));
}

std::string dims_text(const Index3& dims) {
  return std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
}

void check_dims(const Index3& dims, const std::string& where) {
  int64_t product = 1;
  for (int axis = 0; axis < 3; ++axis) {
    if (dims[axis] < 1)
      throw InputError(where, "size " + std::to_string(dims[axis]) + " along axis " +
                                  std::to_string(axis) + " (sizes must be at least 1)");
    // Divide rather than multiply so that the test itself cannot overflow.
    if (dims[axis] > kMaxVoxels / product)
      throw InputError(where, "sizes " + dims_text(dims) + " exceed the limit of " +
                                  std::to_string(kMaxVoxels) + " voxels");
    product *= dims[axis];
  }
}

void check_spacing(const std::array<double, 3>& spacing, const std::string& where) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::isfinite(spacing[axis]) && spacing[axis] > 0) continue;
    std::ostringstream text;
    text << "spacing " << spacing[axis] << " along axis " << axis << " must be positive and finite";
    throw InputError(where, text.str());
  }
}

}  // namespace volren
