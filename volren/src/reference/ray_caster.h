// ray_caster.h - the ground truth: a CPU ray caster in double precision.
//
// It renders the same scene as the GL renderer (camera, transfer function,
// slice planes) with post-classification evaluated exactly: no table, no
// texture precision, no framebuffer rounding. With samples_per_voxel a
// multiple of the renderer's, its samples include the renderer's planes; a high
// rate converges to the continuous volume-rendering integral: each sample's
// opacity is corrected for its length along its ray, in perspective too.
#pragma once

#include "classify/transfer_function.h"
#include "core/image.h"
#include "reference/field_sampler.h"
#include "render/camera.h"

namespace volren {

struct ReferenceSettings {
  double samples_per_voxel = 1;  // planes per smallest voxel spacing
  bool lighting = false;
  int threads = 0;               // 0 = hardware concurrency
};

// Premultiplied image without background.
Image render_reference(const FieldSampler& field, const TransferFunction& tf, const Camera& cam,
                       const ReferenceSettings& s);

}  // namespace volren
