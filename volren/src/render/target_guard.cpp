#include "render/target_guard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "classify/tables.h"
#include "core/timing.h"

namespace volren {

int longest_ray_slices(const VolumeGeometry& g, double slices_per_voxel, const Vec3* forward) {
  const Box b = g.bounds();
  const double extent[3] = {b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z};
  double chord = 0;
  if (forward) {
    // A chord along d spans |d_a| t on each axis a: the longest one ends
    // where the first axis runs out.
    const double d[3] = {std::abs(forward->x), std::abs(forward->y), std::abs(forward->z)};
    chord = INFINITY;
    for (int a = 0; a < 3; ++a)
      if (d[a] > 1e-12) chord = std::min(chord, extent[a] / d[a]);
  } else {
    chord = g.diagonal();  // as placed: a shear lengthens one diagonal
  }
  const double spacing = g.min_spacing() / slices_per_voxel;
  // Planes sit at whole multiples of the spacing: a chord of length t holds
  // at most floor(t / spacing) + 1 of them.
  return static_cast<int>(std::min(std::floor(chord / spacing) + 1, 1e9));
}

std::string describe_target_choice(const TargetChoice& c) {
  auto predicted = [&](Target t, const TargetErrorPrediction& p) {
    char text[160];
    if (p.lsb <= 0)
      std::snprintf(text, sizeof text, "%s predicted 0/255", target_name(t));
    else
      std::snprintf(text, sizeof text, "%s predicted %.3g/255 (data value %.3g, after %d of %d slices)",
                    target_name(t), p.lsb, p.value, p.slices, c.slices);
    return std::string(text);
  };
  std::string text = predicted(c.asked, c.predicted);
  if (c.target != c.asked) text += "; rendered to " + predicted(c.target, c.rendered);
  char took[40];
  std::snprintf(took, sizeof took, "; %.1f ms", c.ms);
  return text + took;
}

namespace {

TargetChoice choose(const TransferFunction& tf, const RenderSettings& s, int slices) {
  TargetChoice c;
  c.asked = c.target = s.target;
  c.slices = slices;
  if (s.target == Target::rgba32f) return c;
  const std::vector<float> table = post_table(tf, s.table_size, 1.0 / s.slices_per_voxel);
  c.predicted = c.rendered = predict_target_error(table, s.target, slices);
  if (c.predicted.lsb <= kTargetErrorLimitLsb) return c;
  // The first wider target within the limit; rgba32f's rounding is far below it.
  Target better = Target::rgba32f;
  TargetErrorPrediction better_error;
  if (s.target == Target::rgba8) {
    const TargetErrorPrediction half = predict_target_error(table, Target::rgba16f, slices);
    if (half.lsb <= kTargetErrorLimitLsb) better = Target::rgba16f, better_error = half;
  }
  char text[400];
  std::snprintf(text, sizeof text, "--target %s: its rounding is predicted to move the image by %.3g/255 (data value "
                "%.3g, after %d slices), over the 1/255 limit; %s %s", target_name(s.target), c.predicted.lsb,
                c.predicted.value, c.predicted.slices,
                s.promote_target ? "rendering to" : "kept as asked (--keep-target); within the limit:",
                target_name(better));
  c.warning = text;
  if (s.promote_target) c.target = better, c.rendered = better_error;
  return c;
}

}  // namespace

TargetChoice choose_target(const TransferFunction& tf, const RenderSettings& s, int slices) {
  const auto start = Clock::now();
  TargetChoice c = choose(tf, s, slices);
  c.ms = ms_since(start);
  return c;
}

}  // namespace volren
