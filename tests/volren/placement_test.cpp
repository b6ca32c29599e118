// The volume where its axes place it (NRRD space directions): a rotated
// and sheared slab against its exact integral along each view ray, and
// volumes rotated or mirrored by their axes against the axis-aligned volume
// seen by a camera turned (or mirrored) the same way.
#include <cmath>
#include <numbers>

#include "render_fixture.h"
#include "scene/synthetic.h"

namespace volren::testing {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Mat3 rotation_about_z(double deg) {
  const double c = std::cos(deg * kDeg), s = std::sin(deg * kDeg);
  return {{Vec3{c, s, 0}, Vec3{-s, c, 0}, Vec3{0, 0, 1}}};
}
Mat3 rotation_about_x(double deg) {
  const double c = std::cos(deg * kDeg), s = std::sin(deg * kDeg);
  return {{Vec3{1, 0, 0}, Vec3{0, c, s}, Vec3{0, -s, c}}};
}

float largest_difference(const Image& a, const Image& b) {
  float d = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) d = std::max(d, std::abs(a.rgba[i] - b.rgba[i]));
  return d;
}

Image mirrored_left_right(const Image& img) {
  Image out(img.width, img.height);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 4; ++c) out.pixel(img.width - 1 - x, y)[c] = img.pixel(x, y)[c];
  return out;
}

// ---- (a) the slab in closed form ------------------------------------------

constexpr int kSlabSize = 24;
constexpr int kSlabLo = 8, kSlabHi = 16;  // voxel layers at 1
constexpr double kAlpha = 0.08;           // per voxel at value 1
const Rgba kColour{1.0, 0.8, 0.6, kAlpha};

Volume slab_volume(const Mat3& axes) {
  Volume v;
  v.dims = {kSlabSize, kSlabSize, kSlabSize};
  v.axes = axes;
  v.floats().assign(static_cast<size_t>(v.voxel_count()), 0.0f);
  for (int z = kSlabLo; z < kSlabHi; ++z)
    for (int y = 0; y < kSlabSize; ++y)
      for (int x = 0; x < kSlabSize; ++x) v.floats()[v.index(x, y, z)] = 1.0f;
  return v;
}

// Optical depth per unit length at value f: the table's alpha is kAlpha * f.
double tau(double f) { return -std::log1p(-kAlpha * f); }
// G(u) = integral of tau over [0, u].
double ramp_integral(double u) { return (1 - kAlpha * u) * std::log1p(-kAlpha * u) / kAlpha + u; }

// The integral of tau(f(z)) over (-inf, z], z in the volume's frame (centred,
// unit voxels): the trilinear field is 1 between the centres of the first
// and last slab layers and falls linearly to 0 over the voxel beyond each.
double depth_below(double z) {
  const double inner_lo = kSlabLo + 0.5 - 0.5 * kSlabSize, inner_hi = kSlabHi - 0.5 - 0.5 * kSlabSize;
  const double g1 = ramp_integral(1), inner = (inner_hi - inner_lo) * tau(1);
  if (z <= inner_lo - 1) return 0;
  if (z <= inner_lo) return ramp_integral(z - (inner_lo - 1));
  if (z <= inner_hi) return g1 + (z - inner_lo) * tau(1);
  if (z <= inner_hi + 1) return g1 + inner + g1 - ramp_integral(inner_hi + 1 - z);
  return 2 * g1 + inner;
}

// The slab's value at z (the same field), for rays that never cross z.
double field_at(double z) {
  const double inner_lo = kSlabLo + 0.5 - 0.5 * kSlabSize, inner_hi = kSlabHi - 0.5 - 0.5 * kSlabSize;
  return std::clamp(std::min(z - (inner_lo - 1), inner_hi + 1 - z), 0.0, 1.0);
}

// M^-1 by the adjugate, written here rather than taken from Mat3.
Mat3 inverse_of(const Mat3& m) {
  const Vec3 &a = m.col[0], &b = m.col[1], &c = m.col[2];
  const Vec3 r0 = cross(b, c), r1 = cross(c, a), r2 = cross(a, b);  // rows of det * M^-1
  const double det = dot(a, r0);
  return {{Vec3{r0.x, r1.x, r2.x} * (1 / det), Vec3{r0.y, r1.y, r2.y} * (1 / det), Vec3{r0.z, r1.z, r2.z} * (1 / det)}};
}

// Each pixel's exact colour. The world camera is the axis-aligned one
// around a box of the placed volume's centre and diagonal; each of its rays
// goes into the volume's frame by M^-1, is clipped to the box there, and
// keeps its world length.
Image exact_slab(const ViewParams& view, const Mat3& axes) {
  const double half = 0.5 * kSlabSize;
  double radius = 0;
  for (int c = 0; c < 8; ++c)
    radius = std::max(radius, length(axes * Vec3{c & 1 ? half : -half, c & 2 ? half : -half, c & 4 ? half : -half}));
  const double side = radius / std::sqrt(3.0);
  const Camera world(view, Box{{-side, -side, -side}, {side, side, side}});
  const Mat3 to_volume = inverse_of(axes);
  Image img(world.width(), world.height());
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      Vec3 wo, wd;
      world.pixel_ray(x + 0.5, y + 0.5, wo, wd);
      if (!world.perspective()) wo = wo - wd * (10.0 * kSlabSize);
      const Vec3 o = to_volume * wo, d = to_volume * wd;
      double t0 = world.perspective() ? 0 : -INFINITY, t1 = INFINITY;
      for (int a = 0; a < 3; ++a) {
        if (d[a] == 0) {
          if (std::abs(o[a]) > half) t1 = -INFINITY;
          continue;
        }
        double ta = (-half - o[a]) / d[a], tb = (half - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      double depth = 0;
      if (t1 > t0) {
        const double za = o.z + d.z * t0, zb = o.z + d.z * t1;
        const double per_t = length(wd);
        depth = std::abs(d.z) > 1e-12 ? std::abs(depth_below(zb) - depth_below(za)) / std::abs(d.z) * per_t
                                      : tau(field_at(za)) * (t1 - t0) * per_t;
      }
      const double alpha = -std::expm1(-depth);
      float* p = img.pixel(x, y);
      p[0] = float(kColour.r * alpha), p[1] = float(kColour.g * alpha), p[2] = float(kColour.b * alpha);
      p[3] = float(alpha);
    }
  return img;
}

// Directions that neither are orthogonal nor have unit length: a rotation
// with a shear (NRRD space directions, made unit by the reader).
Mat3 rotated_and_sheared() {
  return {{normalize(Vec3{0.9, 0.3, 0.1}), normalize(Vec3{-0.2, 1.0, 0.25}), normalize(Vec3{0.15, -0.3, 1.0})}};
}

struct SlabView {
  const char* name;
  ViewParams view;
};

void PrintTo(const SlabView& v, std::ostream* os) { *os << v.name; }

class PlacedSlabTest : public RenderTest, public ::testing::WithParamInterface<SlabView> {};

TEST_P(PlacedSlabTest, SlicingAndTheRayCasterMatchTheExactIntegral) {
  const Volume v = slab_volume(rotated_and_sheared());
  ASSERT_GT(VolumeGeometry::of(v).frame_stretch(), 1.0);  // the shear stretches lengths
  const TransferFunction tf({{0.0, {kColour.r, kColour.g, kColour.b, 0}}, {1.0, kColour}});
  const ViewParams& view = GetParam().view;
  const Image exact = exact_slab(view, v.axes);
  // The slab fills the box's width, so rays entering through the sheared
  // side faces meet full density at once, where the first plane inside
  // misses up to half a plane spacing of it: that quadrature error halves
  // with each doubling of the slices (measured max 8.1, 3.6, 1.3 and 0.9
  // LSB at 2, 4, 8 and 16 slices per voxel, orthographic), hence 8 here.
  RenderSettings rs;
  rs.slices_per_voxel = 8;
  const ImageError slicing = compare_images(render(v, tf, rs, view), exact);
  std::printf("%s: slicing vs exact: rms %.4f max %.4f LSB\n", GetParam().name, slicing.rms_lsb, slicing.max_lsb);
  EXPECT_LE(slicing.rms_lsb, 1.0);
  EXPECT_LE(slicing.max_lsb, 3.0);
  const ImageError cast = compare_images(reference(v, tf, view, 16), exact);
  std::printf("%s: reference vs exact: rms %.4f max %.4f LSB\n", GetParam().name, cast.rms_lsb, cast.max_lsb);
  EXPECT_LE(cast.rms_lsb, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Views, PlacedSlabTest,
                         ::testing::Values(SlabView{"orthographic", view_of(30, 20, 80, 72)},
                                           SlabView{"perspective", view_of(-50, 35, 80, 72, 40)}),
                         [](const auto& info) { return std::string(info.param.name); });

// ---- (b) rotated by the header, or by the camera -------------------------

// Smooth and asymmetric on every axis, so that any turn shows.
Volume asymmetric_volume(const Mat3& axes = {}) {
  Volume v;
  v.dims = {20, 24, 16};
  v.spacing = {1.0, 0.8, 1.25};
  v.axes = axes;
  v.floats().resize(static_cast<size_t>(v.voxel_count()));
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 20; ++x) {
        const double r2 = (x - 6.0) * (x - 6.0) + 0.5 * (y - 15.0) * (y - 15.0) + 2.0 * (z - 9.0) * (z - 9.0);
        v.floats()[v.index(x, y, z)] = float(std::exp(-r2 / 30.0) + 0.25 * x / 20.0);
      }
  return v;
}

TransferFunction colourful() {
  return TransferFunction({{0.0, {0, 0, 0, 0}}, {0.35, {1.0, 0.5, 0.2, 0.05}}, {1.0, {0.2, 0.6, 1.0, 0.5}}});
}

struct Turn {
  const char* name;
  Mat3 axes;
  ViewParams placed_view, turned_view;  // the same picture: header-rotated, camera-rotated
  bool lighting;
};

void PrintTo(const Turn& t, std::ostream* os) { *os << t.name; }

class PlacedVolumeTest : public RenderTest, public ::testing::WithParamInterface<Turn> {};

TEST_P(PlacedVolumeTest, RotatedAxesLookLikeATurnedCamera) {
  const Turn& t = GetParam();
  RenderSettings rs;
  rs.slices_per_voxel = 2;
  rs.lighting = t.lighting;
  const Image placed = render(asymmetric_volume(t.axes), colourful(), rs, t.placed_view);
  const Image turned = render(asymmetric_volume(), colourful(), rs, t.turned_view);
  EXPECT_LE(largest_difference(placed, turned), 1e-5f) << t.name;
  // ... and not the picture the axes would give unrotated.
  const Image unrotated = render(asymmetric_volume(), colourful(), rs, t.placed_view);
  EXPECT_GT(largest_difference(placed, unrotated), 0.05f) << t.name;
}

TEST_P(PlacedVolumeTest, TheRayCasterAgrees) {
  const Turn& t = GetParam();
  const Image placed = reference(asymmetric_volume(t.axes), colourful(), t.placed_view, 4, t.lighting);
  const Image turned = reference(asymmetric_volume(), colourful(), t.turned_view, 4, t.lighting);
  EXPECT_LE(largest_difference(placed, turned), 1e-5f) << t.name;
}

INSTANTIATE_TEST_SUITE_P(
    Turns, PlacedVolumeTest,
    ::testing::Values(
        Turn{"z45_orthographic", rotation_about_z(45), view_of(75, 20, 64, 56), view_of(30, 20, 64, 56), false},
        Turn{"z45_perspective_lit", rotation_about_z(45), view_of(75, 20, 64, 56, 40), view_of(30, 20, 64, 56, 40),
             true},
        Turn{"x30_orthographic_lit", rotation_about_x(30), view_of(0, 10, 64, 56), view_of(0, 40, 64, 56), true},
        Turn{"x30_perspective", rotation_about_x(30), view_of(0, 10, 64, 56, 40), view_of(0, 40, 64, 56, 40),
             false}),
    [](const auto& info) { return std::string(info.param.name); });

// A left-handed basis: x mirrored. The world's mirror image of the camera
// at azimuth a is the camera at -a with its right vector reversed, so the
// picture is the axis-aligned one at -a, mirrored left to right.
TEST_F(RenderTest, MirroredAxesLookLikeAMirroredPicture) {
  const Mat3 mirror{{Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}};
  RenderSettings rs;
  rs.slices_per_voxel = 2;
  rs.lighting = true;
  for (double fov : {0.0, 40.0}) {
    const Image placed = render(asymmetric_volume(mirror), colourful(), rs, view_of(30, 20, 64, 56, fov));
    const Image plain = render(asymmetric_volume(), colourful(), rs, view_of(-30, 20, 64, 56, fov));
    EXPECT_LE(largest_difference(placed, mirrored_left_right(plain)), 1e-5f) << "fov " << fov;
  }
}

// Shear with lighting: gradients go to the world by the axes' inverse
// transpose (not their inverse, as for a rotation, where the two agree), in
// the shader and in the ray caster alike; the tolerances of the unplaced
// LightingMatchesTheReference (extremes_test).
TEST_F(RenderTest, ShearedLightingMatchesTheReference) {
  Volume v = marschner_lobb(32);
  v.axes = rotated_and_sheared();
  const TransferFunction tf({{0.0, {0, 0, 0, 0}}, {0.5, {0.3, 0.5, 1, 0}}, {0.6, {1, 0.7, 0.3, 0.4}}, {1.0, {1, 1, 1, 0.4}}});
  for (double fov : {0.0, 40.0}) {
    const ViewParams view = view_of(30, 25, 80, 80, fov);
    RenderSettings rs;
    rs.lighting = true;
    const ImageError e = compare_images(render(v, tf, rs, view), reference(v, tf, view, 1, true));
    std::printf("sheared, lit, fov %.0f: slicing vs reference rms %.4f max %.4f LSB\n", fov, e.rms_lsb, e.max_lsb);
    EXPECT_LE(e.rms_lsb, 0.5) << "fov " << fov;
    EXPECT_LE(e.max_lsb, 4.0) << "fov " << fov;
    // And the shading is visible: unlit differs.
    rs.lighting = false;
    EXPECT_GT(compare_images(render(v, tf, rs, view), reference(v, tf, view, 1, true)).rms_lsb, 2.0) << "fov " << fov;
  }
}

}  // namespace
}  // namespace volren::testing
