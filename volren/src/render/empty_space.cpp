#include "render/empty_space.h"

#include <algorithm>
#include <array>

namespace volren {

namespace {

struct MinMax {
  float lo, hi;
};

MinMax range_over(const Volume& voxels, const Index3& lo, const Index3& hi) {
  return std::visit(
      [&](const auto& values) {
        const auto* first = &values[voxels.index(lo[0], lo[1], lo[2])];
        auto r_lo = *first, r_hi = *first;
        for (int64_t z = lo[2]; z < hi[2]; ++z)
          for (int64_t y = lo[1]; y < hi[1]; ++y) {
            const auto* row = &values[voxels.index(0, y, z)];
            auto [mn, mx] = std::minmax_element(row + lo[0], row + hi[0]);
            r_lo = std::min(r_lo, *mn);
            r_hi = std::max(r_hi, *mx);
          }
        return MinMax{static_cast<float>(r_lo), static_cast<float>(r_hi)};
      },
      voxels.values);
}

// Merges boxes that touch along `axis` and match in the other two axes,
// so that visible space is drawn as few, large boxes: fewer polygons and
// fewer partly covered pixel quads, the same samples.
void merge_along(std::vector<Block>& boxes, int axis, const VolumeGeometry& g) {
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  auto key = [&](const Block& b) {
    return std::array<int64_t, 5>{b.lo[u], b.hi[u], b.lo[w], b.hi[w], b.lo[axis]};
  };
  std::sort(boxes.begin(), boxes.end(), [&](const Block& a, const Block& b) { return key(a) < key(b); });
  std::vector<Block> merged;
  for (const Block& b : boxes) {
    if (!merged.empty()) {
      Block& m = merged.back();
      if (m.lo[u] == b.lo[u] && m.hi[u] == b.hi[u] && m.lo[w] == b.lo[w] && m.hi[w] == b.hi[w] &&
          m.hi[axis] == b.lo[axis]) {
        m.hi[axis] = b.hi[axis];
        m.box = g.box_of(m.lo, m.hi);
        continue;
      }
    }
    merged.push_back(b);
  }
  boxes = std::move(merged);
}

}  // namespace

BlockSelection select_blocks(const VolumeGeometry& g, const Brick& brick, const Volume& voxels,
                             int block_size, int support,
                             const std::function<bool(double, double)>& visible,
                             const ValueRange& range) {
  Index3 step;
  for (int a = 0; a < 3; ++a)
    step[a] = block_size > 0 ? block_size : brick.hi[a] - brick.lo[a];
  BlockSelection sel;
  for (int64_t z = brick.lo[2]; z < brick.hi[2]; z += step[2])
    for (int64_t y = brick.lo[1]; y < brick.hi[1]; y += step[1]) {
      for (int64_t x = brick.lo[0]; x < brick.hi[0]; x += step[0]) {
        Block b;
        b.lo = {x, y, z};
        Index3 s_lo, s_hi;  // support, in the texture region's own indices
        for (int a = 0; a < 3; ++a) {
          b.hi[a] = std::min(b.lo[a] + step[a], brick.hi[a]);
          s_lo[a] = std::max(b.lo[a] - support, brick.tex_lo[a]) - brick.tex_lo[a];
          s_hi[a] = std::min(b.hi[a] + support, brick.tex_hi[a]) - brick.tex_lo[a];
        }
        const int64_t n = (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]) * (b.hi[2] - b.lo[2]);
        ++sel.total;
        sel.total_voxels += n;
        const MinMax mm = range_over(voxels, s_lo, s_hi);
        if (!visible(range.normalize(mm.lo), range.normalize(mm.hi))) continue;
        sel.visible_voxels += n;
        ++sel.visible_blocks;
        b.box = g.box_of(b.lo, b.hi);
        sel.visible.push_back(b);
      }
    }
  for (int axis = 0; axis < 3; ++axis) merge_along(sel.visible, axis, g);
  return sel;
}

}  // namespace volren
