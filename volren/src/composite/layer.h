// layer.h - premultiplied pixels of one screen rectangle, and their messages.
//
// T is the channel type: float, or uint8_t for the seed thesis's 8-bit
// compositing, which sends a quarter of the bytes.
//
// A layer is dense (every pixel of its rectangle) or sparse (IceT's
// run-length encoded images): per row, pairs of (empty, active) pixel
// counts, and only the active pixels. A pixel is empty when all its bytes
// are zero, which blends as nothing, so skipping it changes no bit.
#pragma once

#include <cstdint>

#include "composite/over_kernels.h"
#include "composite/transport.h"
#include "core/image.h"

namespace volren {

// How layers travel (--composite-sparse): every pixel, runs, or runs while
// the active share is at most sparse_crossover<T>.
enum class LayerFormat { dense, sparse, automatic };

LayerFormat parse_layer_format(const std::string& s);  // auto|on|off; throws InputError
const char* layer_format_name(LayerFormat f);

// The active share above which dense layers composite faster than sparse
// ones: bench-composite's crossover sweep (N = 2 and 4, 1024^2, every
// strategy) measured it between 0.8 and 0.9 for float and between 0.5 and
// 0.6 for 8-bit pixels, whose copies cost as much per run and gain a quarter.
template <typename T>
constexpr double sparse_crossover = sizeof(T) == 1 ? 0.55 : 0.85;

template <typename T>
struct Layer {
  ScreenRect rect;              // empty: nothing to draw
  std::vector<T> rgba;          // dense: rect's pixels, rows bottom up; sparse: the active pixels, in order
  std::vector<uint32_t> runs;   // sparse: per row, (empty, active) pairs that add up to the row's width
  bool sparse() const { return !runs.empty(); }
  long long active_pixels() const;
};

// Every message starts with the rectangle and the number of run pairs
// (0: dense), int32 each.
constexpr size_t kLayerHeaderBytes = 5 * sizeof(int32_t);

// The part of `img` inside `r` (an empty rect gives an empty layer).
template <typename T>
Layer<T> crop(const ImageOf<T>& img, const ScreenRect& r, LayerFormat format = LayerFormat::dense);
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
// Copies the layer into dst, which must be transparent inside its rect (a
// sparse layer's empty runs are not written).
template <typename T>
void paste(ImageOf<T>& dst, const Layer<T>& l);

}  // namespace volren
