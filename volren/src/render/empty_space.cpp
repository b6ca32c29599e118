#include "render/empty_space.h"

#include <algorithm>

namespace volren {

namespace {

struct MinMax {
  float lo, hi;
};

MinMax range_over(const Volume& voxels, const Index3& lo, const Index3& hi) {
  MinMax r{voxels.values[voxels.index(lo[0], lo[1], lo[2])], 0};
  r.hi = r.lo;
  for (int64_t z = lo[2]; z < hi[2]; ++z)
    for (int64_t y = lo[1]; y < hi[1]; ++y) {
      const float* row = &voxels.values[voxels.index(0, y, z)];
      auto [mn, mx] = std::minmax_element(row + lo[0], row + hi[0]);
      r.lo = std::min(r.lo, *mn);
      r.hi = std::max(r.hi, *mx);
    }
  return r;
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
      bool extending = false;  // the last visible block of this row can grow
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
        if (!visible(range.normalize(mm.lo), range.normalize(mm.hi))) {
          extending = false;
          continue;
        }
        sel.visible_voxels += n;
        ++sel.visible_blocks;
        // Runs of visible blocks along x become one box: fewer polygons,
        // the same samples (the shader's half-open test uses the box).
        if (extending) {
          sel.visible.back().hi[0] = b.hi[0];
          sel.visible.back().box = g.box_of(sel.visible.back().lo, sel.visible.back().hi);
          continue;
        }
        b.box = g.box_of(b.lo, b.hi);
        sel.visible.push_back(b);
        extending = true;
      }
    }
  return sel;
}

}  // namespace volren
