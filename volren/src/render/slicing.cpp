#include "render/slicing.h"

#include <algorithm>
#include <cmath>

namespace volren {

namespace {

// The 12 edges of a box as corner index pairs (corner bits: x=1, y=2, z=4),
// always from the lower corner to the higher one.
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// Increases with the angle of (x, y) like atan2, without the trigonometry:
// a polygon's vertices only need sorting, not their angles.
double pseudo_angle(double x, double y) {
  const double p = y / (std::abs(x) + std::abs(y));  // in [-1, 1]
  return x < 0 ? 2 - p : (y < 0 ? 4 + p : p);
}

}  // namespace

PlaneRange planes_cutting(const Camera& cam, const Box& box, double spacing) {
  double dmin = INFINITY, dmax = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    const double d = cam.depth(box.corner(i));
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  PlaneRange r{static_cast<int64_t>(std::ceil(dmin / spacing)),
               static_cast<int64_t>(std::floor(dmax / spacing))};
  if (cam.perspective()) r.first = std::max<int64_t>(r.first, 1);
  return r;
}

int slice_polygon(const Camera& cam, const Box& box, double depth, Vec3 out[6]) {
  Vec3 corner[8];
  double s[8];
  for (int i = 0; i < 8; ++i) {
    corner[i] = box.corner(i);
    s[i] = cam.depth(corner[i]) - depth;
  }
  int n = 0;
  for (const auto& e : kEdges) {
    const double sa = s[e[0]], sb = s[e[1]];
    if ((sa < 0) == (sb < 0)) continue;
    const double t = sa / (sa - sb);
    const Vec3 p = corner[e[0]] + (corner[e[1]] - corner[e[0]]) * t;
    bool duplicate = false;
    for (int i = 0; i < n && !duplicate; ++i)
      duplicate = out[i].x == p.x && out[i].y == p.y && out[i].z == p.z;
    if (!duplicate && n < 6) out[n++] = p;
  }
  if (n < 3) return 0;
  // Sort around the centroid by angle in the image plane.
  Vec3 c{};
  for (int i = 0; i < n; ++i) c = c + out[i];
  c = c * (1.0 / n);
  double angle[6];
  for (int i = 0; i < n; ++i) {
    const Vec3 d = out[i] - c;
    angle[i] = pseudo_angle(dot(d, cam.right()), dot(d, cam.up()));
  }
  int order[6] = {0, 1, 2, 3, 4, 5};
  std::sort(order, order + n, [&](int a, int b) { return angle[a] < angle[b]; });
  Vec3 sorted[6];
  for (int i = 0; i < n; ++i) sorted[i] = out[order[i]];
  std::copy(sorted, sorted + n, out);
  return n;
}

}  // namespace volren
