#include "reference/ray_caster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "classify/opacity.h"
#include "classify/shading.h"

namespace volren {

namespace {

// Depth interval [t0, t1] where origin + direction * (t - base) lies in box.
bool clip_to_box(const Box& box, Vec3 origin, Vec3 direction, double& t0, double& t1) {
  for (int a = 0; a < 3; ++a) {
    if (direction[a] == 0) {
      if (origin[a] < box.lo[a] || origin[a] >= box.hi[a]) return false;
      continue;
    }
    double ta = (box.lo[a] - origin[a]) / direction[a];
    double tb = (box.hi[a] - origin[a]) / direction[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

void cast_pixel(const FieldSampler& field, const TransferFunction& tf, const Camera& cam,
                const ReferenceSettings& s, double spacing, double ratio, int x, int y,
                float* out) {
  Vec3 origin, direction;
  cam.pixel_ray(x + 0.5, y + 0.5, origin, direction);
  // Parametrize by plane depth: p(t) = base + direction * t.
  const Vec3 base = cam.perspective() ? origin : origin - direction * cam.depth(origin);
  const Box bounds = field.geometry().bounds();
  double t0 = -INFINITY, t1 = INFINITY;
  if (!clip_to_box(bounds, base, direction, t0, t1)) return;
  int64_t k = static_cast<int64_t>(std::floor(t0 / spacing)) - 1;
  const int64_t k_end = static_cast<int64_t>(std::ceil(t1 / spacing)) + 1;
  if (cam.perspective()) k = std::max<int64_t>(k, 1);
  double r = 0, g = 0, b = 0, transmittance = 1;
  for (; k <= k_end && transmittance > 1e-12; ++k) {
    const Vec3 p = base + direction * (k * spacing);
    if (!bounds.contains(p)) continue;
    const Rgba c = tf.at(field.at(p));
    if (c.a <= 0) continue;
    // The ray's world length per unit of depth (1 when orthographic).
    const double alpha = correct_opacity(c.a, ratio * cam.world_length(direction));
    double factor = 1, highlight = 0;
    if (s.lighting) headlight(cam.world_gradient(field.gradient(p)), cam.world_forward(), factor, highlight);
    const double w = transmittance * alpha;
    r += w * (c.r * factor + highlight);
    g += w * (c.g * factor + highlight);
    b += w * (c.b * factor + highlight);
    transmittance *= 1 - alpha;
  }
  out[0] = static_cast<float>(r);
  out[1] = static_cast<float>(g);
  out[2] = static_cast<float>(b);
  out[3] = static_cast<float>(1 - transmittance);
}

}  // namespace

Image render_reference(const FieldSampler& field, const TransferFunction& tf, const Camera& cam,
                       const ReferenceSettings& s) {
  Image img(cam.width(), cam.height());
  const double spacing = field.geometry().min_spacing() / s.samples_per_voxel;
  const double ratio = 1.0 / s.samples_per_voxel;
  std::atomic<int> next_row{0};
  auto worker = [&] {
    for (int y; (y = next_row++) < img.height;)
      for (int x = 0; x < img.width; ++x) cast_pixel(field, tf, cam, s, spacing, ratio, x, y, img.pixel(x, y));
  };
  const unsigned n = s.threads > 0 ? s.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return img;
}

}  // namespace volren
