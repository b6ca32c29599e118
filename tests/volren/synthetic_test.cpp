// Analytic test volumes: geometry, values, ranges, determinism, bad sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "core/error.h"
#include "scene/synthetic.h"

namespace volren {
namespace {

std::pair<float, float> range_of(const Volume& v) {
  const auto [lo, hi] = std::minmax_element(v.floats().begin(), v.floats().end());
  return {*lo, *hi};
}

void expect_cube(const Volume& v, int n) {
  EXPECT_EQ(v.dims, (Index3{n, n, n}));
  EXPECT_EQ(v.floats().size(), static_cast<size_t>(n) * n * n);
  EXPECT_EQ(v.spacing, (std::array<double, 3>{1, 1, 1}));
  EXPECT_EQ(v.source_type, VoxelType::f32);
}

TEST(SphereField, GeometryAndValues) {
  const int n = 32;
  const SphereGeometry g = sphere_geometry(n);
  EXPECT_DOUBLE_EQ(g.centre, 16.0);
  EXPECT_DOUBLE_EQ(g.radius, 0.35 * 32);
  EXPECT_DOUBLE_EQ(sphere_value(g, 16, 16, 16), 1.0);
  EXPECT_DOUBLE_EQ(sphere_value(g, 16 + g.radius, 16, 16), 0.5);
  EXPECT_DOUBLE_EQ(sphere_value(g, 16, 16 - g.radius - kRampWidth / 4, 16), 0.25);
  const Volume v = sphere_field(n);
  expect_cube(v, n);
  EXPECT_EQ(v.at(15, 16, 16), 1.0f);  // the voxel centres next to the centre
  EXPECT_EQ(v.at(0, 0, 0), 0.0f);
}

TEST(SphereField, VoxelsSampleTheFieldAtTheirCentres) {
  const int n = 17;
  const SphereGeometry g = sphere_geometry(n);
  const Volume v = sphere_field(n);
  int near_surface = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double want = sphere_value(g, x + 0.5, y + 0.5, z + 0.5);
        ASSERT_FLOAT_EQ(v.at(x, y, z), static_cast<float>(want));
        // Near the surface the value tracks the distance to it.
        const double r = std::hypot(x + 0.5 - g.centre, y + 0.5 - g.centre, z + 0.5 - g.centre);
        if (std::abs(r - g.radius) < 0.5) {
          ASSERT_NEAR(v.at(x, y, z), 0.5, 0.5 / kRampWidth + 1e-6);
          ++near_surface;
        }
      }
  EXPECT_GT(near_surface, 100);
}

TEST(SlabField, GeometryAndValues) {
  const int n = 20;
  const SlabGeometry g = slab_geometry(n);
  EXPECT_DOUBLE_EQ(g.centre, 10.0);
  EXPECT_DOUBLE_EQ(g.thickness, 8.0);
  EXPECT_DOUBLE_EQ(slab_value(g, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(slab_value(g, 14.0), 0.5);
  EXPECT_DOUBLE_EQ(slab_value(g, 6.0), 0.5);
  const Volume v = slab_field(n);
  expect_cube(v, n);
  for (int z = 0; z < n; ++z) {
    const float want = static_cast<float>(slab_value(g, z + 0.5));
    for (int y = 0; y < n; y += 3)
      for (int x = 0; x < n; x += 3) ASSERT_EQ(v.at(x, y, z), want);  // constant in x and y
  }
  EXPECT_FLOAT_EQ(v.at(0, 0, 13), 0.5f + 0.5f / 8);  // z = 13.5: half a voxel inside
}

TEST(MarschnerLobb, KnownValuesAndRange) {
  EXPECT_NEAR(marschner_lobb_value(0, 0, 0), 0.6, 1e-15);
  EXPECT_NEAR(marschner_lobb_value(0, 0, 1), 0.2, 1e-15);
  EXPECT_NEAR(marschner_lobb_value(0, 0, -1), 1.0, 1e-15);
  EXPECT_NEAR(marschner_lobb_value(1, 0, 0), 0.6, 1e-15);
  const double r = 2 / std::numbers::pi * std::acos(1.0 / 12);  // where cos(2 pi fM cos(pi r / 2)) = -1
  EXPECT_NEAR(marschner_lobb_value(r, 0, 0), 0.4, 1e-12);
  const int n = 41;  // odd: the middle voxel centre is the origin
  const Volume v = marschner_lobb(n);
  expect_cube(v, n);
  EXPECT_FLOAT_EQ(v.at(20, 20, 20), 0.6f);
  EXPECT_FLOAT_EQ(v.at(3, 7, 11), static_cast<float>(marschner_lobb_value(-1 + 7.0 / 41, -1 + 15.0 / 41,
                                                                           -1 + 23.0 / 41)));
  const auto [lo, hi] = range_of(v);
  EXPECT_GE(lo, 0.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_LT(lo, 0.1f);
  EXPECT_GT(hi, 0.9f);
}

TEST(Turbulence, SameSeedGivesIdenticalBytes) {
  const Volume a = turbulence(24, 42, 0.25), b = turbulence(24, 42, 0.25);
  expect_cube(a, 24);
  ASSERT_EQ(a.floats().size(), b.floats().size());
  EXPECT_EQ(std::memcmp(a.floats().data(), b.floats().data(), a.floats().size() * sizeof(float)), 0);
  EXPECT_NE(turbulence(24, 43, 0.25).floats(), a.floats());
  EXPECT_NE(turbulence(24, 42, 0.75).floats(), a.floats());
}

TEST(Turbulence, RangeAndContrast) {
  const auto [lo, hi] = range_of(turbulence(48, 7));
  EXPECT_GE(lo, 0.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_GT(hi - lo, 0.3f);
}

float max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  float m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(Turbulence, SmoothInTimeAndSpace) {
  const int n = 32;
  const Volume a = turbulence(n, 5, 1.0), b = turbulence(n, 5, 1.001);
  EXPECT_GT(max_abs_diff(a.floats(), b.floats()), 0.0f);
  EXPECT_LT(max_abs_diff(a.floats(), b.floats()), 0.01f);
  float step = 0;  // between neighbours along x
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 1; x < n; ++x) step = std::max(step, std::abs(a.at(x, y, z) - a.at(x - 1, y, z)));
  EXPECT_LT(step, 0.25f);
}

// The `where` of the InputError f throws; fails the test if it throws none.
template <class F>
std::string error_where(F f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e.where();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(SyntheticSizes, OneVoxelWorksAndBadSizesAreInputErrors) {
  expect_cube(sphere_field(1), 1);
  expect_cube(turbulence(1, 0), 1);
  EXPECT_EQ(error_where([] { sphere_field(0); }), "--synthetic-size");
  EXPECT_EQ(error_where([] { slab_field(-3); }), "--synthetic-size");
  EXPECT_EQ(error_where([] { marschner_lobb(0, "--size"); }), "--size");
  EXPECT_EQ(error_where([] { turbulence(kMaxFieldSize + 1, 1); }), "--synthetic-size");
  EXPECT_EQ(error_where([] { turbulence(8, 1, std::nan("")); }), "turbulence time");
}

}  // namespace
}  // namespace volren
