#include "reference/field_sampler.h"

#include <algorithm>
#include <cmath>

namespace volren {

FieldSampler::FieldSampler(const Volume& v, const ValueRange& range)
    : geometry_(VolumeGeometry::of(v)), values_(v.value_count()) {
  std::visit(
      [&](const auto& in) {
        for (size_t i = 0; i < values_.size(); ++i) values_[i] = std::clamp(range.normalize(double(in[i])), 0.0, 1.0);
      },
      v.values);
}

double FieldSampler::at(const Vec3& world) const {
  const Index3& n = geometry_.dims;
  int64_t i0[3], i1[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double u = world[a] / geometry_.spacing[a] + 0.5 * n[a] - 0.5;
    const double fl = std::floor(u);
    f[a] = u - fl;
    i0[a] = std::clamp<int64_t>(static_cast<int64_t>(fl), 0, n[a] - 1);
    i1[a] = std::clamp<int64_t>(static_cast<int64_t>(fl) + 1, 0, n[a] - 1);
  }
  auto v = [&](int64_t x, int64_t y, int64_t z) { return values_[(z * n[1] + y) * n[0] + x]; };
  const double c00 = v(i0[0], i0[1], i0[2]) * (1 - f[0]) + v(i1[0], i0[1], i0[2]) * f[0];
  const double c10 = v(i0[0], i1[1], i0[2]) * (1 - f[0]) + v(i1[0], i1[1], i0[2]) * f[0];
  const double c01 = v(i0[0], i0[1], i1[2]) * (1 - f[0]) + v(i1[0], i0[1], i1[2]) * f[0];
  const double c11 = v(i0[0], i1[1], i1[2]) * (1 - f[0]) + v(i1[0], i1[1], i1[2]) * f[0];
  const double c0 = c00 * (1 - f[1]) + c10 * f[1];
  const double c1 = c01 * (1 - f[1]) + c11 * f[1];
  return c0 * (1 - f[2]) + c1 * f[2];
}

Vec3 FieldSampler::gradient(const Vec3& world) const {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 step{};
    step[a] = geometry_.spacing[a];
    g[a] = (at(world + step) - at(world - step)) / (2 * geometry_.spacing[a]);
  }
  return g;
}

}  // namespace volren
