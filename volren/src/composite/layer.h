// layer.h - premultiplied pixels of one screen rectangle, and their messages.
//
// T is the channel type: float, or uint8_t for the seed thesis's 8-bit
// compositing, which sends a quarter of the bytes.
#pragma once

#include "composite/over_kernels.h"
#include "composite/transport.h"
#include "core/image.h"

namespace volren {

template <typename T>
struct Layer {
  ScreenRect rect;      // empty: nothing to draw
  std::vector<T> rgba;  // rect's pixels, rows bottom up
};

// The part of `img` inside `r` (an empty rect gives an empty layer).
template <typename T>
Layer<T> crop(const ImageOf<T>& img, const ScreenRect& r);
template <typename T>
Message encode(const Layer<T>& l);
template <typename T>
Layer<T> decode(const Message& m);  // throws std::runtime_error on a malformed message

// The kernels to blend with, and how many threads share the rows (the
// seed thesis blended on both CPUs of its dual-processor nodes).
struct Blender {
  const OverKernels* kernels;
  int threads = 1;
};

// dst's pixels inside `back.rect` become dst over back (dst is in front).
template <typename T>
void composite_behind(ImageOf<T>& dst, const Layer<T>& back, const Blender& b);
// dst's pixels inside `front.rect` become front over dst.
template <typename T>
void composite_in_front(ImageOf<T>& dst, const Layer<T>& front, const Blender& b);
// Copies the layer into dst.
template <typename T>
void paste(ImageOf<T>& dst, const Layer<T>& l);

}  // namespace volren
