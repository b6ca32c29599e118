// slicing.h - view-aligned slice planes and their polygons (plane ∩ box).
//
// Plane k lies at depth k * spacing from the camera's slice origin, so the
// planes depend on the camera alone: neighbouring bricks, sub-bricks and
// empty-space blocks all sample the same planes.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "render/camera.h"

namespace volren {

// Indices k of the planes that cut `box`, ordered either way by the caller.
struct PlaneRange {
  int64_t first = 0, last = -1;  // inclusive; empty when last < first
  bool empty() const { return last < first; }
};

// Planes with depth in [min corner depth, max corner depth] of the box; for a
// perspective camera only planes in front of the eye (k >= 1).
PlaneRange planes_cutting(const Camera& cam, const Box& box, double spacing);

// The convex polygon where the plane at `depth` cuts the box, its vertices in
// counter-clockwise order as seen by the camera. Returns the vertex count
// (0 when the plane misses the box or touches it in fewer than 3 points).
// Vertices come from per-corner signed distances, so two boxes sharing a face
// produce bit-identical vertices on it.
int slice_polygon(const Camera& cam, const Box& box, double depth, Vec3 out[6]);

}  // namespace volren
