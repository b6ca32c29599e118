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

// A strategy as the command line names it (--composite, --radix). The
// strategies themselves are one table in strategies.cpp: a new one is a
// function and a row there.
struct CompositeStrategy {
  std::string name = "direct";
  int radix = 0;  // radixk: the largest group of a round; 0 chooses per rank count
  bool operator==(const CompositeStrategy&) const = default;
};

struct CompositeStrategyInfo {
  const char* name;     // --composite NAME
  const char* summary;  // one line for --help
};
// Every strategy, in the table's order.
std::vector<CompositeStrategyInfo> composite_strategies();

// Throws InputError for an unknown name, or a radix below 2 or without radixk.
CompositeStrategy parse_composite_strategy(const std::string& name, int radix = 0);
const char* composite_strategy_name(const CompositeStrategy& s);

// Radix-k's rounds for n ranks: group sizes whose product is n, each the
// largest factor left that is at most k (a prime above k stays whole). k = 0
// takes IceT's default of 8. {n} is direct send; {2, 2, ...} binary swap.
std::vector<int> radix_rounds(int n, int k);
// IceT's default k (Peterka et al., SC09: 8 was best or near it).
constexpr int kDefaultRadix = 8;

// T: float, or uint8_t for 8-bit compositing (a quarter of the bytes).
template <typename T>
struct CompositeJob {
  const ImageOf<T>* image = nullptr;  // this rank's image, the full viewport
  ScreenRect valid;               // pixels outside it are transparent
  std::vector<int> front_to_back; // every rank once, nearest first
  LayerFormat format = LayerFormat::dense;  // how layers travel (the same bits either way)
};

// One rank's share of one composite (the seed thesis's Table 9.1 columns).
struct CompositeStats {
  long long bytes_sent = 0;
  long long active_pixels_sent = 0;  // the pixels those bytes carry (sparse layers: only the active ones)
  int messages_sent = 0;
  double transport_ms = 0;  // waiting for and receiving the exchanged pieces
  double blend_ms = 0;      // the over kernels
  double collect_ms = 0;    // the final gather at rank 0 (and the sends to it)
};

// Collective: every rank of `t` calls it with the same order. Returns the
// image at rank 0 and an empty image elsewhere.
template <typename T>
ImageOf<T> composite(const CompositeStrategy& s, Transport& t, const CompositeJob<T>& job, const Blender& blend,
                     CompositeStats* stats = nullptr);

}  // namespace volren
