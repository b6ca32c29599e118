#include "render/target_error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "composite/over_kernels.h"

namespace volren {

namespace {

// Half floats keep 10 of a float's 23 fraction bits from 2^-14 up; below,
// a fixed step of 2^-24 (the subnormals).
constexpr float kHalfNormalMin = 0x1p-14f;
constexpr uint32_t kDroppedBits = (1u << 13) - 1;

uint32_t bits_of(float x) {
  uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

float float_of(uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

}  // namespace

float round_to_half(float x) {
  if (x == 0 || !std::isfinite(x)) return x;
  if (std::abs(x) < kHalfNormalMin) return std::nearbyint(x * 0x1p24f) * 0x1p-24f;
  const uint32_t b = bits_of(x);
  // Ties to even: half of the dropped bits' range, less one unless the kept
  // last bit is odd; a carry into the exponent is the right result.
  return float_of((b + (kDroppedBits >> 1) + ((b >> 13) & 1)) & ~kDroppedBits);
}

float truncate_to_half(float x) {
  if (x == 0 || !std::isfinite(x)) return x;
  if (std::abs(x) < kHalfNormalMin) return std::trunc(x * 0x1p24f) * 0x1p-24f;
  return float_of(bits_of(x) & ~kDroppedBits);
}

namespace {

// One table entry's ray: the premultiplied sample of every slice.
struct Sample {
  double s[4];
};

uint32_t to_unorm8(double x) { return static_cast<uint32_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255)); }

// The exact value of a channel after k slices: s (1 - (1 - a)^k) / a.
double exact_after(double s, double a, int k) {
  return a >= 1 ? s : s * -std::expm1(k * std::log1p(-a)) / a;
}

// Runs a target's recurrence (`step` maps the channels after k - 1 slices
// to those after k) against the exact values, for 1..max_slices slices, and
// returns the largest difference in 1/255 and where. The exact values follow
// the same recurrence in double precision. Once the target's channels stop
// changing (a stall, or the limit) only the exact ones move, monotonically,
// so the last two slice counts are the only ones left to check.
template <typename Channels, typename Step, typename ToLsb>
TargetErrorPrediction run(const Sample& smp, int max_slices, Channels d, Step step, ToLsb lsb) {
  TargetErrorPrediction p;
  std::array<double, 4> exact{0, 0, 0, 0};
  auto check = [&](int k) {
    for (int c = 0; c < 4; ++c) {
      const double e = std::abs(lsb(d[c]) - exact[c] * 255);
      if (e > p.lsb) p.lsb = e, p.slices = k;
      if (k >= max_slices - 1) p.longest_lsb = std::max(p.longest_lsb, e);
    }
  };
  auto exact_at = [&](int k) {
    for (int c = 0; c < 4; ++c) exact[c] = exact_after(smp.s[c], smp.s[3], k);
  };
  const double keep = 1 - smp.s[3];
  for (int k = 1; k <= max_slices; ++k) {
    const Channels before = d;
    step(d);
    if (d == before && k > 1) {
      if (max_slices - 1 > k) exact_at(max_slices - 1), check(max_slices - 1);
      exact_at(max_slices), check(max_slices);
      break;
    }
    for (int c = 0; c < 4; ++c) exact[c] = smp.s[c] + keep * exact[c];
    check(k);
  }
  return p;
}

// x / 255 rounded as an exact unorm8 blender does, and as llvmpipe does
// (which rounds some halves down: 48323 / 255 = 189.5 gives 189).
uint32_t div255_exact(uint32_t x) { return div255(x); }
uint32_t div255_llvmpipe(uint32_t x) { return (x + (x >> 8) + 128) >> 8; }

// rgba8: the sample rounded to 1/255, then each blend rounded by `divide`,
// saturating at 255.
template <typename Divide>
TargetErrorPrediction run_rgba8(const Sample& smp, int max_slices, Divide divide) {
  std::array<uint32_t, 4> s8;
  for (int c = 0; c < 4; ++c) s8[c] = to_unorm8(smp.s[c]);
  const uint32_t keep = 255 - s8[3];  // what a slice leaves of what is behind it, in 1/255
  return run(smp, max_slices, std::array<uint32_t, 4>{0, 0, 0, 0},
             [&](std::array<uint32_t, 4>& d) {
               for (int c = 0; c < 4; ++c) d[c] = std::min<uint32_t>(255, s8[c] + divide(d[c] * keep));
             },
             [](uint32_t v) { return double(v); });
}

// The larger of two predictions, field by field: the driver's rounding is
// not known here, so each known one is run.
TargetErrorPrediction larger(const TargetErrorPrediction& a, const TargetErrorPrediction& b) {
  TargetErrorPrediction p = a.lsb >= b.lsb ? a : b;
  p.longest_lsb = std::max(a.longest_lsb, b.longest_lsb);
  return p;
}

TargetErrorPrediction run_rgba8(const Sample& smp, int max_slices) {
  return larger(run_rgba8(smp, max_slices, div255_exact), run_rgba8(smp, max_slices, div255_llvmpipe));
}

// rgba16f: the blend computed in float from half-float operands (the stored
// sample and destination), its result rounded to a half float by `to_half`.
// The GL asks for round to nearest; llvmpipe truncates what it stores, which
// biases every slice the same way. The blend factor 1 - a is not stored, so
// it is not rounded, nor is the product before the sum: a model that rounds
// them too (as an earlier one did) falls below llvmpipe's error by up to
// 2.5 times on short faint slabs (alpha 8/255, 9 slices: 0.021/255 against
// 0.051/255 measured).
template <typename ToHalf>
TargetErrorPrediction run_rgba16f(const Sample& smp, int max_slices, ToHalf to_half) {
  std::array<float, 4> s;
  for (int c = 0; c < 4; ++c) s[c] = to_half(static_cast<float>(smp.s[c]));
  const float keep = 1 - s[3];
  return run(smp, max_slices, std::array<float, 4>{0, 0, 0, 0},
             [&](std::array<float, 4>& d) {
               for (int c = 0; c < 4; ++c) d[c] = to_half(s[c] + keep * d[c]);
             },
             [](float v) { return double(v) * 255; });
}

TargetErrorPrediction run_rgba16f(const Sample& smp, int max_slices) {
  return larger(run_rgba16f(smp, max_slices, round_to_half), run_rgba16f(smp, max_slices, truncate_to_half));
}

}  // namespace

TargetErrorPrediction predict_target_error(const std::vector<float>& table, Target target, int max_slices) {
  if (table.size() < 8 || table.size() % 4 != 0) throw std::invalid_argument("predict_target_error: table size");
  TargetErrorPrediction worst;
  if (target == Target::rgba32f || max_slices < 1) return worst;
  const size_t entries = table.size() / 4;
  for (size_t i = 0; i < entries; ++i) {
    const float* e = &table[i * 4];
    if (e[3] <= 0) continue;  // nothing is drawn
    if (i > 0 && std::equal(e, e + 4, e - 4)) continue;  // the same ray as the entry before
    const Sample smp{{double(e[0]) * e[3], double(e[1]) * e[3], double(e[2]) * e[3], double(e[3])}};
    TargetErrorPrediction p = target == Target::rgba8 ? run_rgba8(smp, max_slices) : run_rgba16f(smp, max_slices);
    worst.longest_lsb = std::max(worst.longest_lsb, p.longest_lsb);
    if (p.lsb > worst.lsb) {
      p.value = double(i) / double(entries - 1);
      p.longest_lsb = worst.longest_lsb;
      worst = p;
    }
  }
  return worst;
}

}  // namespace volren
