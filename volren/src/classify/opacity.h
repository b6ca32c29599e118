// opacity.h - opacity for a sample distance other than the reference one.
//
// A TF alpha is the opacity of a segment of reference length Δ0 (one voxel
// of the smallest spacing); a segment of ratio·Δ0 has 1 - (1 - alpha)^ratio.
#pragma once

namespace volren {

// 1 - (1 - alpha)^ratio as -expm1(ratio * log1p(-alpha)), accurate for alpha
// near 0 and near 1. alpha is clamped to [0,1]; alpha = 1 gives exactly 1 and
// alpha = 0 (or ratio <= 0, or NaN) gives 0.
double correct_opacity(double alpha, double ratio);

// Extinction per Δ0: -log1p(-alpha); +inf for alpha = 1, 0 for alpha <= 0.
double extinction(double alpha);

}  // namespace volren
