#include "composite/strategies.h"

#include <algorithm>
#include <optional>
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
  template <typename T>
  void send(int to, int tag, Layer<T> l) {
    const auto start = Clock::now();
    count_sent(l.message().size(), l.active_pixels());
    t_.send(to, tag, std::move(l).take_message());  // the layer is its message: no copy
    if (collecting_) stats_->collect_ms += ms_since(start);
  }
  // Sends the part of src inside r: a dense part from where it is (the
  // pixels must not change until finish_sends), a sparse one as runs.
  template <typename T>
  void send_part(int to, int tag, PixelView<const T> src, const ScreenRect& r) {
    const ScreenRect rect = intersect(r, src.rect);
    // (resolved once: with auto, each resolution samples the pixels)
    if (resolve_format(src, rect, format_) == LayerFormat::sparse)
      return send(to, tag, crop(src, rect, LayerFormat::sparse));
    const auto start = Clock::now();
    const size_t row_bytes = size_t(rect.x1 - rect.x0) * 4 * sizeof(T);
    Message header = dense_layer_header(rect);
    count_sent(header.size() + row_bytes * size_t(rect.y1 - rect.y0), rect.pixels());
    const uint8_t* first_row = rect.empty() ? nullptr : reinterpret_cast<const uint8_t*>(src.pixel(rect.x0, rect.y0));
    t_.send_rows(to, tag, std::move(header), first_row, row_bytes, src.stride * 4 * sizeof(T),
                 size_t(rect.y1 - rect.y0));
    if (collecting_) stats_->collect_ms += ms_since(start);
  }
  // Waits until the memory of every send may change (before a canvas goes,
  // or the caller draws the next frame into its image).
  void finish_sends() {
    const auto start = Clock::now();
    t_.finish_sends();
    (collecting_ ? stats_->collect_ms : stats_->transport_ms) += ms_since(start);
  }
  template <typename T>
  Layer<T> receive(int from, int tag) {
    const auto start = Clock::now();
    Layer<T> l(t_.receive(from, tag));  // read where it arrived
    (collecting_ ? stats_->collect_ms : stats_->transport_ms) += ms_since(start);
    return l;
  }
  // Receives a layer for dst's `region`, which holds it: straight into dst
  // when it is the whole region and dense, else pasted. Returns its rect.
  template <typename T>
  ScreenRect receive_into(int from, int tag, PixelView<T> dst, const ScreenRect& region) {
    const auto start = Clock::now();
    const size_t row_bytes = size_t(region.x1 - region.x0) * 4 * sizeof(T), stride = dst.stride * 4 * sizeof(T);
    const size_t rows = region.empty() ? 0 : size_t(region.y1 - region.y0);
    uint8_t* first_row = region.empty() ? nullptr : reinterpret_cast<uint8_t*>(dst.pixel(region.x0, region.y0));
    bool in_place = false;
    Message m = t_.receive_rows(from, tag, kLayerHeaderBytes, first_row, row_bytes, stride, rows, &in_place);
    (collecting_ ? stats_->collect_ms : stats_->transport_ms) += ms_since(start);
    if (in_place && is_dense_header(m, region)) return region;
    // (the size fitted but the layer is another: its bytes back in one message)
    if (in_place) m = packed_rows(std::move(m), first_row, row_bytes, stride, rows);
    const Layer<T> l(std::move(m));
    paste_into(dst, l);
    return l.rect();
  }
  template <typename T, typename Source>
  void behind(PixelView<T> acc, const Source& back, ActiveColumns* active) {
    timed_blend([&] { composite_behind(acc, back, blend_, active); });
  }
  template <typename T, typename Source>
  void in_front(PixelView<T> acc, const Source& front, ActiveColumns* active) {
    timed_blend([&] { composite_in_front(acc, front, blend_, active); });
  }
  template <typename T, typename Source>
  void paste_into(PixelView<T> acc, const Source& s, ActiveColumns* active = nullptr) {
    timed_blend([&] { paste(acc, s, active); });
  }
  template <typename T>
  void pair(PixelView<T> acc, PixelView<const T> front, PixelView<const T> back, ActiveColumns* active) {
    timed_blend([&] { composite_pair(acc, front, back, blend_, active); });
  }
  template <typename T>
  void clear_around(PixelView<T> acc, const ScreenRect& outer, const ScreenRect& inner) {
    timed_blend([&] { volren::clear_around(acc, outer, inner); });
  }
  // From here on, messages are the gather at rank 0.
  void start_collecting() { collecting_ = true; }

 private:
  void count_sent(size_t bytes, long long active_pixels) {
    stats_->bytes_sent += static_cast<long long>(bytes);
    stats_->active_pixels_sent += active_pixels;
    ++stats_->messages_sent;
  }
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

// The pixels a rank composites into, in place: the canvas's pixels inside
// `region` are valid inside `filled` only, and nothing is zero-filled that
// a source is about to cover. A dense first source waits for the second,
// so that the two blend in one pass (out = front over back) rather than a
// copy and a blend.
template <typename T>
class Accumulator {
 public:
  Accumulator(Link& link, PixelView<T> canvas)
      : link_(link), canvas_(canvas), region_(canvas.rect), active_(canvas.rect) {}
  // (An exception does not wait for the in-place sends from this canvas:
  // a peer that failed too may never receive them, and waiting would hang
  // the job that the error is about to abort.)
  Accumulator(const Accumulator&) = delete;
  Accumulator& operator=(const Accumulator&) = delete;
  bool started() const { return started_; }
  const ScreenRect& filled() {
    settle();
    return filled_;
  }
  PixelView<const T> pixels() {
    settle();
    return clip(canvas_, filled_);
  }
  // From now on only `keep` (inside the region) is composited here.
  void narrow(const ScreenRect& keep) {
    settle();
    region_ = intersect(region_, keep);
    filled_ = intersect(filled_, region_);
  }
  // The source (a received layer, or pixels) goes behind, or in front of,
  // what is here.
  void add_behind(Layer<T>&& l) { add(std::move(l), false); }
  void add_in_front(Layer<T>&& l) { add(std::move(l), true); }
  void add_behind(PixelView<const T> v) { add(v, false); }
  // Makes the region's pixels outside `filled` transparent: the final image.
  void finish() {
    settle();
    link_.clear_around(canvas_, region_, filled_);
  }

 private:
  void add(Layer<T>&& l, bool in_front) {
    started_ = true;
    const ScreenRect r = intersect(l.rect(), region_);
    if (!l.sparse() && first_of_a_pair(r)) {
      pending_layer_ = std::move(l);
      pending_ = view_of(*pending_layer_);
      return;
    }
    if (pair_with(l, r, in_front)) return;
    blend(l, r, in_front);
  }
  void add(PixelView<const T> v, bool in_front) {
    started_ = true;
    const ScreenRect r = intersect(v.rect, region_);
    if (first_of_a_pair(r)) {
      pending_ = v;
      return;
    }
    if (pair_with(v, r, in_front)) return;
    blend(v, r, in_front);
  }
  bool first_of_a_pair(const ScreenRect& r) const { return filled_.empty() && !pending_ && !r.empty(); }
  // The waiting source and this one, when they cover the same pixels.
  template <typename Source>
  bool pair_with(const Source& s, const ScreenRect& r, bool in_front) {
    if (!pending_) return false;
    const PixelView<const T> first = clip(*pending_, region_);
    if (is_sparse(s) || r != first.rect) return settle(), false;
    const PixelView<const T> second = clip(dense_view(s), region_);
    link_.pair(clip(canvas_, region_), in_front ? second : first, in_front ? first : second, &active_);
    filled_ = r;
    drop_pending();
    return true;
  }
  static bool is_sparse(const Layer<T>& l) { return l.sparse(); }
  static bool is_sparse(const PixelView<const T>&) { return false; }
  static PixelView<const T> dense_view(const Layer<T>& l) { return view_of(l); }
  static PixelView<const T> dense_view(const PixelView<const T>& v) { return v; }
  // Copies a waiting source into the canvas.
  void settle() {
    if (!pending_) return;
    const PixelView<const T> first = *pending_;
    pending_.reset();
    blend(first, intersect(first.rect, region_), false);
    pending_layer_.reset();  // (after the copy: the pixels are its)
  }
  void drop_pending() {
    pending_.reset();
    pending_layer_.reset();
  }
  template <typename Source>
  void blend(const Source& s, const ScreenRect& r, bool in_front) {
    if (r.empty()) return;
    const PixelView<T> target = clip(canvas_, region_);
    if (filled_.empty()) {
      link_.paste_into(target, s, &active_);
    } else {
      const ScreenRect grown = bounding(filled_, r);
      link_.clear_around(target, grown, filled_);
      if (in_front)
        link_.in_front(target, s, &active_);
      else
        link_.behind(target, s, &active_);
    }
    filled_ = bounding(filled_, r);
  }
  Link& link_;
  PixelView<T> canvas_;
  ScreenRect region_, filled_;
  ActiveColumns active_;  // of the canvas's rows, inside filled_
  bool started_ = false;
  std::optional<PixelView<const T>> pending_;  // the first source, while it waits
  std::optional<Layer<T>> pending_layer_;      // what it points into, when it was received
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

// A rank that holds the finished pixels of its region.
struct Holder {
  int rank;
  ScreenRect region;
};

// Rank 0 collects every holder's region into its canvas, whose own region
// (if it holds one) is already in place; the holders' regions tile the image.
template <typename T>
ImageOf<T> gather_regions(Transport& t, Link& link, ImageOf<T>& canvas, Accumulator<T>& acc,
                          const std::vector<Holder>& holders) {
  // The strategy's own sends end first, so that waiting for them counts as
  // transport, not as the gather.
  link.finish_sends();
  link.start_collecting();
  const int me = t.rank();
  const bool holds = std::any_of(holders.begin(), holders.end(), [&](const Holder& h) { return h.rank == me; });
  if (me != 0) {
    if (holds) link.send_part(0, kGather, acc.pixels(), acc.filled());
    link.finish_sends();
    return {};
  }
  for (const Holder& h : holders) {  // (the sends from the canvas they fill have ended)
    if (h.rank == 0) {
      acc.finish();
      continue;
    }
    const ScreenRect got = link.receive_into(h.rank, kGather, view_of(canvas), h.region);
    link.clear_around(view_of(canvas), h.region, intersect(got, h.region));
  }
  link.finish_sends();
  return std::move(canvas);
}

// Each rank blends a band of rows from every rank, front to back; rank 0
// blends its band straight into the final image.
template <typename T>
ImageOf<T> direct_send(Transport& t, const CompositeJob<T>& job, Link& link, const CompositeStrategy&) {
  const int n = t.size(), me = t.rank();
  const PixelView<const T> mine = view_of(*job.image);
  const ScreenRect valid = intersect(job.valid, mine.rect);
  for (int b = 0; b < n; ++b)
    if (b != me) link.send_part(b, kPart, mine, intersect(valid, rows_of(mine.rect, b, n)));

  const ScreenRect band = rows_of(mine.rect, me, n);
  ImageOf<T> out = me == 0 ? ImageOf<T>::uninitialized(mine.rect.x1, mine.rect.y1) : ImageOf<T>{};
  ImageOf<T> band_pixels = me == 0 ? ImageOf<T>{} : ImageOf<T>::uninitialized(band.x1 - band.x0, band.y1 - band.y0);
  Accumulator<T> acc(link, me == 0 ? clip(view_of(out), band) : PixelView<T>{band_pixels.rgba.data(), size_t(band.x1 - band.x0), band});
  for (int r : job.front_to_back) {
    if (r == me)
      acc.add_behind(clip(mine, intersect(valid, band)));
    else
      acc.add_behind(link.receive<T>(r, kPart));
  }
  std::vector<Holder> holders;
  for (int b = 0; b < n; ++b) holders.push_back({b, rows_of(mine.rect, b, n)});
  return gather_regions(t, link, out, acc, holders);
}

// The half of `region` that virtual position v keeps at the stage of `bit`.
ScreenRect kept_half(const ScreenRect& region, int v, int bit) {
  const int mid = (region.y0 + region.y1) / 2;
  return (v & bit) ? ScreenRect{region.x0, mid, region.x1, region.y1} : ScreenRect{region.x0, region.y0, region.x1, mid};
}
ScreenRect given_half(const ScreenRect& region, int v, int bit) { return kept_half(region, v ^ bit, bit); }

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

  const PixelView<const T> mine = clip(view_of(*job.image), job.valid);
  ImageOf<T> canvas = ImageOf<T>::uninitialized(job.image->width, job.image->height);  // rank 0's: the result
  Accumulator<T> acc(link, view_of(canvas));
  // This rank's pixels: its own image until the first blend.
  auto current = [&] { return acc.started() ? acc.pixels() : mine; };
  bool active = true;
  int v = pos - extra;
  if (pos < 2 * extra) {
    if (pos % 2 == 1) {
      link.send_part(order[pos - 1], kFold, mine, mine.rect);
      active = false;
    } else {
      acc.add_behind(mine);
      acc.add_behind(link.receive<T>(order[pos + 1], kFold));
      v = pos / 2;
    }
  }

  ScreenRect region = whole(*job.image);
  for (int bit = 1, stage = 0; active && bit < p; bit <<= 1, ++stage) {
    const int partner = v ^ bit;
    const ScreenRect keep = kept_half(region, v, bit);
    link.send_part(rank_of(partner), kSwap + stage, current(), given_half(region, v, bit));
    Layer<T> other = link.receive<T>(rank_of(partner), kSwap + stage);
    acc.narrow(keep);
    if (!acc.started()) acc.add_behind(mine);
    if (v < partner)
      acc.add_behind(std::move(other));
    else
      acc.add_in_front(std::move(other));
    region = keep;
  }
  if (active && !acc.started()) acc.add_behind(mine);  // one rank: nothing to swap

  std::vector<Holder> holders;  // the ranks that swapped (the others folded into them)
  for (int u = 0; u < p; ++u) {
    ScreenRect r = whole(*job.image);
    for (int bit = 1; bit < p; bit <<= 1) r = kept_half(r, u, bit);
    holders.push_back({rank_of(u), r});
  }
  return gather_regions(t, link, canvas, acc, holders);
}

// Radix-k (Peterka et al., SC09): rounds of groups of k_i ranks, adjacent in
// the visibility order (position digits, the first round's the lowest).
// Each group cuts its region into k_i bands of rows; each member blends its
// band from every member in order and sends the others theirs.
struct RadixRound {
  int k, digit, stride;
};
std::vector<RadixRound> radix_plan(int pos, int n, int radix) {
  std::vector<RadixRound> plan;
  int stride = 1;  // position distance between members of this round's groups
  for (int k : radix_rounds(n, radix)) {
    plan.push_back({k, (pos / stride) % k, stride});
    stride *= k;
  }
  return plan;
}

template <typename T>
ImageOf<T> radix_k(Transport& t, const CompositeJob<T>& job, Link& link, const CompositeStrategy& s) {
  const int n = t.size(), me = t.rank();
  const auto& order = job.front_to_back;
  const int pos = position_of(me, order);
  const std::vector<RadixRound> plan = radix_plan(pos, n, s.radix);
  // One round of all N ranks is direct send's schedule: its code gives the
  // other ranks band-sized buffers and rank 0 band 0 of the final image.
  if (plan.size() == 1 && plan[0].k == n) return direct_send(t, job, link, s);
  const PixelView<const T> mine = clip(view_of(*job.image), job.valid);
  ImageOf<T> canvas = ImageOf<T>::uninitialized(job.image->width, job.image->height);  // rank 0's: the result
  Accumulator<T> acc(link, view_of(canvas));
  ScreenRect region = whole(*job.image);
  for (size_t round = 0; round < plan.size(); ++round) {
    const auto [k, digit, stride] = plan[round];
    const int tag = kRadix + static_cast<int>(round);
    auto member = [&, digit = digit, stride = stride](int m) {
      return order[static_cast<size_t>(pos + (m - digit) * stride)];
    };
    const PixelView<const T> current = acc.started() ? acc.pixels() : mine;
    for (int m = 0; m < k; ++m)
      if (m != digit) link.send_part(member(m), tag, current, rows_of(region, m, k));
    region = rows_of(region, digit, k);
    acc.narrow(region);
    if (!acc.started()) acc.add_behind(mine);
    // Those behind, nearest first, then those in front, nearest first.
    for (int m = digit + 1; m < k; ++m) acc.add_behind(link.receive<T>(member(m), tag));
    for (int m = digit - 1; m >= 0; --m) acc.add_in_front(link.receive<T>(member(m), tag));
  }
  if (!acc.started()) acc.add_behind(mine);  // one rank

  std::vector<Holder> holders;
  for (int r = 0; r < n; ++r) {
    ScreenRect h = whole(*job.image);
    for (const RadixRound& round : radix_plan(position_of(r, order), n, s.radix)) h = rows_of(h, round.digit, round.k);
    holders.push_back({r, h});
  }
  return gather_regions(t, link, canvas, acc, holders);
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
