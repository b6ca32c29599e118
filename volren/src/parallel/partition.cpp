#include "parallel/partition.h"

#include <string>

#include "core/error.h"

namespace volren {

namespace {

// Surface of the largest brick of grid g, or -1 if a brick gets too thin.
double largest_brick_surface(const Index3& dims, const Index3& g) {
  double edge[3];
  for (int a = 0; a < 3; ++a) {
    if (dims[a] / g[a] < kMinBrickEdge) return -1;
    edge[a] = static_cast<double>((dims[a] + g[a] - 1) / g[a]);
  }
  return edge[0] * edge[1] + edge[1] * edge[2] + edge[0] * edge[2];
}

// The best grid of `ranks` bricks, or {0, 0, 0} when every one is too thin.
Index3 best_grid(const Index3& dims, int ranks) {
  Index3 best{0, 0, 0};
  double best_surface = -1;
  for (int64_t x = 1; x <= ranks; ++x)
    for (int64_t y = 1; x * y <= ranks; ++y) {
      if (ranks % (x * y) != 0) continue;
      const Index3 g{x, y, ranks / (x * y)};
      const double s = largest_brick_surface(dims, g);
      if (s >= 0 && (best_surface < 0 || s < best_surface)) best = g, best_surface = s;
    }
  return best;
}

}  // namespace

Index3 rank_grid(const Index3& dims, int ranks) {
  const Index3 g = best_grid(dims, ranks);
  if (g[0] > 0) return g;
  int most = ranks - 1;  // the largest count that fits (1 always does)
  while (most > 1 && best_grid(dims, most)[0] == 0) --most;
  throw InputError("ranks", std::to_string(ranks) + " ranks would cut this " + std::to_string(dims[0]) + "x" +
                                std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
                                " volume into bricks thinner than " + std::to_string(kMinBrickEdge) +
                                " voxels; at most " + std::to_string(most) + (most == 1 ? " rank fits" : " ranks fit"));
}

}  // namespace volren
