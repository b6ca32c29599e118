// partition.h - how N ranks divide a volume into a grid of bricks.
#pragma once

#include "core/bricks.h"

namespace volren {

// The x*y*z = ranks grid whose largest brick has the least surface (so the
// longest axis gets the largest factor). Bricks must keep at least
// kMinBrickEdge voxels along every axis; otherwise InputError("ranks", ...)
// saying how many ranks the volume allows.
constexpr int64_t kMinBrickEdge = 2;
Index3 rank_grid(const Index3& dims, int ranks);

}  // namespace volren
