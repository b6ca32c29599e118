#include "render/empty_space.h"

#include <algorithm>
#include <array>
#include <deque>
#include <exception>
#include <limits>
#include <stdexcept>
#include <thread>
#include <type_traits>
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

// Folds a row into the elementwise range of the rows before it.
template <typename T>
void fold_row(const T* row, T* lo, T* hi, size_t n) {
  for (size_t x = 0; x < n; ++x) {
    lo[x] = std::min(lo[x], row[x]);
    hi[x] = std::max(hi[x], row[x]);
  }
}

// A z window still taking slices: per y window, the elementwise range of
// the rows of both windows seen so far (ny rows of the volume's width).
template <typename T>
struct OpenSlab {
  size_t kz;
  std::vector<T> lo, hi;
};

// Every block's value range over its window, in one pass over the voxels:
// each row is folded elementwise (vectorized) into the rows of its y and z
// windows, and when a z window is complete its rows are reduced across the
// x windows. Indexed (z * blocks_y + y) * blocks_x + x.
template <typename T>
std::vector<MinMax> block_ranges(const std::vector<T>& values, const Index3& dims, const std::vector<Window> (&w)[3]) {
  const size_t nx = w[0].size(), ny = w[1].size(), width = static_cast<size_t>(dims[0]);
  std::vector<MinMax> out(nx * ny * w[2].size());
  std::deque<OpenSlab<T>> open;  // z windows overlap only by their support: few are open at once
  size_t next_z = 0;
  for (int64_t z = 0; z < dims[2]; ++z) {
    for (; next_z < w[2].size() && w[2][next_z].lo <= z; ++next_z)
      open.push_back({next_z, std::vector<T>(ny * width, std::numeric_limits<T>::max()),
                      std::vector<T>(ny * width, std::numeric_limits<T>::lowest())});
    size_t first_y = 0;
    for (int64_t y = 0; y < dims[1]; ++y) {
      const T* row = &values[static_cast<size_t>((z * dims[1] + y) * dims[0])];
      while (first_y < ny && w[1][first_y].hi <= y) ++first_y;
      for (size_t ky = first_y; ky < ny && w[1][ky].lo <= y; ++ky)
        for (OpenSlab<T>& slab : open) fold_row(row, &slab.lo[ky * width], &slab.hi[ky * width], width);
    }
    while (!open.empty() && w[2][open.front().kz].hi <= z + 1) {
      const OpenSlab<T>& slab = open.front();
      for (size_t ky = 0; ky < ny; ++ky)
        for (size_t kx = 0; kx < nx; ++kx) {
          const auto lo = slab.lo.begin() + static_cast<std::ptrdiff_t>(ky * width);
          const auto hi = slab.hi.begin() + static_cast<std::ptrdiff_t>(ky * width);
          out[(slab.kz * ny + ky) * nx + kx] = {
              static_cast<float>(*std::min_element(lo + w[0][kx].lo, lo + w[0][kx].hi)),
              static_cast<float>(*std::max_element(hi + w[0][kx].lo, hi + w[0][kx].hi))};
        }
      open.pop_front();
    }
  }
  return out;
}

// The part of a visible block where a sample can blend anything. A sample
// at u (voxel units: voxel i spans [i, i + 1)) interpolates the cell of the
// voxels floor(u - 0.5) and the next along each axis, clamped to the texture
// region as the texture's edge clamps; where that cell's value range fails
// `visible`, its alpha is exactly 0. The box spans the block's visible
// cells, a quarter voxel wider on each side (so that rounding in the texture
// unit never moves a sample into a cell outside it), within the block;
// false where no cell is visible.
// Blocks up to this edge get their visible part (its planes' ranges live on
// the stack); larger ones are drawn whole.
constexpr int64_t kMaxBlockSize = 16;

template <typename T>
bool visible_cells(const std::vector<T>& values, const Index3& dims, const Index3& tex_lo, const Block& b,
                   const std::function<bool(double, double)>& visible, const ValueRange& range,
                   std::vector<T>& mn, std::vector<T>& mx, std::array<double, 3>& lo, std::array<double, 3>& hi) {
  // The voxels of the block's cells, clamped to the texture region, then the
  // cells' ranges by separable passes: pairs along x, then y, then z.
  Index3 n;
  for (int a = 0; a < 3; ++a) n[a] = b.hi[a] - b.lo[a] + 1;  // cells per axis; voxels: one more
  const int64_t vx = n[0] + 1, vy = n[1] + 1, vz = n[2] + 1;
  mn.resize(size_t(vx * vy * vz));  // the caller's, kept from block to block
  mx.resize(mn.size());
  for (int64_t z = 0; z < vz; ++z)
    for (int64_t y = 0; y < vy; ++y)
      for (int64_t x = 0; x < vx; ++x) {
        const int64_t gx = std::clamp<int64_t>(b.lo[0] - 1 + x - tex_lo[0], 0, dims[0] - 1);
        const int64_t gy = std::clamp<int64_t>(b.lo[1] - 1 + y - tex_lo[1], 0, dims[1] - 1);
        const int64_t gz = std::clamp<int64_t>(b.lo[2] - 1 + z - tex_lo[2], 0, dims[2] - 1);
        mn[size_t((z * vy + y) * vx + x)] = values[static_cast<size_t>((gz * dims[1] + gy) * dims[0] + gx)];
      }
  std::copy(mn.begin(), mn.end(), mx.begin());
  const int64_t strides[3] = {1, vx, vx * vy};
  for (int a = 0; a < 3; ++a)  // in place: element i takes the range of i and i + stride
    for (size_t i = 0; i + size_t(strides[a]) < mn.size(); ++i) {
      mn[i] = std::min(mn[i], mn[i + size_t(strides[a])]);
      mx[i] = std::max(mx[i], mx[i + size_t(strides[a])]);
    }
  // Each axis's planes of cells, as one range each: the box spans the first
  // to the last visible plane on every axis. A plane's range holds each of
  // its cells', so this keeps at least the visible cells (15 tests a block,
  // not 125).
  std::array<std::array<T, 2>, 3 * (kMaxBlockSize + 1)> planes;
  for (int a = 0; a < 3; ++a)
    for (int64_t k = 0; k < n[a]; ++k)
      planes[size_t(a * (kMaxBlockSize + 1) + k)] = {std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest()};
  for (int64_t z = 0; z < n[2]; ++z)
    for (int64_t y = 0; y < n[1]; ++y)
      for (int64_t x = 0; x < n[0]; ++x) {
        const size_t i = size_t((z * vy + y) * vx + x);
        const int64_t k[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          auto& p = planes[size_t(a * (kMaxBlockSize + 1) + k[a])];
          p[0] = std::min(p[0], mn[i]);
          p[1] = std::max(p[1], mx[i]);
        }
      }
  auto plane_visible = [&](int a, int64_t k) {
    const auto& p = planes[size_t(a * (kMaxBlockSize + 1) + k)];
    return visible(range.normalize(p[0]), range.normalize(p[1]));
  };
  Index3 first, last{-1, -1, -1};
  for (int a = 0; a < 3; ++a) {
    for (first[a] = 0; first[a] < n[a] && !plane_visible(a, first[a]); ++first[a]) {
    }
    if (first[a] == n[a]) break;
    for (last[a] = n[a] - 1; last[a] > first[a] && !plane_visible(a, last[a]); --last[a]) {
    }
  }
  if (last[0] < 0 || last[1] < 0 || last[2] < 0) return false;
  // Cell k of the block starts at voxel b.lo - 1 + k and spans
  // u in [b.lo - 1 + k + 0.5, b.lo - 1 + k + 1.5).
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(double(b.lo[a]), double(b.lo[a] - 1 + first[a]) + 0.25);
    hi[a] = std::min(double(b.hi[a]), double(b.lo[a] - 1 + last[a]) + 1.75);
  }
  return true;
}

// Shrinks each visible block's box to its visible part (visible_cells) and
// drops the blocks without one. Shared out over the machine's cores: each
// block's voxels lie far apart in memory, and their reads take the time.
void keep_visible_parts(const VolumeGeometry& g, const Brick& brick, const Volume& voxels,
                        const std::function<bool(double, double)>& visible, const ValueRange& range,
                        BlockSelection& sel) {
  std::vector<char> keep(sel.visible.size(), 1);
  auto shrink = [&](size_t begin, size_t end) {
    std::visit(
        [&](const auto& values) {
          std::vector<typename std::decay_t<decltype(values)>::value_type> mn, mx;
          for (size_t i = begin; i < end; ++i) {
            Block& b = sel.visible[i];
            std::array<double, 3> lo, hi;
            if (!visible_cells(values, voxels.dims, brick.tex_lo, b, visible, range, mn, mx, lo, hi)) {
              keep[i] = 0;
              continue;
            }
            for (int a = 0; a < 3; ++a) {
              b.box.lo[a] = g.world(a, lo[a]);
              b.box.hi[a] = g.world(a, hi[a]);
            }
          }
        },
        voxels.values);
  };
  const size_t count = sel.visible.size();
  const size_t parts = count < 4096 ? 1 : std::clamp<size_t>(std::thread::hardware_concurrency(), 1, 8);
  std::vector<std::exception_ptr> failed(parts);
  auto shrink_part = [&](size_t p) {
    try {
      shrink(count * p / parts, count * (p + 1) / parts);
    } catch (...) {
      failed[p] = std::current_exception();
    }
  };
  std::vector<std::thread> helpers;
  for (size_t p = 1; p < parts; ++p) helpers.emplace_back(shrink_part, p);
  shrink_part(0);
  for (std::thread& t : helpers) t.join();
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  size_t kept = 0;
  for (size_t i = 0; i < count; ++i) {
    const Block& b = sel.visible[i];
    if (keep[i]) {
      sel.visible[kept++] = b;
      continue;
    }
    sel.visible_voxels -= (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]) * (b.hi[2] - b.lo[2]);
    --sel.visible_blocks;
  }
  sel.visible.resize(kept);
}

// Merges blocks that touch along `axis` and match in the other two axes,
// so that visible space is drawn as few, large boxes: fewer polygons and
// fewer partly covered pixel quads, the same samples. The merged box spans
// both boxes (each may be its block's visible part): it stays within the
// two blocks, so no other block's samples reach it.
void merge_along(std::vector<Block>& boxes, int axis) {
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
        for (int a = 0; a < 3; ++a) {
          m.box.lo[a] = std::min(m.box.lo[a], b.box.lo[a]);
          m.box.hi[a] = std::max(m.box.hi[a], b.box.hi[a]);
        }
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
                             const ValueRange& range, bool visible_parts) {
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
        b.box = g.box_of(b.lo, b.hi);
        sel.visible_voxels += n;
        ++sel.visible_blocks;
        sel.visible.push_back(b);
      }
  if (visible_parts && block_size > 0 && block_size <= kMaxBlockSize)
    keep_visible_parts(g, brick, voxels, visible, range, sel);
  for (int axis = 0; axis < 3; ++axis) merge_along(sel.visible, axis);
  return sel;
}

}  // namespace volren
