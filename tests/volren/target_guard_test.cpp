// The target guard against renders: the predicted error of rgba8 and
// rgba16f is checked against the difference each target's render makes to
// the rgba32f render at the same slices, on uniform slabs (the sweep)
// and on the cube whose exact integral is computed here in closed form.
#include <cmath>
#include <cstdio>

#include "classify/opacity.h"
#include "render/target_guard.h"
#include "render_fixture.h"

namespace volren::testing {
namespace {

Volume uniform_volume(Index3 dims) {
  Volume v;
  v.dims = dims;
  v.floats().assign(static_cast<size_t>(v.voxel_count()), 1.0f);
  return v;
}

struct SweepCase {
  int alpha_255;        // opacity per voxel, in 1/255
  double slices_per_voxel;
  int path;             // voxels along the view
};

// A slab of white, alpha_255/255 per voxel, `path` voxels deep along the
// view (+y) and 8 wide, framed so that its face fills most of the image.
struct Slab {
  explicit Slab(const SweepCase& c)
      : volume(uniform_volume({8, c.path, 8})),
        tf({{0.0, {1, 1, 1, c.alpha_255 / 255.0}}, {1.0, {1, 1, 1, c.alpha_255 / 255.0}}}) {
    view = view_of(0, 0, 8, 8);
    const Box b = VolumeGeometry::of(volume).bounds();
    view.zoom = 0.5 * length(b.hi - b.lo) / 4.8;  // the face's half width, 4, is 5/6 of the image's
  }
  Volume volume;
  TransferFunction tf;
  ViewParams view;
};

TEST_F(RenderTest, PredictedTargetErrorBoundsTheRenderedOneOnSlabs) {
  const int alphas[] = {1, 2, 3, 5, 8, 16, 32, 64, 128};
  const double rates[] = {0.5, 1, 2, 4, 8, 16};
  const int paths[] = {4, 16, 64, 256};
  int cases = 0, over_limit = 0;
  double worst_ratio = 0, worst_any_length = 0, worst_shortfall = 0, worst_rounding = 0;
  for (int a : alphas)
    for (double spv : rates)
      for (int path : paths) {
        const Slab slab({a, spv, path});
        RenderSettings rs;
        rs.slices_per_voxel = spv;
        rs.promote_target = false;  // --keep-target: measure the target as asked
        const Vec3 forward = Camera(slab.view, VolumeGeometry::of(slab.volume).bounds()).forward();
        const int slices = longest_ray_slices(VolumeGeometry::of(slab.volume), spv, &forward);
        rs.target = Target::rgba32f;
        const Image exact = render(slab.volume, slab.tf, rs, slab.view);
        for (Target t : {Target::rgba8, Target::rgba16f}) {
          rs.target = t;
          const TargetChoice choice = choose_target(slab.tf, rs, slices);
          ASSERT_EQ(choice.target, t);
          const double measured = compare_images(render(slab.volume, slab.tf, rs, slab.view), exact).max_lsb;
          // Every ray through the slab crosses the same slices: the
          // prediction for rays of that length is the one to check.
          const double predicted = choice.predicted.longest_lsb;
          worst_any_length = std::max(worst_any_length, choice.predicted.lsb / std::max(measured, 1.0));
          const std::string where = std::string(target_name(t)) + ", alpha " + std::to_string(a) + "/255, " +
                                    std::to_string(spv) + " slices/voxel, " + std::to_string(path) + " voxels (" +
                                    std::to_string(slices) + " slices): predicted " + std::to_string(predicted) +
                                    ", measured " + std::to_string(measured);
          ++cases;
          // The error is measured against the rgba32f image, which is
          // itself rounded: each float blend s + (1 - a) d rounds 1 - a, the
          // product and the sum, each by half an ulp of a value below 1
          // (2^-25), so by less than 2^-23 in all; later blends shrink an
          // earlier error by 1 - a each, so the image is within
          // min(slices, 1 / a) * 2^-23 of the exact colour the prediction uses.
          const double slice_alpha = -std::expm1(std::log1p(-a / 255.0) / spv);
          const double reference_rounding = std::min(double(slices), 1 / slice_alpha) * 0x1p-23 * 255;
          EXPECT_GE(predicted + reference_rounding, measured) << "(a) not an upper bound: " << where;
          worst_shortfall = std::max(worst_shortfall, measured - predicted);
          worst_rounding = std::max(worst_rounding, reference_rounding);
          if (measured > kTargetErrorLimitLsb) {
            ++over_limit;
            worst_ratio = std::max(worst_ratio, predicted / measured);
            EXPECT_LE(predicted, 4 * measured) << "(b) more than 4x the error: " << where;
            EXPECT_FALSE(choice.warning.empty()) << "(c) over 1/255 without a warning: " << where;
          }
        }
      }
  std::printf("%d cases, %d over 1/255; the prediction at the slab's length is at most %.2f x the error there, "
              "the guard's (rays of any length up to it) %.2f x; it falls short of the error by at most %.3g/255 "
              "(the rgba32f reference's own rounding: up to %.3g/255)\n",
              cases, over_limit, worst_ratio, worst_any_length, worst_shortfall, worst_rounding);
}

// The cube of the issue: 32^3 voxels at 1 inside a one-voxel border of 0, a
// white ramp to alpha 5/255 per voxel at 1, 8 slices per voxel, seen along
// an axis. Its centre ray crosses 29 voxels at 1 and a one-voxel linear
// ramp at each end, so its colour is 1 - exp(-tau), with the optical depth
// tau = 29 s(1) + 2 int_0^1 s(t) dt and s(t) = -ln(1 - t 5/255) per voxel.
TEST_F(RenderTest, TheFaintCubeWarnsAndPromotedMatchesItsClosedForm) {
  Volume v;
  v.dims = {32, 32, 32};
  v.floats().assign(static_cast<size_t>(v.voxel_count()), 0.0f);
  for (int z = 1; z < 31; ++z)
    for (int y = 1; y < 31; ++y)
      for (int x = 1; x < 31; ++x) v.floats()[static_cast<size_t>((z * 32 + y) * 32 + x)] = 1.0f;
  const TransferFunction tf({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 5.0 / 255}}});
  const double c = 5.0 / 255;
  // int_0^1 -ln(1 - c t) dt = ((1 - c) ln(1 - c) + c) / c
  const double tau = -29 * std::log1p(-c) + 2 * ((1 - c) * std::log1p(-c) + c) / c;
  const double exact = 255 * -std::expm1(-tau);
  ASSERT_NEAR(exact, 114.2, 0.05);

  RenderSettings rs;
  rs.target = Target::rgba8;
  rs.slices_per_voxel = 8;
  const ViewParams view = view_of(0, 0, 64, 64);
  const Vec3 forward = Camera(view, VolumeGeometry::of(v).bounds()).forward();
  const int slices = longest_ray_slices(VolumeGeometry::of(v), rs.slices_per_voxel, &forward);
  EXPECT_EQ(slices, 257);

  rs.promote_target = false;
  const TargetChoice kept = choose_target(tf, rs, slices);
  EXPECT_FALSE(kept.warning.empty());
  const double kept_centre = 255 * render(v, tf, rs, view).pixel(32, 32)[0];
  EXPECT_NEAR(kept_centre, 128, 0.5);  // 14 too bright, as the issue found
  EXPECT_GE(kept.predicted.lsb, kept_centre - exact);

  rs.promote_target = true;
  const TargetChoice promoted = choose_target(tf, rs, slices);
  ASSERT_NE(promoted.target, Target::rgba8);
  EXPECT_NE(promoted.warning.find(std::string("rendering to ") + target_name(promoted.target)), std::string::npos)
      << promoted.warning;
  rs.target = promoted.target;
  EXPECT_NEAR(255 * render(v, tf, rs, view).pixel(32, 32)[0], exact, 1.0);
}

}  // namespace
}  // namespace volren::testing
