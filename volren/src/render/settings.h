// settings.h - how a frame is rendered (the knobs of the speed/accuracy study).
#pragma once

#include <cstdint>
#include <string>

namespace volren {

// pre: classify voxels, then interpolate (cheap, wrong: seed thesis §2.4).
// post: interpolate, then classify with a 1D table in the shader (default).
// preintegrated: classify each slab between two planes with a 2D table.
enum class Classification { pre, post, preintegrated };
enum class Target { rgba8, rgba16f, rgba32f };
// How the scalars are held in their 3D texture. native: 8- and 16-bit data
// as normalized textures of its own width (a quarter or half the memory of
// float), mapped to the value range in the shader; float: normalized floats.
// Native falls back to float where the value range would clamp voxels
// (interpolating clamped values differs from clamping interpolated ones).
enum class TextureFormat { native, float32 };

Classification parse_classification(const std::string& s);  // throws InputError
Target parse_target(const std::string& s);
const char* classification_name(Classification c);
const char* target_name(Target t);
TextureFormat parse_texture_format(const std::string& s);  // throws InputError
const char* texture_format_name(TextureFormat f);

struct RenderSettings {
  Classification classification = Classification::post;
  Target target = Target::rgba32f;  // the study: no slower than rgba16f on llvmpipe, most accurate
  double slices_per_voxel = 1;   // planes per smallest voxel spacing
  bool lighting = false;
  TextureFormat texture_format = TextureFormat::native;
  bool skip_empty = true;        // empty-space skipping
  int block_size = 4;            // voxels per empty-space block edge (4: fastest on the stent)
  int64_t texture_budget_mb = 0; // 0 = only GL_MAX_3D_TEXTURE_SIZE limits bricks
  int table_size = 4096;         // post-classification table entries
  int preintegrated_size = 256;  // pre-integrated table is size x size
  // Slices are handed to GL in batches of at most this many vertex floats
  // (8 MB), so that their memory, and the driver's copy, stays small
  // whatever the view. Drawn whole, an oblique view of 512x512x1734 under
  // ct-bone (500 thousand polygons) held about 180 MB of vertices here and
  // as much in the driver. Any size gives the same image.
  size_t vertex_batch_floats = size_t(1) << 21;
  // A target predicted to move the image by more than 1/255 is replaced by
  // one that is not, with a warning (render/target_guard.h); false keeps it
  // (--keep-target) and still warns. The SliceRenderer renders the target
  // it is given: the choice is made where a frame's settings are resolved.
  bool promote_target = true;

  // The camera's Camera::max_ray_stretch(). Above 1 (perspective) the shader
  // corrects opacity per fragment for the ray's length, and pre-integration's
  // samples reach this much further. The renderer refuses cameras wider than
  // it was built for.
  double max_ray_stretch = 1;
  // VolumeGeometry::frame_stretch() of the volume: how much further
  // pre-integration's samples reach in the volume's frame when its axes shear.
  double frame_stretch = 1;

  // Nodes of the table the classification looks up (post or pre-integrated).
  int table_nodes() const { return classification == Classification::preintegrated ? preintegrated_size : table_size; }

  // Voxels beyond a brick that its samples read: interpolation, gradients,
  // and the front and back samples of pre-integration.
  int ghost_voxels() const;
};

}  // namespace volren
