// Scalars in textures of the data's own width (--texture-format native)
// against normalized float textures, the path every other rendering test
// checks against the reference: 8- and 16-bit data, signed and unsigned,
// post-classified, pre-integrated and lit, give the float texture's image.
#include <gtest/gtest.h>

#include <cmath>

#include "render_fixture.h"
#include "scene/synthetic.h"

namespace volren::testing {
namespace {

// The Marschner-Lobb field (values in [0,1]) stored as `T`, spanning
// [lo, hi] of T's values.
template <typename T>
Volume stored_as(VoxelType type, double lo, double hi) {
  const Volume field = marschner_lobb(24);
  std::vector<T> values(field.floats().size());
  for (size_t i = 0; i < values.size(); ++i) values[i] = static_cast<T>(std::lround(lo + field.floats()[i] * (hi - lo)));
  Volume v = field;
  v.source_type = type;
  v.values = std::move(values);
  return v;
}

struct Stored {
  const char* name;
  Volume volume;
  int texel_bytes;
};

std::vector<Stored> stored_volumes() {
  return {{"uint8", stored_as<uint8_t>(VoxelType::u8, 0, 255), 1},
          {"int8", stored_as<int8_t>(VoxelType::i8, -128, 127), 1},
          {"uint16", stored_as<uint16_t>(VoxelType::u16, 100, 60000), 2},
          {"int16", stored_as<int16_t>(VoxelType::i16, -32768, 1000), 2}};
}

class TextureFormatTest : public RenderTest {
 protected:
  // The image and the scalar texture's bytes per texel.
  static std::pair<Image, int> render_as(const Volume& v, TextureFormat format, RenderSettings rs, ValueRange range) {
    rs.texture_format = format;
    const ViewParams view = view_of(30, 20, 80, 80);
    const Camera cam(view, VolumeGeometry::of(v));
    rs.max_ray_stretch = cam.max_ray_stretch();
    const TransferFunction tf = TransferFunction::preset("ct-bone");
    SliceRenderer renderer(gl(), rs, whole(v, range, tf), view.width, view.height);
    Image img(view.width, view.height);
    FrameStats st;
    renderer.render(cam, img, st);
    return {std::move(img), renderer.scalar_texel_bytes()};
  }
};

TEST_F(TextureFormatTest, NativeTexturesGiveTheFloatTexturesImage) {
  RenderSettings post, preintegrated, lit;
  preintegrated.classification = Classification::preintegrated;
  lit.lighting = true;
  for (const Stored& s : stored_volumes())
    for (const RenderSettings& rs : {post, preintegrated, lit}) {
      const ValueRange range = value_range_of(s.volume);
      const auto [native, native_bytes] = render_as(s.volume, TextureFormat::native, rs, range);
      const auto [as_float, float_bytes] = render_as(s.volume, TextureFormat::float32, rs, range);
      EXPECT_EQ(native_bytes, s.texel_bytes) << s.name;
      EXPECT_EQ(float_bytes, 4) << s.name;
      const ImageError e = compare_images(native, as_float);
      EXPECT_LT(e.max_lsb, 0.05) << s.name << " " << classification_name(rs.classification)
                                 << (rs.lighting ? " lit" : "");
      double alpha = 0;
      for (size_t i = 3; i < native.rgba.size(); i += 4) alpha += native.rgba[i];
      EXPECT_GT(alpha, 10.0) << s.name;
    }
}

// A range that clamps voxels keeps float textures: interpolating clamped
// values differs from clamping interpolated ones.
TEST_F(TextureFormatTest, ARangeThatClampsVoxelsKeepsFloatTextures) {
  const Volume v = stored_as<uint8_t>(VoxelType::u8, 0, 255);
  EXPECT_EQ(render_as(v, TextureFormat::native, RenderSettings{}, {20, 200}).second, 4);
  EXPECT_EQ(render_as(v, TextureFormat::native, RenderSettings{}, {0, 255}).second, 1);
  EXPECT_EQ(render_as(marschner_lobb(8), TextureFormat::native, RenderSettings{}, {0, 1}).second, 4);
  // Unsigned texels far from 0 in a narrow range would need a large offset
  // in the shader, whose float rounding that range would magnify.
  const Volume narrow = stored_as<uint16_t>(VoxelType::u16, 65000, 65010);
  EXPECT_EQ(render_as(narrow, TextureFormat::native, RenderSettings{}, value_range_of(narrow)).second, 4);
  const Volume wide = stored_as<uint16_t>(VoxelType::u16, 1000, 60000);
  EXPECT_EQ(render_as(wide, TextureFormat::native, RenderSettings{}, value_range_of(wide)).second, 2);
}

}  // namespace
}  // namespace volren::testing
