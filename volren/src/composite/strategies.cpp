#include "composite/strategies.h"

#include <algorithm>
#include <stdexcept>

#include "composite/layer.h"
#include "core/error.h"
#include "core/timing.h"

namespace volren {

namespace {

enum Tag { kPart = 1, kGather = 2, kFold = 3, kSwap = 16, kRadix = 64 };

// The strategies' one way to talk and blend: counts bytes, and times
// transport, blending and the final collection separately.
class Link {
 public:
  Link(Transport& t, const Blender& blend, LayerFormat format, CompositeStats* stats)
      : t_(t), blend_(blend), format_(format), stats_(stats ? stats : &own_) {}
  // The part of img inside r, in the format layers travel in.
  template <typename T>
  Layer<T> layer(const ImageOf<T>& img, const ScreenRect& r) const { return crop(img, r, format_); }
  template <typename T>
  void send(int to, int tag, const Layer<T>& l) {
    const auto start = Clock::now();
    Message m = encode(l);
    stats_->bytes_sent += static_cast<long long>(m.size());
    stats_->active_pixels_sent += l.active_pixels();
    ++stats_->messages_sent;
    t_.send(to, tag, std::move(m));
    if (collecting_) stats_->collect_ms += ms_since(start);
  }
  template <typename T>
  Layer<T> receive(int from, int tag) {
    const auto start = Clock::now();
    Layer<T> l = decode<T>(t_.receive(from, tag));
    (collecting_ ? stats_->collect_ms : stats_->transport_ms) += ms_since(start);
    return l;
  }
  template <typename T>
  void behind(ImageOf<T>& acc, const Layer<T>& back) { timed_blend([&] { composite_behind(acc, back, blend_); }); }
  template <typename T>
  void in_front(ImageOf<T>& acc, const Layer<T>& front) { timed_blend([&] { composite_in_front(acc, front, blend_); }); }
  // From here on, messages are the gather at rank 0.
  void start_collecting() { collecting_ = true; }

 private:
  template <typename F>
  void timed_blend(F f) {
    const auto start = Clock::now();
    f();
    stats_->blend_ms += ms_since(start);
  }
  Transport& t_;
  Blender blend_;
  LayerFormat format_;
  CompositeStats own_;
  CompositeStats* stats_;
  bool collecting_ = false;
};

template <typename T>
ScreenRect whole(const ImageOf<T>& img) { return {0, 0, img.width, img.height}; }

// Where `me` stands in the visibility order.
int position_of(int me, const std::vector<int>& order) {
  return static_cast<int>(std::find(order.begin(), order.end(), me) - order.begin());
}

// Rows [b/n, (b+1)/n) of `r`.
ScreenRect rows_of(const ScreenRect& r, int b, int n) {
  const int64_t h = r.y1 - r.y0;
  return {r.x0, r.y0 + static_cast<int>(h * b / n), r.x1, r.y0 + static_cast<int>(h * (b + 1) / n)};
}

// The ranks in `holders` each hold the finished pixels of their `region`
// (those outside `valid` are transparent); rank 0 collects them into one image.
template <typename T>
ImageOf<T> gather_regions(Transport& t, Link& link, const ImageOf<T>& acc, const ScreenRect& region,
                          const ScreenRect& valid, const std::vector<int>& holders) {
  link.start_collecting();
  const int me = t.rank();
  const bool holds = std::find(holders.begin(), holders.end(), me) != holders.end();
  if (me != 0) {
    if (holds) link.send(0, kGather, link.layer(acc, intersect(valid, region)));
    return {};
  }
  ImageOf<T> out(acc.width, acc.height);
  if (holds) paste(out, link.layer(acc, intersect(valid, region)));
  for (int r : holders)
    if (r != 0) paste(out, link.receive<T>(r, kGather));
  return out;
}

template <typename T>
ImageOf<T> direct_send(Transport& t, const CompositeJob<T>& job, Link& link, const CompositeStrategy&) {
  const int n = t.size(), me = t.rank();
  const ImageOf<T>& mine = *job.image;
  const ScreenRect valid = intersect(job.valid, whole(mine));
  for (int b = 0; b < n; ++b)
    if (b != me) link.send(b, kPart, link.layer(mine, intersect(valid, rows_of(whole(mine), b, n))));

  ImageOf<T> acc(mine.width, mine.height);
  ScreenRect filled;
  for (int r : job.front_to_back) {
    const Layer<T> l = r == me ? link.layer(mine, intersect(valid, rows_of(whole(mine), me, n))) : link.receive<T>(r, kPart);
    link.behind(acc, l);
    filled = bounding(filled, l.rect);
  }
  link.start_collecting();
  if (me != 0) {
    link.send(0, kGather, link.layer(acc, filled));
    return {};
  }
  for (int b = 1; b < n; ++b) paste(acc, link.receive<T>(b, kGather));
  return acc;
}

template <typename T>
ImageOf<T> binary_swap(Transport& t, const CompositeJob<T>& job, Link& link, const CompositeStrategy&) {
  const int n = t.size(), me = t.rank();
  const auto& order = job.front_to_back;
  const int pos = position_of(me, order);
  int p = 1;
  while (p * 2 <= n) p *= 2;
  const int extra = n - p;
  // Virtual position u of the p that swap: folded pairs first, then the rest.
  auto rank_of = [&](int u) { return u < extra ? order[2 * u] : order[u + extra]; };

  ImageOf<T> acc = *job.image;
  ScreenRect valid = intersect(job.valid, whole(acc));
  bool active = true;
  int v = pos - extra;
  if (pos < 2 * extra) {
    if (pos % 2 == 1) {
      link.send(order[pos - 1], kFold, link.layer(acc, valid));
      active = false;
    } else {
      const Layer<T> back = link.receive<T>(order[pos + 1], kFold);
      link.behind(acc, back);
      valid = bounding(valid, back.rect);
      v = pos / 2;
    }
  }

  ScreenRect region = whole(acc);
  for (int bit = 1, stage = 0; active && bit < p; bit <<= 1, ++stage) {
    const int partner = v ^ bit;
    const int mid = (region.y0 + region.y1) / 2;
    const ScreenRect lower{region.x0, region.y0, region.x1, mid}, upper{region.x0, mid, region.x1, region.y1};
    const ScreenRect keep = (v & bit) ? upper : lower, give = (v & bit) ? lower : upper;
    link.send(rank_of(partner), kSwap + stage, link.layer(acc, intersect(valid, give)));
    const Layer<T> other = link.receive<T>(rank_of(partner), kSwap + stage);
    if (v < partner)
      link.behind(acc, other);
    else
      link.in_front(acc, other);
    valid = bounding(intersect(valid, keep), other.rect);
    region = keep;
  }

  std::vector<int> holders;  // the ranks that swapped (the others folded into them)
  for (int u = 0; u < p; ++u) holders.push_back(rank_of(u));
  return gather_regions(t, link, acc, region, valid, holders);
}

// Radix-k (Peterka et al., SC09): rounds of groups of k_i ranks, adjacent in
// the visibility order (position digits, the first round's the lowest).
// Each group cuts its region into k_i bands of rows; each member blends its
// band from every member in order and sends the others theirs.
template <typename T>
ImageOf<T> radix_k(Transport& t, const CompositeJob<T>& job, Link& link, const CompositeStrategy& s) {
  const int n = t.size(), me = t.rank();
  const auto& order = job.front_to_back;
  const int pos = position_of(me, order);
  ImageOf<T> acc = *job.image;
  ScreenRect valid = intersect(job.valid, whole(acc)), region = whole(acc);
  const std::vector<int> rounds = radix_rounds(n, s.radix);
  int stride = 1;  // position distance between members of this round's groups
  for (size_t round = 0; round < rounds.size(); ++round) {
    const int k = rounds[round], digit = (pos / stride) % k, tag = kRadix + static_cast<int>(round);
    auto member = [&](int m) { return order[static_cast<size_t>(pos + (m - digit) * stride)]; };
    for (int m = 0; m < k; ++m)
      if (m != digit) link.send(member(m), tag, link.layer(acc, intersect(valid, rows_of(region, m, k))));
    const ScreenRect keep = rows_of(region, digit, k);
    ScreenRect filled = intersect(valid, keep);
    // Those behind, nearest first, then those in front, nearest first.
    for (int m = digit + 1; m < k; ++m) {
      const Layer<T> back = link.receive<T>(member(m), tag);
      link.behind(acc, back);
      filled = bounding(filled, back.rect);
    }
    for (int m = digit - 1; m >= 0; --m) {
      const Layer<T> front = link.receive<T>(member(m), tag);
      link.in_front(acc, front);
      filled = bounding(filled, front.rect);
    }
    valid = filled;
    region = keep;
    stride *= k;
  }
  std::vector<int> holders(static_cast<size_t>(n));
  for (int r = 0; r < n; ++r) holders[static_cast<size_t>(r)] = r;
  return gather_regions(t, link, acc, region, valid, holders);
}

template <typename T>
using StrategyFunction = ImageOf<T> (*)(Transport&, const CompositeJob<T>&, Link&, const CompositeStrategy&);

// The strategies (IceT's select.c keeps such a table): name, summary, and
// the function for each pixel type.
struct StrategyEntry {
  CompositeStrategyInfo info;
  StrategyFunction<float> rgba32f;
  StrategyFunction<uint8_t> rgba8;
};

const StrategyEntry kStrategies[] = {
    {{"direct", "direct send: a band of rows per rank, blended there from every rank"},
     direct_send<float>, direct_send<uint8_t>},
    {{"bswap", "binary swap: log2 N rounds of halves between pairs (the first ranks fold in pairs "
               "when N is not a power of two)"},
     binary_swap<float>, binary_swap<uint8_t>},
    {{"radixk", "radix-k: rounds of groups of up to k ranks (--radix, default 8), each splitting its "
                "region k ways"},
     radix_k<float>, radix_k<uint8_t>},
};

const StrategyEntry* find_strategy(const std::string& name) {
  for (const StrategyEntry& e : kStrategies)
    if (name == e.info.name) return &e;
  return nullptr;
}

StrategyFunction<float> function_of(const StrategyEntry& e, const float*) { return e.rgba32f; }
StrategyFunction<uint8_t> function_of(const StrategyEntry& e, const uint8_t*) { return e.rgba8; }

}  // namespace

std::vector<CompositeStrategyInfo> composite_strategies() {
  std::vector<CompositeStrategyInfo> out;
  for (const StrategyEntry& e : kStrategies) out.push_back(e.info);
  return out;
}

CompositeStrategy parse_composite_strategy(const std::string& name, int radix) {
  if (!find_strategy(name)) {
    std::string names;
    for (const StrategyEntry& e : kStrategies) names += std::string(names.empty() ? "" : ", ") + e.info.name;
    throw InputError("--composite", "unknown strategy '" + name + "' (expected " + names + ")");
  }
  if (radix != 0 && name != "radixk") throw InputError("--radix", "only with --composite radixk");
  if (radix != 0 && radix < 2) throw InputError("--radix", "expected 2 or more ranks per group");
  return {name, radix};
}

const char* composite_strategy_name(const CompositeStrategy& s) { return s.name.c_str(); }

std::vector<int> radix_rounds(int n, int k) {
  if (k == 0) k = kDefaultRadix;
  std::vector<int> rounds;
  for (int left = n; left > 1;) {
    int f = std::min(k, left);
    while (left % f != 0) --f;
    if (f == 1)  // no factor up to k: the smallest prime factor, above k
      for (f = k + 1; left % f != 0; ++f) {}
    rounds.push_back(f);
    left /= f;
  }
  return rounds;
}

template <typename T>
ImageOf<T> composite(const CompositeStrategy& s, Transport& t, const CompositeJob<T>& job, const Blender& k,
                     CompositeStats* stats) {
  std::vector<int> sorted = job.front_to_back;
  std::sort(sorted.begin(), sorted.end());
  for (int r = 0; r < t.size(); ++r)
    if (static_cast<int>(sorted.size()) != t.size() || sorted[r] != r)
      throw std::invalid_argument("composite: the visibility order must name every rank once");
  const StrategyEntry* e = find_strategy(s.name);
  if (!e) throw std::invalid_argument("composite: unknown strategy " + s.name);
  Link link(t, k, job.format, stats);
  return function_of(*e, static_cast<const T*>(nullptr))(t, job, link, s);
}

template Image composite(const CompositeStrategy&, Transport&, const CompositeJob<float>&, const Blender&, CompositeStats*);
template Image8 composite(const CompositeStrategy&, Transport&, const CompositeJob<uint8_t>&, const Blender&,
                          CompositeStats*);

}  // namespace volren
