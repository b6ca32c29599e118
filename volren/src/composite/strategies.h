// strategies.h - sort-last compositing strategies behind one interface.
//
// Each rank holds a full-viewport premultiplied image of its brick, with the
// rectangle where it can be non-transparent; the ranks' visibility order
// comes from the camera. Every strategy returns the over-composite of all
// ranks, front to back, at rank 0. Only non-empty rectangles travel. A
// strategy knows nothing of how the pixels were rendered.
#pragma once

#include <string>
#include <vector>

#include "composite/layer.h"
#include "composite/over_kernels.h"
#include "composite/transport.h"
#include "core/image.h"

namespace volren {

// direct send: the image is cut into one band of rows per rank; each rank
//   composites its band from every rank in visibility order.
// binary swap: log2(P) exchanges of halves between partners; with N not a
//   power of two the first 2(N-P) ranks in visibility order fold in pairs.
enum class CompositeStrategy { direct_send, binary_swap };

CompositeStrategy parse_composite_strategy(const std::string& s);  // direct|bswap; throws InputError
const char* composite_strategy_name(CompositeStrategy s);

// T: float, or uint8_t for 8-bit compositing (a quarter of the bytes).
template <typename T>
struct CompositeJob {
  const ImageOf<T>* image = nullptr;  // this rank's image, the full viewport
  ScreenRect valid;               // pixels outside it are transparent
  std::vector<int> front_to_back; // every rank once, nearest first
};

// One rank's share of one composite (the seed thesis's Table 9.1 columns).
struct CompositeStats {
  long long bytes_sent = 0;
  int messages_sent = 0;
  double transport_ms = 0;  // waiting for and receiving the exchanged pieces
  double blend_ms = 0;      // the over kernels
  double collect_ms = 0;    // the final gather at rank 0 (and the sends to it)
};

// Collective: every rank of `t` calls it with the same order. Returns the
// image at rank 0 and an empty image elsewhere.
template <typename T>
ImageOf<T> composite(CompositeStrategy s, Transport& t, const CompositeJob<T>& job, const Blender& blend,
                     CompositeStats* stats = nullptr);

}  // namespace volren
