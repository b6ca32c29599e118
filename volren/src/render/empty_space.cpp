#include "render/empty_space.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <variant>

namespace volren {

namespace {

struct MinMax {
  float lo, hi;
};

// Along one axis, each block's window: its voxels and `support` more on each
// side, clipped to the texture region, in the region's own indices.
struct Window {
  int64_t lo, hi;
};

std::vector<Window> windows(int64_t lo, int64_t hi, int64_t step, int64_t support, int64_t tex_lo, int64_t tex_hi) {
  std::vector<Window> w;
  for (int64_t b = lo; b < hi; b += step)
    w.push_back({std::max(b - support, tex_lo) - tex_lo, std::min(std::min(b + step, hi) + support, tex_hi) - tex_lo});
  return w;
}

template <typename T>
struct Range {
  T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
  void add(const Range& o) {
    lo = std::min(lo, o.lo);
    hi = std::max(hi, o.hi);
  }
};

// Folds `from` into every block of `into` whose window holds index i (the
// windows are sorted and overlap only by their support).
template <typename T>
void fold_into(const std::vector<Window>& w, int64_t i, size_t* first, const Range<T>* from, Range<T>* into,
               size_t stride) {
  while (*first < w.size() && w[*first].hi <= i) ++*first;
  for (size_t k = *first; k < w.size() && w[k].lo <= i; ++k)
    for (size_t j = 0; j < stride; ++j) into[k * stride + j].add(from[j]);
}

// Every block's value range over its window, in one pass over the voxels:
// x windows per row, folded into y windows per slice, folded into z windows.
// Indexed (z * blocks_y + y) * blocks_x + x.
template <typename T>
std::vector<MinMax> block_ranges(const std::vector<T>& values, const Index3& dims, const std::vector<Window> (&w)[3]) {
  const size_t nx = w[0].size(), ny = w[1].size();
  std::vector<Range<T>> blocks(nx * ny * w[2].size()), slice(nx * ny), row(nx);
  size_t first_z = 0;
  for (int64_t z = 0; z < dims[2]; ++z) {
    std::fill(slice.begin(), slice.end(), Range<T>{});
    size_t first_y = 0;
    for (int64_t y = 0; y < dims[1]; ++y) {
      const T* r = &values[static_cast<size_t>((z * dims[1] + y) * dims[0])];
      for (size_t k = 0; k < nx; ++k) {
        Range<T> m;
        for (int64_t x = w[0][k].lo; x < w[0][k].hi; ++x) {
          m.lo = std::min(m.lo, r[x]);
          m.hi = std::max(m.hi, r[x]);
        }
        row[k] = m;
      }
      fold_into(w[1], y, &first_y, row.data(), slice.data(), nx);
    }
    fold_into(w[2], z, &first_z, slice.data(), blocks.data(), nx * ny);
  }
  std::vector<MinMax> out(blocks.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = {static_cast<float>(blocks[i].lo), static_cast<float>(blocks[i].hi)};
  return out;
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
  for (int a = 0; a < 3; ++a)
    if (voxels.dims[a] != brick.tex_hi[a] - brick.tex_lo[a])
      throw std::invalid_argument("select_blocks: the voxels are not the brick's texture region");
  std::vector<Window> w[3];
  for (int a = 0; a < 3; ++a) w[a] = windows(brick.lo[a], brick.hi[a], step[a], support, brick.tex_lo[a], brick.tex_hi[a]);
  const std::vector<MinMax> ranges =
      std::visit([&](const auto& values) { return block_ranges(values, voxels.dims, w); }, voxels.values);
  BlockSelection sel;
  size_t i = 0;
  for (int64_t z = brick.lo[2]; z < brick.hi[2]; z += step[2])
    for (int64_t y = brick.lo[1]; y < brick.hi[1]; y += step[1])
      for (int64_t x = brick.lo[0]; x < brick.hi[0]; x += step[0], ++i) {
        Block b;
        b.lo = {x, y, z};
        for (int a = 0; a < 3; ++a) b.hi[a] = std::min(b.lo[a] + step[a], brick.hi[a]);
        const int64_t n = (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]) * (b.hi[2] - b.lo[2]);
        ++sel.total;
        sel.total_voxels += n;
        if (!visible(range.normalize(ranges[i].lo), range.normalize(ranges[i].hi))) continue;
        sel.visible_voxels += n;
        ++sel.visible_blocks;
        b.box = g.box_of(b.lo, b.hi);
        sel.visible.push_back(b);
      }
  for (int axis = 0; axis < 3; ++axis) merge_along(sel.visible, axis, g);
  return sel;
}

}  // namespace volren
