// visibility.h - the order in which the bricks of a grid must be composited.
//
// Along any ray leaving the eye, each axis's distance in slabs from the eye's
// slab never decreases, so sorting bricks by the sum of those distances gives a
// valid front-to-back order for orthographic and perspective cameras alike
// (the seed thesis sorts by centre distance, fig. 2.8, which can fail for
// perspective views of flat bricks).
#pragma once

#include <vector>

#include "core/bricks.h"
#include "render/camera.h"

namespace volren {

// Indices into `bricks`, nearest first. The bricks must form a grid
// (grid_pos set, as split_into_bricks does).
std::vector<size_t> front_to_back(const std::vector<Brick>& bricks, const Camera& cam);

}  // namespace volren
