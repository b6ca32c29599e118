#include "scene/analytic.h"

#include <algorithm>
#include <cmath>

#include "classify/opacity.h"
#include "scene/synthetic.h"

namespace volren {

namespace {

double sphere_chord(double n, Vec3 origin, Vec3 direction) {
  const SphereGeometry g = sphere_geometry(static_cast<int>(n));
  const Vec3 centre{g.centre - 0.5 * n, g.centre - 0.5 * n, g.centre - 0.5 * n};
  const Vec3 d = normalize(direction);
  const Vec3 oc = origin - centre;
  const double b = dot(oc, d);
  const double disc = b * b - (dot(oc, oc) - g.radius * g.radius);
  if (disc <= 0) return 0;
  const double root = std::sqrt(disc);
  const double t0 = std::max(0.0, -b - root), t1 = -b + root;
  return std::max(0.0, t1 - t0);
}

// The slab is |z - centre| <= thickness/2 across the whole x-y extent of the box.
double slab_chord(double n, Vec3 origin, Vec3 direction) {
  const SlabGeometry g = slab_geometry(static_cast<int>(n));
  const Vec3 d = normalize(direction);
  const double half = 0.5 * n;
  const double lo[3] = {-half, -half, g.centre - half - 0.5 * g.thickness};
  const double hi[3] = {half, half, g.centre - half + 0.5 * g.thickness};
  double t0 = 0, t1 = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (origin[a] < lo[a] || origin[a] > hi[a]) return 0;
      continue;
    }
    double ta = (lo[a] - origin[a]) / d[a], tb = (hi[a] - origin[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return std::max(0.0, t1 - t0);
}

}  // namespace

double path_length(const AnalyticScene& s, Vec3 origin, Vec3 direction) {
  return s.shape == AnalyticShape::sphere ? sphere_chord(s.size, origin, direction)
                                          : slab_chord(s.size, origin, direction);
}

Image render_analytic(const AnalyticScene& s, const Camera& cam) {
  Image img(cam.width(), cam.height());
  const double tau = extinction(s.inside.a);  // per voxel, unit spacing
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      Vec3 origin, direction;
      cam.pixel_ray(x + 0.5, y + 0.5, origin, direction);
      // An orthographic ray starts on the near plane; extend it backwards.
      if (!cam.perspective()) origin = origin - direction * (10.0 * s.size);
      const double alpha = -std::expm1(-tau * path_length(s, origin, direction));
      float* px = img.pixel(x, y);
      px[0] = static_cast<float>(s.inside.r * alpha);
      px[1] = static_cast<float>(s.inside.g * alpha);
      px[2] = static_cast<float>(s.inside.b * alpha);
      px[3] = static_cast<float>(alpha);
    }
  return img;
}

}  // namespace volren
