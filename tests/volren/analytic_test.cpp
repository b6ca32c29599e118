// Acceptance 1: the analytic sphere and slab against their exact integrals.
#include "render_fixture.h"
#include "scene/analytic.h"
#include "scene/synthetic.h"

#include <cstdio>

namespace volren::testing {
namespace {

constexpr Rgba kInside{1.0, 0.7, 0.4, 0.016};
constexpr int kSize = 48;

struct Case {
  AnalyticShape shape;
  double az, el;
  double fov = 0;  // perspective rays cross the planes obliquely
};

class AnalyticTest : public RenderTest, public ::testing::WithParamInterface<Case> {};

Volume field_of(AnalyticShape s) { return s == AnalyticShape::sphere ? sphere_field(kSize) : slab_field(kSize); }

TEST_P(AnalyticTest, SlicingAtRgba32fAndTwoSlicesPerVoxelIsWithinOneLsbRms) {
  const Case c = GetParam();
  const Volume v = field_of(c.shape);
  const TransferFunction tf = TransferFunction::step(0.5, kInside);
  RenderSettings rs;
  rs.target = Target::rgba32f;
  rs.slices_per_voxel = 2;
  const ViewParams view = view_of(c.az, c.el, 128, 128, c.fov);
  const Image exact = render_analytic({c.shape, kSize, kInside}, Camera(view, VolumeGeometry::of(v).bounds()));
  const ImageError e = compare_images(render(v, tf, rs, view), exact);
  std::printf("slicing vs exact: rms %.4f max %.4f LSB\n", e.rms_lsb, e.max_lsb);
  EXPECT_LE(e.rms_lsb, 1.0);
  EXPECT_LE(e.max_lsb, 3.0);
}

TEST_P(AnalyticTest, ReferenceRayCasterIsWithinATenthOfAnLsb) {
  const Case c = GetParam();
  const Volume v = field_of(c.shape);
  const TransferFunction tf = TransferFunction::step(0.5, kInside);
  const ViewParams view = view_of(c.az, c.el, 64, 64, c.fov);
  const Image exact = render_analytic({c.shape, kSize, kInside}, Camera(view, VolumeGeometry::of(v).bounds()));
  const ImageError e = compare_images(reference(v, tf, view, 64), exact);
  std::printf("reference vs exact: rms %.4f max %.4f LSB\n", e.rms_lsb, e.max_lsb);
  EXPECT_LE(e.rms_lsb, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Scenes, AnalyticTest,
                         ::testing::Values(Case{AnalyticShape::sphere, 30, 20}, Case{AnalyticShape::sphere, 0, 0},
                                           Case{AnalyticShape::slab, 0, 0}, Case{AnalyticShape::slab, 25, 35},
                                           Case{AnalyticShape::sphere, 30, 20, 50}, Case{AnalyticShape::slab, 10, 60, 60}),
                         [](const auto& info) {
                           return std::string(info.param.shape == AnalyticShape::sphere ? "sphere" : "slab") +
                                  "_" + std::to_string(int(info.param.az)) + "_" + std::to_string(int(info.param.el)) +
                                  (info.param.fov > 0 ? "_fov" + std::to_string(int(info.param.fov)) : "");
                         });

}  // namespace
}  // namespace volren::testing
