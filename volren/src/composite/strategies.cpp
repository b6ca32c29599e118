#include "composite/strategies.h"

#include <algorithm>
#include <stdexcept>

#include "composite/layer.h"
#include "core/error.h"
#include "core/timing.h"

namespace volren {

namespace {

enum Tag { kPart = 1, kGather = 2, kFold = 3, kSwap = 16 };

// The strategies' one way to talk and blend: counts bytes, and times
// transport, blending and the final collection separately.
class Link {
 public:
  Link(Transport& t, const Blender& blend, CompositeStats* stats) : t_(t), blend_(blend), stats_(stats ? stats : &own_) {}
  template <typename T>
  void send(int to, int tag, const Layer<T>& l) {
    const auto start = Clock::now();
    Message m = encode(l);
    stats_->bytes_sent += static_cast<long long>(m.size());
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
  CompositeStats own_;
  CompositeStats* stats_;
  bool collecting_ = false;
};

template <typename T>
ScreenRect whole(const ImageOf<T>& img) { return {0, 0, img.width, img.height}; }

template <typename T>
ScreenRect band(const ImageOf<T>& img, int b, int n) {
  return {0, static_cast<int>(int64_t(img.height) * b / n), img.width, static_cast<int>(int64_t(img.height) * (b + 1) / n)};
}

template <typename T>
ImageOf<T> direct_send(Transport& t, const CompositeJob<T>& job, Link& link) {
  const int n = t.size(), me = t.rank();
  const ImageOf<T>& mine = *job.image;
  const ScreenRect valid = intersect(job.valid, whole(mine));
  for (int b = 0; b < n; ++b)
    if (b != me) link.send(b, kPart, crop(mine, intersect(valid, band(mine, b, n))));

  ImageOf<T> acc(mine.width, mine.height);
  ScreenRect filled;
  for (int r : job.front_to_back) {
    const Layer<T> l = r == me ? crop(mine, intersect(valid, band(mine, me, n))) : link.receive<T>(r, kPart);
    link.behind(acc, l);
    filled = bounding(filled, l.rect);
  }
  link.start_collecting();
  if (me != 0) {
    link.send(0, kGather, crop(acc, filled));
    return {};
  }
  for (int b = 1; b < n; ++b) paste(acc, link.receive<T>(b, kGather));
  return acc;
}

template <typename T>
ImageOf<T> binary_swap(Transport& t, const CompositeJob<T>& job, Link& link) {
  const int n = t.size(), me = t.rank();
  const auto& order = job.front_to_back;
  const int pos = static_cast<int>(std::find(order.begin(), order.end(), me) - order.begin());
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
      link.send(order[pos - 1], kFold, crop(acc, valid));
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
    link.send(rank_of(partner), kSwap + stage, crop(acc, intersect(valid, give)));
    const Layer<T> other = link.receive<T>(rank_of(partner), kSwap + stage);
    if (v < partner)
      link.behind(acc, other);
    else
      link.in_front(acc, other);
    valid = bounding(intersect(valid, keep), other.rect);
    region = keep;
  }

  link.start_collecting();
  if (me != 0) {
    if (active) link.send(0, kGather, crop(acc, intersect(valid, region)));
    return {};
  }
  ImageOf<T> out(acc.width, acc.height);
  if (active) paste(out, crop(acc, intersect(valid, region)));
  for (int u = 0; u < p; ++u)
    if (rank_of(u) != 0) paste(out, link.receive<T>(rank_of(u), kGather));
  return out;
}

}  // namespace

CompositeStrategy parse_composite_strategy(const std::string& s) {
  if (s == "direct") return CompositeStrategy::direct_send;
  if (s == "bswap") return CompositeStrategy::binary_swap;
  throw InputError("--composite", "unknown strategy '" + s + "' (expected direct, bswap)");
}

const char* composite_strategy_name(CompositeStrategy s) {
  return s == CompositeStrategy::direct_send ? "direct" : "bswap";
}

template <typename T>
ImageOf<T> composite(CompositeStrategy s, Transport& t, const CompositeJob<T>& job, const Blender& k,
                     CompositeStats* stats) {
  std::vector<int> sorted = job.front_to_back;
  std::sort(sorted.begin(), sorted.end());
  for (int r = 0; r < t.size(); ++r)
    if (static_cast<int>(sorted.size()) != t.size() || sorted[r] != r)
      throw std::invalid_argument("composite: the visibility order must name every rank once");
  Link link(t, k, stats);
  return s == CompositeStrategy::direct_send ? direct_send(t, job, link) : binary_swap(t, job, link);
}

template Image composite(CompositeStrategy, Transport&, const CompositeJob<float>&, const Blender&, CompositeStats*);
template Image8 composite(CompositeStrategy, Transport&, const CompositeJob<uint8_t>&, const Blender&,
                          CompositeStats*);

}  // namespace volren
