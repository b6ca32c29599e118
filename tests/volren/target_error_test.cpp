// The target-error predictor against closed forms: the rgba8 stall, a
// single rounding of opaque samples, rgba16f's relative bound, and no error
// in rgba32f.
#include <gtest/gtest.h>

#include <cmath>

#include "render/target_error.h"

namespace volren {
namespace {

// A table of two entries: transparent, and white at one slice's opacity `a`.
std::vector<float> white_at(double a) { return {1, 1, 1, 0, 1, 1, 1, static_cast<float>(a)}; }

// The exact channel after k slices of opacity a: 1 - (1 - a)^k.
double exact(double a, int k) { return 1 - std::pow(1 - a, k); }

// A white cube of alpha 5/255 per voxel at 8 slices per voxel: 0.63/255 per
// slice, which rgba8 rounds to 1/255. Each slice then adds 1 and takes back
// round(d 254 / 255) - d, which is nothing until d reaches 128: the colour
// climbs 1 a slice, where the exact value climbs 0.63 and slowing, then
// stalls at 128. The largest gap is at the stall, slice 128.
TEST(TargetError, TheRgba8StallOfFaintSlices) {
  const double a = static_cast<float>(1 - std::pow(1 - 5.0 / 255, 1.0 / 8));  // as the table holds it
  ASSERT_NEAR(a * 255, 0.63, 0.005);
  const TargetErrorPrediction p = predict_target_error(white_at(a), Target::rgba8, 232);
  EXPECT_NEAR(p.lsb, 128 - 255 * exact(a, 128), 1e-6);
  EXPECT_EQ(p.slices, 128);
  EXPECT_EQ(p.value, 1.0);
  // After the cube's 29 voxels (232 slices) the target still says 128 where
  // the exact value is 111: the gap narrows but stays.
  EXPECT_GT(128 - 255 * exact(a, 232), 14);
  // Before the stall the two grow together (1 a slice against 0.63): the
  // largest gap after 100 slices is 100 - 255 (1 - (1 - a)^100).
  EXPECT_NEAR(predict_target_error(white_at(a), Target::rgba8, 100).lsb, 100 - 255 * exact(a, 100), 1e-6);
}

// A sample below half a step rounds to nothing: the image is black, and the
// error is all of the exact value.
TEST(TargetError, Rgba8LosesSamplesBelowHalfAStep) {
  const double a = static_cast<float>(0.4 / 255);
  EXPECT_NEAR(predict_target_error(white_at(a), Target::rgba8, 500).lsb, 255 * exact(a, 500), 1e-6);
}

// Opaque samples: each slice replaces what is behind it, so rgba8 rounds once.
TEST(TargetError, OpaqueSamplesRoundOnce) {
  const std::vector<float> grey{0, 0, 0, 0, 0.3f, 0.3f, 0.3f, 1};
  const TargetErrorPrediction p = predict_target_error(grey, Target::rgba8, 1000);
  EXPECT_NEAR(p.lsb, std::abs(std::lround(0.3f * 255) - 0.3f * 255), 1e-4);
  EXPECT_LE(p.lsb, 0.5);
}

// rgba16f rounds each result by at most its last place, 2^-11 of it (half
// that to nearest; toward zero, a whole one): after k slices the error is at
// most k such steps of a value below 1.
TEST(TargetError, Rgba16fStaysWithinItsRoundingBound) {
  for (double a : {1.0 / 255, 5.0 / 255, 0.1}) {
    const int k = 2000;
    const TargetErrorPrediction p = predict_target_error(white_at(a), Target::rgba16f, k);
    EXPECT_GT(p.lsb, 0) << a;
    EXPECT_LE(p.lsb, 255 * k * std::ldexp(1.0, -11)) << a;
    EXPECT_LT(p.lsb, predict_target_error(white_at(a), Target::rgba8, k).lsb) << a;
  }
  EXPECT_EQ(predict_target_error(white_at(0.01), Target::rgba32f, 1000).lsb, 0);
}

// The compiler's own float-to-half conversion (round to nearest even) is the
// oracle, over the floats of 2^-26 .. 2 that steps of x 1.0001 visit, and
// toward zero is never above it nor a half-float step below.
TEST(TargetError, HalfFloatRoundingMatchesTheCompilersConversion) {
#ifdef __FLT16_MAX__
  int checked = 0;
  for (float x = std::ldexp(1.0f, -26); x < 2; x *= 1.0001f, ++checked) {
    ASSERT_EQ(round_to_half(x), static_cast<float>(static_cast<_Float16>(x))) << x;
    ASSERT_EQ(round_to_half(-x), -round_to_half(x)) << x;
    const float t = truncate_to_half(x);
    ASSERT_LE(t, x) << x;
    ASSERT_EQ(static_cast<float>(static_cast<_Float16>(t)), t) << x;  // a half float
    const float step = t >= std::ldexp(1.0f, -14) ? std::ldexp(1.0f, std::ilogb(t) - 10) : std::ldexp(1.0f, -24);
    ASSERT_LT(x - t, step) << x;  // the largest half float not above x
  }
  EXPECT_GT(checked, 180000);
#else
  GTEST_SKIP() << "no _Float16 in this compiler";
#endif
}

TEST(TargetError, HalfFloatRounding) {
  EXPECT_EQ(round_to_half(1.0f), 1.0f);
  EXPECT_EQ(round_to_half(1.0f + std::ldexp(1.0f, -11)), 1.0f);  // a tie: to even
  EXPECT_EQ(round_to_half(1.0f + 3 * std::ldexp(1.0f, -11)), 1.0f + std::ldexp(1.0f, -9));
  EXPECT_EQ(round_to_half(std::ldexp(1.0f, -26)), 0.0f);  // below half the smallest subnormal
  EXPECT_EQ(round_to_half(std::ldexp(3.0f, -25)), std::ldexp(1.0f, -23));
  EXPECT_EQ(truncate_to_half(1.0f + 3 * std::ldexp(1.0f, -11)), 1.0f + std::ldexp(1.0f, -10));
  EXPECT_EQ(truncate_to_half(std::ldexp(3.0f, -25)), std::ldexp(1.0f, -24));
  EXPECT_EQ(truncate_to_half(-1.0f - 3 * std::ldexp(1.0f, -11)), -1.0f - std::ldexp(1.0f, -10));
}

}  // namespace
}  // namespace volren
