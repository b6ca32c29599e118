// slice_renderer.h - renders one rank's brick by 3D-texture slicing.
//
// The rank's brick may itself be split into sub-bricks (GL's 3D texture limit
// or --texture-budget); those are drawn back to front in visibility order,
// each as view-aligned slices of its visible empty-space blocks, blended with
// GL_ONE, GL_ONE_MINUS_SRC_ALPHA (premultiplied over). The renderer knows
// nothing of other ranks: it renders into the full viewport and reads back
// the screen rectangle its brick covers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "classify/transfer_function.h"
#include "core/bricks.h"
#include "core/image.h"
#include "render/camera.h"
#include "render/empty_space.h"
#include "render/gl_context.h"
#include "render/settings.h"

namespace volren {

// What one rank renders.
struct RankScene {
  VolumeGeometry whole;   // the whole volume: it defines the camera's bounds
  Brick brick;            // this rank's voxels, and its texture region
  const Volume* voxels;   // the voxels [brick.tex_lo, brick.tex_hi)
  ValueRange range;       // the one global value range
  const TransferFunction* tf;
};

// The empty-space blocks of `brick` (`voxels`: its texture region) that a
// renderer with `settings` draws: those the transfer function's lookup table
// can make visible, each as its visible part (select_blocks) unless
// `visible_parts` is false. The work partition (parallel/partition.h)
// weighs by their voxels, and needs no parts.
BlockSelection drawn_blocks(const VolumeGeometry& whole, const Brick& brick, const Volume& voxels,
                            const TransferFunction& tf, const ValueRange& range, const RenderSettings& settings,
                            bool visible_parts = true);

// The whole volume as the one brick of a single rank.
RankScene whole_volume_scene(const Volume& v, const ValueRange& range, const TransferFunction& tf);

struct FrameStats {
  double geometry_ms = 0, upload_ms = 0, draw_ms = 0, readback_ms = 0;
  // With count_samples: fragments shaded (when the driver has
  // GL_ARB_pipeline_statistics_query, else -1) and samples that reached the
  // framebuffer (the others were outside their block or transparent).
  int64_t polygons = 0, fragments = 0, samples = 0;
};

class SliceRenderer {
 public:
  // Throws InputError for settings the scene or driver cannot honour.
  SliceRenderer(const GlContext& gl, const RenderSettings& settings, const RankScene& scene,
                int width, int height);
  ~SliceRenderer();

  // Renders a frame into `out` (width x height, premultiplied, no background):
  // only the returned rectangle is written.
  ScreenRect render(const Camera& cam, Image& out, FrameStats& stats);

  // Replaces the brick's voxels (the next step of a time series: same
  // brick, same range and transfer function); returns the milliseconds spent
  // on empty-space blocks and the upload.
  double set_voxels(const Volume& voxels);

  // The settings in effect (the target may have been promoted).
  const RenderSettings& settings() const { return settings_; }
  // Warnings for the user, e.g. a promoted target.
  size_t sub_brick_count() const;
  // Empty-space blocks over all sub-bricks.
  size_t blocks_total() const;
  size_t blocks_visible() const;
  int64_t voxels_visible() const;
  double setup_ms() const { return setup_ms_; }  // tables, classification, first upload
  // Parts of the last setup (or set_voxels): finding the empty-space blocks,
  // and uploading the only sub-brick's voxels (0 where there are several).
  double blocks_ms() const { return blocks_ms_; }
  double upload_ms() const { return upload_ms_; }
  // Bytes per texel of the scalar texture: 1 or 2 where it holds the data's
  // own width (TextureFormat::native), 4 for normalized floats, 0 for none
  // (pre-classification without lighting).
  int scalar_texel_bytes() const;

  void set_count_samples(bool on) { count_samples_ = on; }

 private:
  struct Impl;
  void cut_sub_bricks(const Volume& voxels);
  std::unique_ptr<Impl> impl_;
  int max_3d_texture_size_ = 0;
  RenderSettings settings_;
  double setup_ms_ = 0, blocks_ms_ = 0, upload_ms_ = 0;
  bool count_samples_ = false;
};

}  // namespace volren
