#include "render/visibility.h"

#include <algorithm>
#include <cstdlib>
#include <numeric>

namespace volren {

namespace {

// Distance in slabs along `axis` from the eye (perspective) or from the
// nearest end of the grid (orthographic).
int64_t slab_distance(const Brick& b, const std::vector<Brick>& all, const Camera& cam, int axis,
                      int64_t slabs) {
  const int64_t i = b.grid_pos[axis];
  if (!cam.perspective()) {
    const double f = cam.forward()[axis];
    return f > 0 ? i : (f < 0 ? slabs - 1 - i : 0);
  }
  const double e = cam.eye()[axis];
  // The eye's slab: -1 before the grid, `slabs` after it.
  int64_t eye_slab = -1;
  for (const Brick& o : all)
    if (o.grid_pos[axis] > eye_slab && e >= o.box.lo[axis]) eye_slab = o.grid_pos[axis];
  if (eye_slab == slabs - 1) {
    for (const Brick& o : all)
      if (o.grid_pos[axis] == slabs - 1 && e >= o.box.hi[axis]) eye_slab = slabs;
  }
  return std::llabs(i - eye_slab);
}

}  // namespace

std::vector<size_t> front_to_back(const std::vector<Brick>& bricks, const Camera& cam) {
  Index3 slabs{0, 0, 0};
  for (const Brick& b : bricks)
    for (int a = 0; a < 3; ++a) slabs[a] = std::max(slabs[a], b.grid_pos[a] + 1);
  std::vector<int64_t> key(bricks.size());
  for (size_t n = 0; n < bricks.size(); ++n)
    for (int a = 0; a < 3; ++a) key[n] += slab_distance(bricks[n], bricks, cam, a, slabs[a]);
  std::vector<size_t> order(bricks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
  return order;
}

}  // namespace volren
