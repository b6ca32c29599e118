// Bricking inside one rank and empty-space skipping (acceptance 3): neither
// may change the image.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "io/nrrd_reader.h"
#include "render/empty_space.h"
#include "render_fixture.h"
#include "scene/synthetic.h"

namespace volren::testing {
namespace {

struct Variant {
  const char* name;
  Classification classification;
  bool lighting;
  double fov;
};

class BrickingTest : public RenderTest, public ::testing::WithParamInterface<Variant> {};

float max_difference(const Image& a, const Image& b) {
  float d = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) d = std::max(d, std::abs(a.rgba[i] - b.rgba[i]));
  return d;
}

TEST_P(BrickingTest, SubBricksWithinATextureBudgetGiveTheUnbrickedImage) {
  const Variant p = GetParam();
  const Volume v = marschner_lobb(80);  // 80^3 float = 2 MB of texture
  const TransferFunction tf({{0.0, {0, 0, 0, 0}}, {0.4, {0.2, 0.3, 0.9, 0.0}}, {0.6, {1, 0.6, 0.2, 0.3}},
                             {1.0, {1, 1, 1, 0.6}}});
  for (Target t : {Target::rgba8, Target::rgba32f})
    for (const ViewParams& view : {view_of(30, 20, 96, 96, p.fov), view_of(90, 0, 96, 96, p.fov),
                                   view_of(0, 90, 96, 96, p.fov), view_of(200, -35, 96, 96, p.fov)}) {
      RenderSettings rs;
      rs.classification = p.classification;
      rs.lighting = p.lighting;
      rs.target = t;
      rs.slices_per_voxel = 1.5;
      const Image whole = render(v, tf, rs, view);
      rs.texture_budget_mb = 1;
      rs.max_ray_stretch = Camera(view, VolumeGeometry::of(v).bounds()).max_ray_stretch();
      SliceRenderer bricked(gl(), rs, RenderTest::whole(v, {0, 1}, tf), 96, 96);
      ASSERT_GE(bricked.sub_brick_count(), 2u);
      Image img(96, 96);
      FrameStats st;
      bricked.render(Camera(view, VolumeGeometry::of(v).bounds()), img, st);
      // Float targets: 1e-5, except with lighting, where the pow() of the
      // highlight magnifies the last-bit differences of texture coordinates
      // measured from another brick origin (seen: 1.1e-4, 0.03 LSB).
      const float limit = t == Target::rgba8 ? 1.0f / 255 + 1e-6f : (p.lighting ? 5e-4f : 1e-5f);
      EXPECT_LE(max_difference(img, whole), limit)
          << target_name(t) << " view " << view.azimuth_deg << "," << view.elevation_deg << " with "
          << bricked.sub_brick_count() << " bricks";
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, BrickingTest,
                         ::testing::Values(Variant{"post", Classification::post, false, 0},
                                           Variant{"post_perspective", Classification::post, false, 40},
                                           Variant{"post_lighting", Classification::post, true, 0},
                                           Variant{"pre", Classification::pre, false, 0},
                                           Variant{"preintegrated", Classification::preintegrated, false, 25}),
                         [](const auto& info) { return std::string(info.param.name); });

// Skipping happens on every scene; it must never change a pixel.
void expect_skipping_changes_no_pixel(const Volume& v, const TransferFunction& tf, const ValueRange& range,
                                      RenderSettings rs, const ViewParams& view, double* drawn_fraction) {
  FrameStats with, without;
  rs.skip_empty = true;
  const Image skipped = RenderTest::render(v, tf, rs, view, range, &with);
  rs.skip_empty = false;
  const Image full = RenderTest::render(v, tf, rs, view, range, &without);
  ASSERT_EQ(skipped.rgba.size(), full.rgba.size());
  EXPECT_EQ(std::memcmp(skipped.rgba.data(), full.rgba.data(), full.rgba.size() * sizeof(float)), 0)
      << "max difference " << max_difference(skipped, full);
  EXPECT_EQ(with.samples, without.samples) << "the same samples reach the framebuffer";
  // Fragments shaded; with many small visible blocks this can exceed the
  // unskipped count (partly covered pixel quads), so only the stent asserts it.
  *drawn_fraction = without.fragments > 0 ? double(with.fragments) / without.fragments : -1;
}

TEST_F(RenderTest, EmptySpaceSkippingChangesNoPixelOnASyntheticField) {
  const Volume v = turbulence(64, 7);
  const ValueRange range = value_range_of(v);
  const TransferFunction tf({{0.0, {0, 0, 0, 0}}, {0.6, {1, 0.5, 0.2, 0}}, {1.0, {1, 1, 0.8, 0.5}}});
  for (Classification c : {Classification::post, Classification::pre, Classification::preintegrated})
    for (bool lighting : {false, true}) {
      RenderSettings rs;
      rs.classification = c;
      rs.lighting = lighting;
      rs.block_size = 8;
      double fraction = 0;
      expect_skipping_changes_no_pixel(v, tf, range, rs, view_of(30, 20, 128, 128), &fraction);
      expect_skipping_changes_no_pixel(v, tf, range, rs, view_of(120, -40, 128, 128, 35), &fraction);
      // A wide field of view stretches corner rays 2.5x: pre-integration's
      // samples then reach further, and so must the blocks' support.
      expect_skipping_changes_no_pixel(v, tf, range, rs, view_of(30, 20, 96, 96, 150), &fraction);
    }
}

TEST_F(RenderTest, EmptySpaceSkippingOnTheStentDrawsLessAndChangesNoPixel) {
  const char* env = std::getenv("VOLREN_STENT");
  const std::string path = env ? env : VOLREN_SOURCE_DIR "/../shared/data/stent.nrrd";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "stent volume not found at " << path;
  const Volume v = read_nrrd(path);
  const TransferFunction tf = TransferFunction::preset("ct-bone");
  for (Target t : {Target::rgba8, Target::rgba32f}) {
    RenderSettings rs;
    rs.target = t;
    double fraction = 0;
    expect_skipping_changes_no_pixel(v, tf, value_range_of(v), rs, view_of(30, 20, 256, 256), &fraction);
    ASSERT_GT(fraction, 0) << "needs GL_ARB_pipeline_statistics_query";
    // The share measured on llvmpipe (docs): 22.3% since blocks are drawn as
    // their visible parts (30.6% as whole blocks). A change in what skipping
    // keeps moves it; more than 2 points is a change to look at.
    EXPECT_NEAR(100 * fraction, 22.3, 2.0);
    std::printf("stent, ct-bone, %s: skipping shades %.1f%% of the fragments\n", target_name(t), 100 * fraction);
    RecordProperty("drawn_percent", std::to_string(100 * fraction));
  }
}

// A brick owning [lo, hi) inside the texture region [tex_lo, tex_hi).
Brick brick_with_ghost(const Index3& lo, const Index3& hi, const Index3& tex_lo, const Index3& tex_hi) {
  Brick b;
  b.lo = lo;
  b.hi = hi;
  b.tex_lo = tex_lo;
  b.tex_hi = tex_hi;
  return b;
}

// Slices are drawn in batches (RenderSettings::vertex_batch_floats): the
// same pixels and samples in one batch or in batches of one polygon or a few.
TEST_F(RenderTest, DrawingSlicesInBatchesChangesNoPixel) {
  const Volume v = turbulence(48, 3);
  const ValueRange range = value_range_of(v);
  const TransferFunction tf({{0.0, {0, 0, 0, 0}}, {0.6, {1, 0.5, 0.2, 0}}, {1.0, {1, 1, 0.8, 0.5}}});
  for (const ViewParams& view : {view_of(30, 20, 96, 96), view_of(120, -40, 96, 96, 35)}) {
    RenderSettings rs;
    rs.block_size = 4;
    rs.vertex_batch_floats = size_t(1) << 30;
    FrameStats whole_stats;
    const Image whole = RenderTest::render(v, tf, rs, view, range, &whole_stats);
    ASSERT_GT(whole_stats.polygons * 4 * 3 * 10, int64_t(3000)) << "too few polygons for several batches";
    for (size_t batch : {size_t(1), size_t(300), size_t(3001)}) {
      rs.vertex_batch_floats = batch;
      FrameStats st;
      const Image batched = RenderTest::render(v, tf, rs, view, range, &st);
      EXPECT_EQ(std::memcmp(batched.rgba.data(), whole.rgba.data(), whole.rgba.size() * sizeof(float)), 0)
          << "batches of " << batch << " floats: max difference " << max_difference(batched, whole);
      EXPECT_EQ(st.polygons, whole_stats.polygons);
      EXPECT_EQ(st.samples, whole_stats.samples);
    }
  }
}

// A block drawn as its visible part must still hold every sample that can be
// visible: brute force over a lattice of sample points, each tested with the
// range of the cell it interpolates (clamped to the texture region as the
// texture clamps), against the boxes select_blocks returns. Sparse spikes in
// 8-bit data, a brick inside a wider texture region (ghost layers), block
// edges that do not divide the brick, and enough blocks for the threaded path.
TEST(EmptySpace, VisiblePartsHoldEverySampleThatCanBeVisible) {
  Volume v;
  v.dims = {57, 53, 41};
  std::vector<uint8_t> values(size_t(v.voxel_count()), 0);
  uint32_t state = 2024;
  for (uint8_t& x : values)
    if ((state = state * 1103515245u + 12345u) >> 24 < 8) x = uint8_t(200 + (state >> 16) % 56);
  v.source_type = VoxelType::u8;
  v.values = values;
  const VolumeGeometry g = VolumeGeometry::of(v);
  const Brick brick = brick_with_ghost({1, 2, 0}, {56, 52, 39}, {0, 1, 0}, {57, 53, 40});
  const Volume region = extract_region(v, brick.tex_lo, brick.tex_hi);
  const ValueRange range{0, 255};
  auto visible = [](double lo, double hi) { return hi >= 0.9 && lo <= 0.95; };  // a band: 229.5..242.25
  auto at = [&](int64_t x, int64_t y, int64_t z) {
    x = std::clamp(x, brick.tex_lo[0], brick.tex_hi[0] - 1);
    y = std::clamp(y, brick.tex_lo[1], brick.tex_hi[1] - 1);
    z = std::clamp(z, brick.tex_lo[2], brick.tex_hi[2] - 1);
    return double(values[v.index(x, y, z)]);
  };
  const Index3 size{brick.hi[0] - brick.lo[0], brick.hi[1] - brick.lo[1], brick.hi[2] - brick.lo[2]};
  for (int block : {2, 3, 5, 16, 17}) {
    const BlockSelection whole = select_blocks(g, brick, region, block, 1, visible, range, false);
    const BlockSelection parts = select_blocks(g, brick, region, block, 1, visible, range, true);
    if (block == 2) {
      ASSERT_GE(whole.visible_blocks, 4096u) << "the threaded path needs more visible blocks";
    }
    EXPECT_LE(parts.visible_blocks, whole.visible_blocks);
    // Which box owns each voxel: their block index ranges do not overlap.
    std::vector<int> owner(size_t(size[0] * size[1] * size[2]), -1);
    for (size_t i = 0; i < parts.visible.size(); ++i) {
      const Block& b = parts.visible[i];
      for (int64_t z = b.lo[2]; z < b.hi[2]; ++z)
        for (int64_t y = b.lo[1]; y < b.hi[1]; ++y)
          for (int64_t x = b.lo[0]; x < b.hi[0]; ++x) {
            int& o = owner[size_t(((z - brick.lo[2]) * size[1] + y - brick.lo[1]) * size[0] + x - brick.lo[0])];
            ASSERT_EQ(o, -1) << "two boxes own voxel " << x << "," << y << "," << z;
            o = int(i);
          }
    }
    int64_t checked = 0, visible_samples = 0;
    // Samples just either side of the cells' edges (voxel centres, k + 0.5)
    // and of the voxels' (k), where a box that is too tight shows first.
    std::vector<double> lattice[3];
    for (int a = 0; a < 3; ++a)
      for (int64_t k = brick.lo[a]; k < brick.hi[a]; ++k)
        for (double phase : {0.02, 0.49, 0.51, 0.98}) lattice[a].push_back(double(k) + phase);
    for (double uz : lattice[2])
      for (double uy : lattice[1])
        for (double ux : lattice[0]) {
          const int64_t cx = int64_t(std::floor(ux - 0.5)), cy = int64_t(std::floor(uy - 0.5)),
                        cz = int64_t(std::floor(uz - 0.5));
          double lo = 1e9, hi = -1e9;
          for (int c = 0; c < 8; ++c) {
            const double value = at(cx + (c & 1), cy + (c >> 1 & 1), cz + (c >> 2));
            lo = std::min(lo, value);
            hi = std::max(hi, value);
          }
          ++checked;
          if (!visible(range.normalize(lo), range.normalize(hi))) continue;
          ++visible_samples;
          const int64_t x = int64_t(ux) - brick.lo[0], y = int64_t(uy) - brick.lo[1], z = int64_t(uz) - brick.lo[2];
          const int o = owner[size_t((z * size[1] + y) * size[0] + x)];
          const Vec3 p{g.world(0, ux), g.world(1, uy), g.world(2, uz)};
          ASSERT_TRUE(o >= 0 && parts.visible[size_t(o)].box.contains(p))
              << "block " << block << ": the visible sample at " << ux << "," << uy << "," << uz << " is in no box";
        }
    EXPECT_GT(visible_samples, checked / 50) << "too few visible samples to test anything";
    // The parts are smaller where blocks are small against the spikes'
    // spacing: what the renderer saves. (Blocks over 16 are drawn whole.)
    auto volume_of = [](const BlockSelection& sel) {
      double total = 0;
      for (const Block& b : sel.visible)
        total += (b.box.hi.x - b.box.lo.x) * (b.box.hi.y - b.box.lo.y) * (b.box.hi.z - b.box.lo.z);
      return total;
    };
    if (block <= 5) {
      EXPECT_LT(volume_of(parts), volume_of(whole)) << "block " << block;
    } else {
      EXPECT_LE(volume_of(parts), volume_of(whole)) << "block " << block;
    }
    std::printf("block %d: %zu of %zu blocks, parts %.1f%% of the blocks' volume, %lld of %lld samples visible\n",
                block, parts.visible_blocks, whole.visible_blocks, 100 * volume_of(parts) / volume_of(whole),
                static_cast<long long>(visible_samples), static_cast<long long>(checked));
  }
}

// The value range each block is tested with is the min and max over its
// voxels and `support` more on each side, within the brick's texture region:
// every call of `visible`, in block order, against a brute-force scan.
TEST(EmptySpace, EachBlockIsTestedWithTheRangeOfItsSupport) {
  Volume v;
  v.dims = {11, 7, 9};
  std::vector<uint16_t> values(size_t(v.voxel_count()));
  uint32_t state = 12345;
  for (uint16_t& x : values) x = uint16_t((state = state * 1103515245u + 12345u) >> 16);
  v.source_type = VoxelType::u16;
  v.values = values;
  const VolumeGeometry g = VolumeGeometry::of(v);
  const Brick brick = brick_with_ghost({2, 1, 3}, {10, 7, 8}, {1, 0, 1}, {11, 7, 9});
  Volume region = extract_region(v, brick.tex_lo, brick.tex_hi);
  for (int block : {1, 3, 4})
    for (int support : {0, 1, 2}) {
      std::vector<std::pair<double, double>> seen;
      select_blocks(g, brick, region, block, support,
                    [&](double lo, double hi) { return seen.emplace_back(lo, hi), false; }, {0, 1});
      size_t i = 0;
      for (int64_t z = brick.lo[2]; z < brick.hi[2]; z += block)
        for (int64_t y = brick.lo[1]; y < brick.hi[1]; y += block)
          for (int64_t x = brick.lo[0]; x < brick.hi[0]; x += block, ++i) {
            double lo = 1e9, hi = -1e9;
            for (int64_t zz = std::max(z - support, brick.tex_lo[2]); zz < std::min(std::min(z + block, brick.hi[2]) + support, brick.tex_hi[2]); ++zz)
              for (int64_t yy = std::max(y - support, brick.tex_lo[1]); yy < std::min(std::min(y + block, brick.hi[1]) + support, brick.tex_hi[1]); ++yy)
                for (int64_t xx = std::max(x - support, brick.tex_lo[0]); xx < std::min(std::min(x + block, brick.hi[0]) + support, brick.tex_hi[0]); ++xx) {
                  const double value = values[v.index(xx, yy, zz)];
                  lo = std::min(lo, value);
                  hi = std::max(hi, value);
                }
            ASSERT_LT(i, seen.size());
            EXPECT_EQ(seen[i].first, lo) << block << " " << support << " " << x << "," << y << "," << z;
            EXPECT_EQ(seen[i].second, hi) << block << " " << support << " " << x << "," << y << "," << z;
          }
      EXPECT_EQ(i, seen.size());
    }
}

}  // namespace
}  // namespace volren::testing
