// Acceptance 2: numerical extremes, each with its stated expectation.
#include <cmath>

#include "classify/opacity.h"
#include "render/target_guard.h"
#include "render_fixture.h"
#include "scene/synthetic.h"

namespace volren::testing {
namespace {

Volume constant_volume(Index3 dims, float value) {
  Volume v;
  v.dims = dims;
  v.floats().assign(static_cast<size_t>(v.voxel_count()), value);
  return v;
}

TransferFunction constant_tf(Rgba c) { return TransferFunction({{0.0, c}, {1.0, c}}); }

// Faint slices: with every per-sample alpha under 1/510, rgba8 rounds each
// contribution to zero. Expectation: the guard predicts the whole image lost
// and warns; kept at rgba8 the image is black; by default it renders to
// rgba16f instead, matching the reference.
TEST_F(RenderTest, FaintSlicesFadeToBlackInRgba8SoTheTargetIsPromoted) {
  const Volume v = constant_volume({32, 32, 32}, 1.0f);
  const TransferFunction tf = constant_tf({1, 1, 1, 0.003});
  RenderSettings rs;
  rs.target = Target::rgba8;
  rs.slices_per_voxel = 2;  // per-sample alpha ~0.0015 < 1/510
  const ViewParams view = view_of(0, 0, 32, 32);
  const Vec3 forward = Camera(view, VolumeGeometry::of(v).bounds()).forward();
  const int slices = longest_ray_slices(VolumeGeometry::of(v), rs.slices_per_voxel, &forward);
  EXPECT_EQ(slices, 65);

  rs.promote_target = false;
  const TargetChoice kept = choose_target(tf, rs, slices);
  ASSERT_EQ(kept.target, Target::rgba8);
  EXPECT_NE(kept.warning.find("kept as asked"), std::string::npos) << kept.warning;
  // Nothing is drawn, so the error is the whole exact value: 1 - (1 - 0.003)^32.5 of 255.
  EXPECT_NEAR(kept.predicted.lsb, 255 * (1 - std::pow(1 - 0.003, 32.5)), 0.01);
  const Image black = render(v, tf, rs, view);
  float brightest = 0;
  for (float c : black.rgba) brightest = std::max(brightest, c);
  EXPECT_EQ(brightest, 0.0f);

  rs.promote_target = true;
  const TargetChoice promoted = choose_target(tf, rs, slices);
  EXPECT_EQ(promoted.target, Target::rgba16f);
  EXPECT_NE(promoted.warning.find("rendering to rgba16f"), std::string::npos) << promoted.warning;
  EXPECT_LE(promoted.rendered.lsb, kTargetErrorLimitLsb);
  rs.target = promoted.target;
  const Image img = render(v, tf, rs, view);
  const ImageError e = compare_images(img, reference(v, tf, view, 2));
  EXPECT_LE(e.max_lsb, 1.0);
  EXPECT_GT(img.pixel(16, 16)[3], 0.05f);  // 1 - (1-0.003)^32 = 0.092
}

// A target that can hold the faint samples is not touched.
TEST_F(RenderTest, FaintSlicesAreKeptInFloatTargets) {
  const Volume v = constant_volume({8, 8, 8}, 1.0f);
  const TransferFunction tf = constant_tf({1, 1, 1, 0.003});
  RenderSettings rs;
  for (Target t : {Target::rgba16f, Target::rgba32f}) {
    rs.target = t;
    const TargetChoice c = choose_target(tf, rs, longest_ray_slices(VolumeGeometry::of(v), 1, nullptr));
    EXPECT_EQ(c.target, t);
    EXPECT_TRUE(c.warning.empty()) << c.warning;
    EXPECT_LE(c.predicted.lsb, kTargetErrorLimitLsb);
  }
}

// Opaque front: alpha 1 in front hides a bright colour behind it exactly,
// in every target.
TEST_F(RenderTest, AFullyOpaqueFrontHidesEverythingBehindItExactly) {
  Volume v = constant_volume({16, 16, 16}, 0.0f);
  // View 0,0 looks along +y: the voxels with small y are in front.
  for (int64_t z = 0; z < 16; ++z)
    for (int64_t y = 0; y < 16; ++y)
      for (int64_t x = 0; x < 16; ++x) v.floats()[v.index(x, y, z)] = y < 8 ? 1.0f : 0.0f;
  const TransferFunction tf({{0.0, {1, 0, 0, 0.5}}, {0.5, {1, 0, 0, 0.5}}, {0.9, {0, 1, 0, 1}}, {1.0, {0, 1, 0, 1}}});
  for (Target t : {Target::rgba8, Target::rgba16f, Target::rgba32f}) {
    RenderSettings rs;
    rs.target = t;
    const Image img = render(v, tf, rs, view_of(0, 0, 64, 64));
    const float* centre = img.pixel(32, 32);
    EXPECT_EQ(centre[0], 0.0f) << target_name(t);  // no red from behind
    EXPECT_EQ(centre[1], 1.0f) << target_name(t);
    EXPECT_EQ(centre[3], 1.0f) << target_name(t);
  }
}

// Opacity correction near 0 and 1 inside a render: a constant volume at
// alpha 1e-7 (rgba32f) and at 1 - 1e-7.
TEST_F(RenderTest, OpacityCorrectionAtTheExtremesRendersTheClosedForm) {
  const Volume v = constant_volume({16, 16, 16}, 1.0f);
  for (double alpha : {1e-7, 1 - 1e-7}) {
    const TransferFunction tf = constant_tf({1, 1, 1, alpha});
    RenderSettings rs;
    rs.target = Target::rgba32f;
    rs.slices_per_voxel = 4;
    const Image img = render(v, tf, rs, view_of(0, 0, 16, 16));
    // 16 voxels deep at 4 samples per voxel: 1 - (1-alpha)^16 in closed form.
    const double expect = -std::expm1(16 * std::log1p(-alpha));
    EXPECT_NEAR(img.pixel(8, 8)[3], expect, 1e-6 * expect + 1e-12) << alpha;
    EXPECT_NEAR(correct_opacity(alpha, 16.0), expect, 1e-15) << alpha;
  }
}

// Tiny volumes: 1x1x1, 2x2x2 and 1xNxN render as the reference does.
TEST_F(RenderTest, TinyVolumesMatchTheReference) {
  const TransferFunction tf = TransferFunction::preset("grey-ramp");
  const Index3 shapes[] = {{1, 1, 1}, {2, 2, 2}, {1, 16, 16}, {16, 1, 16}};
  for (const Index3& d : shapes) {
    Volume v = constant_volume(d, 0);
    for (size_t i = 0; i < v.floats().size(); ++i) v.floats()[i] = static_cast<float>((i * 7919) % 13) / 12.0f;
    if (v.floats().size() == 1) v.floats()[0] = 0.8f;
    for (const auto& view : {view_of(30, 20, 48, 48), view_of(0, 0, 48, 48), view_of(90, 0, 48, 48)}) {
      RenderSettings rs;
      rs.target = Target::rgba32f;
      rs.slices_per_voxel = 4;
      const Image img = render(v, tf, rs, view);
      const ImageError e = compare_images(img, reference(v, tf, view, 4));
      EXPECT_LE(e.rms_lsb, 0.5) << d[0] << "x" << d[1] << "x" << d[2] << " az " << view.azimuth_deg;
      EXPECT_LE(e.max_lsb, 2.0) << d[0] << "x" << d[1] << "x" << d[2] << " az " << view.azimuth_deg;
      float alpha = 0;
      for (size_t i = 3; i < img.rgba.size(); i += 4) alpha = std::max(alpha, img.rgba[i]);
      EXPECT_GT(alpha, 0.0f) << "the tiny volume is visible";
    }
  }
}

// Views exactly along each axis and along diagonals, where slice polygons
// degenerate to points, edges and hexagons.
TEST_F(RenderTest, AxisAndDiagonalViewsMatchTheReference) {
  const Volume v = marschner_lobb(24);
  const TransferFunction tf = TransferFunction::preset("grey-ramp");
  const double diagonal = std::atan(1 / std::sqrt(2.0)) * 180 / M_PI;  // 35.26°
  const double views[][2] = {{0, 0}, {90, 0}, {180, 0}, {270, 0}, {0, 90}, {0, -90},
                             {45, 0}, {45, diagonal}, {135, -diagonal}, {45, 45}};
  for (const auto& a : views)
    for (double fov : {0.0, 30.0}) {
      const ViewParams view = view_of(a[0], a[1], 64, 64, fov);
      RenderSettings rs;
      rs.target = Target::rgba32f;
      const ImageError e = compare_images(render(v, tf, rs, view), reference(v, tf, view, 1));
      EXPECT_LE(e.rms_lsb, 0.25) << a[0] << "," << a[1] << " fov " << fov;
      EXPECT_LE(e.max_lsb, 2.0) << a[0] << "," << a[1] << " fov " << fov;
    }
}

// Image sizes 1x1 and 4097x3.
TEST_F(RenderTest, OddImageSizesMatchTheReference) {
  const Volume v = marschner_lobb(16);
  const TransferFunction tf = TransferFunction::preset("grey-ramp");
  for (auto [w, h] : {std::pair{1, 1}, std::pair{4097, 3}, std::pair{3, 4097}}) {
    // Not 30,20: with an odd pixel count that view puts a sample of the
    // centre row exactly on the box's face, where float (GL) and double
    // (reference) may disagree about the half-open boundary.
    const ViewParams view = view_of(33, 17, w, h);
    RenderSettings rs;
    rs.target = Target::rgba32f;
    const Image img = render(v, tf, rs, view);
    ASSERT_EQ(img.width, w);
    const ImageError e = compare_images(img, reference(v, tf, view, 1));
    EXPECT_LE(e.max_lsb, 2.0) << w << "x" << h;
  }
}

}  // namespace
}  // namespace volren::testing

namespace volren::testing {
namespace {

// Pre-integration assumes the value varies linearly between two planes; on
// a field that does, it is exact at any rate, where post-classification's
// point samples are not.
TEST_F(RenderTest, PreintegrationIsExactOnAFieldLinearAlongTheRays) {
  Volume v = constant_volume({32, 32, 32}, 0);
  for (int64_t z = 0; z < 32; ++z)
    for (int64_t y = 0; y < 32; ++y)
      for (int64_t x = 0; x < 32; ++x) v.floats()[v.index(x, y, z)] = (y + 0.5f) / 32;
  const TransferFunction tf = TransferFunction::preset("ct-bone");
  const ViewParams view = view_of(0, 0, 48, 48);  // along +y, the ramp's axis
  const Image truth = reference(v, tf, view, 64);
  RenderSettings rs;
  rs.slices_per_voxel = 0.25;
  rs.classification = Classification::preintegrated;
  const ImageError pre = compare_images(render(v, tf, rs, view), truth);
  rs.classification = Classification::post;
  const ImageError post = compare_images(render(v, tf, rs, view), truth);
  EXPECT_LE(pre.rms_lsb, 0.01);
  EXPECT_GE(post.rms_lsb, 0.5) << "point samples 4 voxels apart miss the ramp's detail";
}

}  // namespace
}  // namespace volren::testing

namespace volren::testing {
namespace {

// Spacing is honoured: an anisotropic volume renders as the reference sees
// it, orthographic and perspective, and the box has the spacing's shape.
TEST_F(RenderTest, AnisotropicSpacingMatchesTheReference) {
  Volume v = marschner_lobb(24);
  v.spacing = {0.5, 1.0, 2.0};
  const TransferFunction tf = TransferFunction::preset("grey-ramp");
  const Box b = VolumeGeometry::of(v).bounds();
  EXPECT_DOUBLE_EQ(b.hi.x - b.lo.x, 12.0);
  EXPECT_DOUBLE_EQ(b.hi.z - b.lo.z, 48.0);
  for (double fov : {0.0, 40.0}) {
    const ViewParams view = view_of(35, 25, 64, 64, fov);
    RenderSettings rs;
    rs.slices_per_voxel = 2;  // of the smallest spacing, 0.5
    const ImageError e = compare_images(render(v, tf, rs, view), reference(v, tf, view, 2));
    EXPECT_LE(e.rms_lsb, 0.25) << "fov " << fov;
    EXPECT_LE(e.max_lsb, 2.0) << "fov " << fov;
  }
}

// Lighting: the shader's central differences and headlight agree with the
// reference's, in every classification that shades.
TEST_F(RenderTest, LightingMatchesTheReference) {
  const Volume v = marschner_lobb(32);
  const TransferFunction tf({{0.0, {0, 0, 0, 0}}, {0.5, {0.3, 0.5, 1, 0}}, {0.6, {1, 0.7, 0.3, 0.4}}, {1.0, {1, 1, 1, 0.4}}});
  const ViewParams view = view_of(30, 25, 80, 80);
  RenderSettings rs;
  rs.lighting = true;
  const ImageError e = compare_images(render(v, tf, rs, view), reference(v, tf, view, 1, true));
  EXPECT_LE(e.rms_lsb, 0.5);
  EXPECT_LE(e.max_lsb, 4.0);
  // And the shading is visible: unlit differs.
  rs.lighting = false;
  EXPECT_GT(compare_images(render(v, tf, rs, view), reference(v, tf, view, 1, true)).rms_lsb, 2.0);
}

}  // namespace
}  // namespace volren::testing
