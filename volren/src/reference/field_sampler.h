// field_sampler.h - trilinear sampling exactly as a GL 3D texture does it.
//
// Cell-centred voxels with clamp-to-edge: the value at voxel-unit position u
// interpolates the voxels around u - 0.5. Values are normalized to [0,1] by
// the scene's one range (and clamped), as the renderer uploads them.
#pragma once

#include <vector>

#include "core/bricks.h"
#include "core/volume.h"

namespace volren {

class FieldSampler {
 public:
  FieldSampler(const Volume& v, const ValueRange& range);

  const VolumeGeometry& geometry() const { return geometry_; }
  // Normalized value at a world position.
  double at(const Vec3& world) const;
  // Gradient by central differences one voxel apart along each axis, in
  // normalized value per world unit (what the lighting shader computes).
  Vec3 gradient(const Vec3& world) const;

 private:
  VolumeGeometry geometry_;
  std::vector<double> values_;  // normalized
};

}  // namespace volren
