// layer.h - premultiplied pixels of one screen rectangle, and their messages.
#pragma once

#include "composite/over_kernels.h"
#include "composite/transport.h"
#include "core/image.h"

namespace volren {

struct Layer {
  ScreenRect rect;          // empty: nothing to draw
  std::vector<float> rgba;  // rect's pixels, rows bottom up
};

// The part of `img` inside `r` (an empty rect gives an empty layer).
Layer crop(const Image& img, const ScreenRect& r);
Message encode(const Layer& l);
Layer decode(const Message& m);  // throws std::runtime_error on a malformed message

// The kernels to blend with, and how many threads share the rows (the
// seed thesis blended on both CPUs of its dual-processor nodes).
struct Blender {
  const OverKernels* kernels;
  int threads = 1;
};

// dst's pixels inside `back.rect` become dst over back (dst is in front).
void composite_behind(Image& dst, const Layer& back, const Blender& b);
// dst's pixels inside `front.rect` become front over dst.
void composite_in_front(Image& dst, const Layer& front, const Blender& b);
// Copies the layer into dst.
void paste(Image& dst, const Layer& l);

}  // namespace volren
