// target_error.h - the error a framebuffer target's rounding adds to an
// image, predicted before rendering from the classification table alone.
//
// Each slice blends its sample over what lies behind it,
// dst = s + (1 - s.a) dst, in the target's arithmetic: rgba8 rounds the
// sample and every result to 1/255 (so where a slice's contribution rounds to
// nothing the colour stalls), rgba16f rounds every result to half floats'
// 11-bit significand. Through constant data the renderer computes exactly
// that recurrence, so running it for every entry of the table, in the
// target's arithmetic and exactly, over up to the slice count of the longest
// ray, predicts the largest error the target adds there. The driver's
// rounding is not known, so each known one runs (rgba8: exact, and
// llvmpipe's; rgba16f: to nearest, and toward zero as llvmpipe does) and the
// larger counts.
#pragma once

#include <vector>

#include "render/settings.h"

namespace volren {

struct TargetErrorPrediction {
  double lsb = 0;          // the largest |target - exact| of an output channel, in 1/255, on rays of any length
  double value = 0;        // where it is largest: the entry's data value (0..1)
  int slices = 0;          // and after how many slices
  // The largest on the longest rays: a chord crosses max_slices or one
  // fewer planes, as the planes fall.
  double longest_lsb = 0;
};

// `table`: RGBA per entry, colour not premultiplied, for one slice's opacity
// (post_table's layout, opacity corrected for the slice spacing).
// `max_slices`: the slices along the longest ray through the volume.
TargetErrorPrediction predict_target_error(const std::vector<float>& table, Target target, int max_slices);

// Rounds to the nearest half float (11-bit significand, ties to even), or
// toward zero.
float round_to_half(float x);
float truncate_to_half(float x);

}  // namespace volren
