// empty_space.h - which blocks of a brick can contribute to the image.
//
// A block is skipped when the transfer function is exactly zero over the
// value range of every voxel its samples can touch (its support), so skipping
// changes no pixel.
#pragma once

#include <functional>
#include <vector>

#include "core/bricks.h"

namespace volren {

struct Block {
  Index3 lo{}, hi{};  // voxels of the whole volume
  Box box;            // world box: the block's, or its visible part
};

struct BlockSelection {
  std::vector<Block> visible;  // visible blocks, merged into larger boxes
  size_t total = 0;            // blocks in the brick
  size_t visible_blocks = 0;   // of them, those drawn
  int64_t visible_voxels = 0, total_voxels = 0;
};

// `voxels` holds the brick's texture region [brick.tex_lo, brick.tex_hi).
// `support` is how many voxels beyond a block its samples read (1 for
// trilinear interpolation, more for gradients and pre-integration).
// `visible(lo, hi)` gets the normalized value range and says whether the
// transfer function can be non-zero on it. block_size <= 0 means one block.
// With `visible_parts`, a visible block's box shrinks to the part where a
// sample's own interpolated value can be visible (the bounding box of its
// visible interpolation cells; the block is dropped where none is): right
// where a sample's opacity comes from its value alone (post- and
// pre-classification, lighting or not), not for pre-integration's slabs.
// Block indices (lo, hi) and the voxel counts stay whole blocks'. Then
// `visible` is called from several threads at once.
BlockSelection select_blocks(const VolumeGeometry& g, const Brick& brick, const Volume& voxels,
                             int block_size, int support,
                             const std::function<bool(double, double)>& visible,
                             const ValueRange& range, bool visible_parts = false);

}  // namespace volren
