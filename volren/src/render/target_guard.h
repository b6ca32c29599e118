// target_guard.h - which framebuffer target a frame renders to, decided
// before rendering from the predicted error of the one asked for.
//
// A target whose rounding is predicted (target_error.h) to move an output
// channel by more than 1/255 is replaced by the first of rgba16f, rgba32f
// predicted to stay within it, with one warning; RenderSettings'
// promote_target = false (--keep-target) keeps the asked target and still
// warns. The prediction runs on the post-classification table at the
// frame's slice spacing, over the slices of the longest ray through the
// volume; it ignores lighting and the per-fragment opacity correction of
// perspective rays.
#pragma once

#include <string>

#include "classify/transfer_function.h"
#include "core/bricks.h"
#include "render/settings.h"
#include "render/target_error.h"

namespace volren {

// The error a target may add, in 1/255 of an output channel.
constexpr double kTargetErrorLimitLsb = 1.0;

// The most slice planes a ray through the volume's box crosses, planes being
// min_spacing / slices_per_voxel apart: along `forward` (Camera::forward()
// of an orthographic view, its rays' one direction in the volume's frame,
// per unit of depth), or without it along the box's longest diagonal as
// placed, the longest chord of any view.
int longest_ray_slices(const VolumeGeometry& g, double slices_per_voxel, const Vec3* forward);

struct TargetChoice {
  Target asked = Target::rgba32f;
  Target target = Target::rgba32f;   // what to render to
  TargetErrorPrediction predicted;   // the asked target's error
  TargetErrorPrediction rendered;    // the rendered target's error
  int slices = 0;                    // the longest ray the prediction ran over
  std::string warning;               // empty while the asked target is within the limit
  double ms = 0;                     // the time the prediction took
};

// s: the asked target, slices per voxel, table size and promote_target.
TargetChoice choose_target(const TransferFunction& tf, const RenderSettings& s, int longest_ray_slices);

// For --stats: "rgba8 predicted 16.6/255 (data value 1, after 232 of 256
// slices); rendered to rgba16f predicted 0.0124/255; 3.1 ms".
std::string describe_target_choice(const TargetChoice& c);

}  // namespace volren
