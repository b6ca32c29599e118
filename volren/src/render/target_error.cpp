#include "render/target_error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "composite/over_kernels.h"

namespace volren {

float round_to_half(float x) {
  if (x == 0 || !std::isfinite(x)) return x;
  int exponent = 0;
  std::frexp(x, &exponent);  // x = m 2^exponent, 0.5 <= |m| < 1
  // 11 significant bits, down to the subnormals' fixed step of 2^-24.
  const float step = std::ldexp(1.0f, std::max(exponent - 11, -24));
  return std::nearbyint(x / step) * step;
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
// returns the largest difference in 1/255 and where. Once the target's
// channels stop changing (a stall, or the limit) only the exact ones move,
// monotonically, so the last slice is the only one left to check.
template <typename Channels, typename Step, typename ToLsb>
TargetErrorPrediction run(const Sample& smp, int max_slices, Channels d, Step step, ToLsb lsb) {
  TargetErrorPrediction p;
  auto check = [&](int k) {
    for (int c = 0; c < 4; ++c) {
      const double e = std::abs(lsb(d[c]) - exact_after(smp.s[c], smp.s[3], k) * 255);
      if (e > p.lsb) p.lsb = e, p.slices = k;
    }
  };
  for (int k = 1; k <= max_slices; ++k) {
    const Channels before = d;
    step(d);
    if (d == before && k > 1) {
      check(max_slices);
      break;
    }
    check(k);
  }
  return p;
}

// rgba8: the sample rounded to 1/255, then each blend rounded (llvmpipe's
// and the usual unorm8 blender's x/255: div255), saturating at 255.
TargetErrorPrediction run_rgba8(const Sample& smp, int max_slices) {
  std::array<uint32_t, 4> s8;
  for (int c = 0; c < 4; ++c) s8[c] = to_unorm8(smp.s[c]);
  const uint32_t keep = 255 - s8[3];  // what a slice leaves of what is behind it, in 1/255
  return run(smp, max_slices, std::array<uint32_t, 4>{0, 0, 0, 0},
             [&](std::array<uint32_t, 4>& d) {
               for (int c = 0; c < 4; ++c) d[c] = std::min<uint32_t>(255, s8[c] + div255(d[c] * keep));
             },
             [](uint32_t v) { return double(v); });
}

// rgba16f: the blend in float, each result rounded to a half float.
TargetErrorPrediction run_rgba16f(const Sample& smp, int max_slices) {
  std::array<float, 4> s;
  for (int c = 0; c < 4; ++c) s[c] = static_cast<float>(smp.s[c]);
  return run(smp, max_slices, std::array<float, 4>{0, 0, 0, 0},
             [&](std::array<float, 4>& d) {
               for (int c = 0; c < 4; ++c) d[c] = round_to_half(s[c] + (1 - s[3]) * d[c]);
             },
             [](float v) { return double(v) * 255; });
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
    const Sample smp{{double(e[0]) * e[3], double(e[1]) * e[3], double(e[2]) * e[3], double(e[3])}};
    TargetErrorPrediction p = target == Target::rgba8 ? run_rgba8(smp, max_slices) : run_rgba16f(smp, max_slices);
    if (p.lsb > worst.lsb) {
      p.value = double(i) / double(entries - 1);
      worst = p;
    }
  }
  return worst;
}

}  // namespace volren
