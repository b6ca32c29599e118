// analytic.h - closed-form volume-rendering integrals for the test scenes.
//
// A constant extinction tau and colour c over a region give, for a ray that
// spends length L inside it, colour c * (1 - exp(-tau L)) and the same alpha.
// The sphere and slab fields of synthetic.h with TransferFunction::step(0.5)
// are such regions; tau comes from the step's alpha per voxel.
#pragma once

#include "classify/transfer_function.h"
#include "core/image.h"
#include "core/vec.h"
#include "render/camera.h"

namespace volren {

enum class AnalyticShape { sphere, slab };

struct AnalyticScene {
  AnalyticShape shape;
  int size;       // the field's n (n^3 voxels, unit spacing)
  Rgba inside;    // colour and alpha per voxel of the constant region
};

// Length of the ray origin + t * direction (|direction| arbitrary, t >= 0)
// inside the region, in world units.
double path_length(const AnalyticScene& s, Vec3 origin, Vec3 direction);

// The exact premultiplied image, without background.
Image render_analytic(const AnalyticScene& s, const Camera& cam);

}  // namespace volren
