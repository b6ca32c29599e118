#include "composite/strategies.h"

#include <algorithm>
#include <stdexcept>

#include "composite/layer.h"
#include "core/error.h"

namespace volren {

namespace {

enum Tag { kPart = 1, kGather = 2, kFold = 3, kSwap = 16 };

// Sends a layer and counts it.
class Sender {
 public:
  Sender(Transport& t, CompositeStats* stats) : t_(t), stats_(stats) {}
  void operator()(int to, int tag, const Layer& l) {
    Message m = encode(l);
    if (stats_) {
      stats_->bytes_sent += static_cast<long long>(m.size());
      ++stats_->messages_sent;
    }
    t_.send(to, tag, std::move(m));
  }

 private:
  Transport& t_;
  CompositeStats* stats_;
};

ScreenRect whole(const Image& img) { return {0, 0, img.width, img.height}; }

ScreenRect band(const Image& img, int b, int n) {
  return {0, static_cast<int>(int64_t(img.height) * b / n), img.width, static_cast<int>(int64_t(img.height) * (b + 1) / n)};
}

Image direct_send(Transport& t, const CompositeJob& job, const Blender& k, Sender& send) {
  const int n = t.size(), me = t.rank();
  const Image& mine = *job.image;
  const ScreenRect valid = intersect(job.valid, whole(mine));
  for (int b = 0; b < n; ++b)
    if (b != me) send(b, kPart, crop(mine, intersect(valid, band(mine, b, n))));

  Image acc(mine.width, mine.height);
  ScreenRect filled;
  for (int r : job.front_to_back) {
    const Layer l = r == me ? crop(mine, intersect(valid, band(mine, me, n))) : decode(t.receive(r, kPart));
    composite_behind(acc, l, k);
    filled = bounding(filled, l.rect);
  }
  if (me != 0) {
    send(0, kGather, crop(acc, filled));
    return {};
  }
  for (int b = 1; b < n; ++b) paste(acc, decode(t.receive(b, kGather)));
  return acc;
}

Image binary_swap(Transport& t, const CompositeJob& job, const Blender& k, Sender& send) {
  const int n = t.size(), me = t.rank();
  const auto& order = job.front_to_back;
  const int pos = static_cast<int>(std::find(order.begin(), order.end(), me) - order.begin());
  int p = 1;
  while (p * 2 <= n) p *= 2;
  const int extra = n - p;
  // Virtual position u of the p that swap: folded pairs first, then the rest.
  auto rank_of = [&](int u) { return u < extra ? order[2 * u] : order[u + extra]; };

  Image acc = *job.image;
  ScreenRect valid = intersect(job.valid, whole(acc));
  bool active = true;
  int v = pos - extra;
  if (pos < 2 * extra) {
    if (pos % 2 == 1) {
      send(order[pos - 1], kFold, crop(acc, valid));
      active = false;
    } else {
      const Layer back = decode(t.receive(order[pos + 1], kFold));
      composite_behind(acc, back, k);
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
    send(rank_of(partner), kSwap + stage, crop(acc, intersect(valid, give)));
    const Layer other = decode(t.receive(rank_of(partner), kSwap + stage));
    if (v < partner)
      composite_behind(acc, other, k);
    else
      composite_in_front(acc, other, k);
    valid = bounding(intersect(valid, keep), other.rect);
    region = keep;
  }

  if (me != 0) {
    if (active) send(0, kGather, crop(acc, intersect(valid, region)));
    return {};
  }
  Image out(acc.width, acc.height);
  if (active) paste(out, crop(acc, intersect(valid, region)));
  for (int u = 0; u < p; ++u)
    if (rank_of(u) != 0) paste(out, decode(t.receive(rank_of(u), kGather)));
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

Image composite(CompositeStrategy s, Transport& t, const CompositeJob& job, const Blender& k,
                CompositeStats* stats) {
  std::vector<int> sorted = job.front_to_back;
  std::sort(sorted.begin(), sorted.end());
  for (int r = 0; r < t.size(); ++r)
    if (static_cast<int>(sorted.size()) != t.size() || sorted[r] != r)
      throw std::invalid_argument("composite: the visibility order must name every rank once");
  Sender send(t, stats);
  return s == CompositeStrategy::direct_send ? direct_send(t, job, k, send) : binary_swap(t, job, k, send);
}

}  // namespace volren
