#include "render/slice_renderer.h"

#include <GL/glew.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <exception>
#include <functional>
#include <optional>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <variant>

#include "classify/tables.h"
#include "core/timing.h"
#include "core/error.h"
#include "render/gl_objects.h"
#include "render/shaders.h"
#include "render/slicing.h"
#include "render/visibility.h"

namespace volren {

namespace {

GLenum internal_format(Target t) {
  switch (t) {
    case Target::rgba8: return GL_RGBA8;
    case Target::rgba16f: return GL_RGBA16F;
    case Target::rgba32f: return GL_RGBA32F;
  }
  return GL_RGBA8;
}

std::vector<float> normalized(const Volume& v, const ValueRange& range) {
  std::vector<float> out(v.value_count());
  std::visit(
      [&](const auto& in) {
        for (size_t i = 0; i < out.size(); ++i)
          out[i] = static_cast<float>(std::clamp(range.normalize(double(in[i])), 0.0, 1.0));
      },
      v.values);
  return out;
}

// How the scalar texture's texels map to normalized values:
// normalized = texel * scale + offset (1 and 0 for normalized floats).
struct TexelMap {
  double scale = 1, offset = 0;
};

// Signed voxels as the unsigned texels of a normalized texture of the same
// width, x - (their minimum): texel 0 is a value in the range, so the shader
// adds no large offset to cancel (a bias of 2^15 made the stent's texels
// 30x less precise than normalized floats).
template <typename Signed>
std::pair<std::vector<std::make_unsigned_t<Signed>>, int32_t> from_minimum(const std::vector<Signed>& in) {
  const int32_t base = in.empty() ? 0 : *std::min_element(in.begin(), in.end());
  std::vector<std::make_unsigned_t<Signed>> out(in.size());
  std::transform(in.begin(), in.end(), out.begin(),
                 [base](Signed v) { return std::make_unsigned_t<Signed>(int32_t(v) - base); });
  return {std::move(out), base};
}

// The largest |offset| of a TexelMap for unsigned texels stored as they are:
// the shader's float error is about |offset| * 2^-24 of the range (voxels
// far from 0 in a narrow range would cancel it away), so beyond this they
// go up as float.
constexpr double kMaxTexelOffset = 64;

// Bytes per texel of the scalar texture of these voxels: their own width
// where TextureFormat::native holds them exactly (8 or 16 bits, a range that
// clamps no voxel: a float texture holds clamped values, and interpolating
// those differs from clamping interpolated ones), else 4 (normalized floats).
int texel_bytes_for(const Volume& voxels, const ValueRange& range, TextureFormat format) {
  if (format != TextureFormat::native || std::holds_alternative<std::vector<float>>(voxels.values) ||
      voxels.value_count() == 0)
    return 4;
  const ValueRange held = value_range_of(voxels);
  if (!(range.hi > range.lo) || held.lo < range.lo || held.hi > range.hi) return 4;
  const bool is_unsigned = std::holds_alternative<std::vector<uint8_t>>(voxels.values) ||
                           std::holds_alternative<std::vector<uint16_t>>(voxels.values);
  if (is_unsigned && range.lo / (range.hi - range.lo) > kMaxTexelOffset) return 4;
  return static_cast<int>(voxels.bytes() / voxels.value_count());
}

// Uploads 8- or 16-bit voxels as a normalized texture of their width and
// returns how its texels map to normalized values.
TexelMap upload_native_scalars(const Volume& voxels, const ValueRange& range) {
  const Index3& d = voxels.dims;
  auto upload = [&](GLenum internal, GLenum type, const void* texels, double texel_max, double base) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of any width
    glTexImage3D(GL_TEXTURE_3D, 0, GLint(internal), GLsizei(d[0]), GLsizei(d[1]), GLsizei(d[2]), 0, GL_RED, type,
                 texels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    // raw = texel * texel_max + base; normalized = (raw - lo) / (hi - lo).
    const double width = range.hi - range.lo;
    return TexelMap{texel_max / width, (base - range.lo) / width};
  };
  return std::visit(
      [&](const auto& in) {
        using T = typename std::decay_t<decltype(in)>::value_type;
        if constexpr (std::is_same_v<T, uint8_t>) {
          return upload(GL_R8, GL_UNSIGNED_BYTE, in.data(), 255, 0);
        } else if constexpr (std::is_same_v<T, uint16_t>) {
          return upload(GL_R16, GL_UNSIGNED_SHORT, in.data(), 65535, 0);
        } else if constexpr (std::is_same_v<T, int8_t> || std::is_same_v<T, int16_t>) {
          const auto [texels, base] = from_minimum(in);
          return sizeof(T) == 1 ? upload(GL_R8, GL_UNSIGNED_BYTE, texels.data(), 255, base)
                                : upload(GL_R16, GL_UNSIGNED_SHORT, texels.data(), 65535, base);
        } else {
          throw std::logic_error("upload_native_scalars: float voxels");
        }
        return TexelMap{};
      },
      voxels.values);
}

struct SubBrick {
  Brick brick;
  Volume voxels;  // its texture region; none kept for the only sub-brick, uploaded at once
  BlockSelection blocks;
};

}  // namespace

struct SliceRenderer::Impl {
  const RankScene scene;
  RenderSettings settings;
  int width, height;
  double plane_spacing;
  std::vector<SubBrick> subs;
  GlProgram program;
  GlTexture volume_tex{GL_TEXTURE_3D}, scalar_tex{GL_TEXTURE_3D};
  GlTexture table_tex{GL_TEXTURE_1D}, table2d_tex{GL_TEXTURE_2D};
  GlFramebuffer framebuffer;
  GLuint vao = 0, vbo = 0, query = 0, fragment_query = 0;
  int resident = -1;  // which sub-brick is in the textures
  std::vector<float> vertices;

  Impl(const RankScene& s, const RenderSettings& rs, int w, int h)
      : scene(s), settings(rs), width(w), height(h),
        plane_spacing(s.whole.min_spacing() / rs.slices_per_voxel),
        program(slice_vertex_shader(),
                slice_fragment_shader(rs.classification, rs.lighting, rs.max_ray_stretch > 1, !(s.whole.axes == Mat3{}))),
        framebuffer(w, h, internal_format(rs.target)) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenQueries(1, &query);
    glGenQueries(1, &fragment_query);
  }
  ~Impl() {
    forget_batches();  // a frame that threw may have left some
    glDeleteQueries(1, &fragment_query);
    glDeleteQueries(1, &query);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }

  void upload_tables();
  int scalar_bytes = 4;  // per texel of the scalar texture (texel_bytes_for)
  TexelMap texels;       // of the resident sub-brick's scalar texture
  void upload(size_t i, const Volume& voxels);
  // Cuts the slices and hands them to draw in batches of at most
  // RenderSettings::vertex_batch_floats; returns the polygons.
  int64_t append_slices(const Camera& cam, const SubBrick& sb, const std::function<void()>& draw);
  void draw_vertices();
  void forget_batches();  // once glFinish has returned
  std::deque<GLsync> batches_in_flight;
  void set_uniforms(const Camera& cam, const SubBrick& sb);
  ScreenRect screen_rect(const Camera& cam) const;
};

void SliceRenderer::Impl::upload_tables() {
  const TransferFunction& tf = *scene.tf;
  const double ratio = 1.0 / settings.slices_per_voxel;
  if (settings.classification == Classification::post) {
    const std::vector<float> t = post_table(tf, settings.table_size, ratio);
    table_tex.set_linear_clamped();
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA32F, settings.table_size, 0, GL_RGBA, GL_FLOAT, t.data());
  } else if (settings.classification == Classification::preintegrated) {
    const int n = settings.preintegrated_size;
    const std::vector<float> t = preintegrated_table(tf, n, ratio);
    table2d_tex.set_linear_clamped();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, n, n, 0, GL_RGBA, GL_FLOAT, t.data());
  }
  check_gl("uploading the transfer function");
}

void SliceRenderer::Impl::upload(size_t i, const Volume& voxels) {
  if (resident == static_cast<int>(i)) return;
  const Index3& d = voxels.dims;
  const bool pre = settings.classification == Classification::pre;
  volume_tex.set_linear_clamped();
  if (pre) {
    const std::vector<float> rgba =
        classify_voxels(voxels, scene.range, *scene.tf, 1.0 / settings.slices_per_voxel);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA16F, GLsizei(d[0]), GLsizei(d[1]), GLsizei(d[2]), 0,
                 GL_RGBA, GL_FLOAT, rgba.data());
  }
  if (!pre || settings.lighting) {
    GlTexture& tex = pre ? scalar_tex : volume_tex;
    tex.set_linear_clamped();
    if (scalar_bytes < 4) {
      texels = upload_native_scalars(voxels, scene.range);
    } else {
      texels = TexelMap{};
      const std::vector<float> v = normalized(voxels, scene.range);
      glTexImage3D(GL_TEXTURE_3D, 0, GL_R32F, GLsizei(d[0]), GLsizei(d[1]), GLsizei(d[2]), 0, GL_RED,
                   GL_FLOAT, v.data());
    }
  }
  check_gl("uploading the volume");
  resident = static_cast<int>(i);
}

// Slices of every visible block, farthest plane first. Within one plane the
// blocks do not overlap, so their order does not matter.
int64_t SliceRenderer::Impl::append_slices(const Camera& cam, const SubBrick& sb, const std::function<void()>& draw) {
  // Polygons are a little larger than their block: the shader's exact
  // half-open test decides coverage, so rounding at polygon edges never drops
  // or doubles a sample.
  double far_depth = 0;
  for (int c = 0; c < 8; ++c) far_depth = std::max(far_depth, std::abs(cam.depth(sb.brick.box.corner(c))));
  const double pixel = length(cam.pixel_dx()) * (cam.perspective() ? far_depth : 1.0);
  const double margin = 0.02 * (scene.whole.min_spacing() + pixel);

  // Bucket the (plane, block) pairs by plane, farthest first.
  std::vector<PlaneRange> ranges(sb.blocks.visible.size());
  std::vector<Box> grown(ranges.size());
  int64_t k_min = INT64_MAX, k_max = INT64_MIN;
  for (size_t b = 0; b < grown.size(); ++b) {
    const Box& box = sb.blocks.visible[b].box;
    grown[b] = {box.lo - Vec3{margin, margin, margin}, box.hi + Vec3{margin, margin, margin}};
    ranges[b] = planes_cutting(cam, grown[b], plane_spacing);
    if (ranges[b].empty()) continue;
    k_min = std::min(k_min, ranges[b].first);
    k_max = std::max(k_max, ranges[b].last);
  }
  if (k_max < k_min) {
    vertices.clear();
    return 0;
  }
  std::vector<size_t> start(static_cast<size_t>(k_max - k_min + 2), 0);
  for (const PlaneRange& r : ranges)
    for (int64_t k = r.first; k <= r.last; ++k) ++start[k_max - k + 1];
  for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<size_t> slices(start.back());  // block index per slice, bucketed
  for (size_t b = 0; b < ranges.size(); ++b)
    for (int64_t k = ranges[b].first; k <= ranges[b].last; ++k) slices[start[k_max - k]++] = b;
  constexpr size_t kPolygonFloats = 4 * 3 * 10;  // a hexagon's four triangles
  const size_t batch = std::max(settings.vertex_batch_floats, kPolygonFloats);
  vertices.clear();
  vertices.reserve(std::min(slices.size() * kPolygonFloats, batch));
  int64_t polygons = 0;
  Vec3 poly[6];
  // After the bucketing, start[i] is where bucket i + 1 begins.
  size_t next = 0;
  for (int64_t k = k_max; k >= k_min; --k) {
    const double depth = k * plane_spacing;
    const size_t end = start[k_max - k];
    for (; next < end; ++next) {
      const size_t block = slices[next];
      const int n = slice_polygon(cam, grown[block], depth, poly);
      polygons += n > 0;
      const Box& box = sb.blocks.visible[block].box;
      if (vertices.size() + kPolygonFloats > batch) {
        draw();
        vertices.clear();
      }
      for (int i = 1; i + 1 < n; ++i)
        for (const Vec3& p : {poly[0], poly[i], poly[i + 1]}) {
          const double v[10] = {p.x, p.y, p.z, depth, box.lo.x, box.lo.y, box.lo.z, box.hi.x, box.hi.y, box.hi.z};
          vertices.insert(vertices.end(), v, v + 10);
        }
    }
  }
  if (!vertices.empty()) draw();
  return polygons;
}

void SliceRenderer::Impl::draw_vertices() {
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size() / 10));
  // llvmpipe bins each batch into scenes that wait, in memory, for its
  // rasterizer threads: with every batch in flight, a view of 500 thousand
  // polygons held 150-200 MB more at its peak. Waiting for the batch before
  // last bounds that and keeps the binning and the rasterizing overlapped.
  batches_in_flight.push_back(glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0));
  constexpr size_t kBatchesInFlight = 2;
  while (batches_in_flight.size() > kBatchesInFlight) {
    glClientWaitSync(batches_in_flight.front(), GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
    glDeleteSync(batches_in_flight.front());
    batches_in_flight.pop_front();
  }
}

void SliceRenderer::Impl::forget_batches() {
  for (GLsync s : batches_in_flight) glDeleteSync(s);
  batches_in_flight.clear();
}

void SliceRenderer::Impl::set_uniforms(const Camera& cam, const SubBrick& sb) {
  const GLuint p = program.id();
  auto vec3 = [&](const char* name, Vec3 v) {
    glUniform3f(program.uniform(name), float(v.x), float(v.y), float(v.z));
  };
  glUseProgram(p);
  float m[16];
  for (int i = 0; i < 16; ++i) m[i] = static_cast<float>(cam.view_projection().m[i]);
  glUniformMatrix4fv(program.uniform("view_projection"), 1, GL_FALSE, m);
  glUniform1i(program.uniform("perspective"), cam.perspective() ? 1 : 0);
  if (cam.perspective()) {
    Vec3 origin, direction;
    cam.pixel_ray(0, 0, origin, direction);
    vec3("ray_base", origin);
    vec3("ray_forward", direction);
  } else {
    vec3("ray_base", cam.point_on_plane(0, 0, 0));
    vec3("ray_forward", cam.forward());
  }
  vec3("forward", cam.forward());
  if (cam.placed()) {
    auto mat3 = [&](const char* name, const Mat3& m) {
      float f[9];
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) f[c * 3 + r] = static_cast<float>(m.col[size_t(c)][r]);
      glUniformMatrix3fv(program.uniform(name), 1, GL_FALSE, f);
    };
    mat3("to_world", cam.axes());
    mat3("normal_to_world", cam.axes_inverse_transposed());
  }
  vec3("pixel_dx", cam.pixel_dx());
  vec3("pixel_dy", cam.pixel_dy());
  glUniform1f(program.uniform("plane_spacing"), static_cast<float>(plane_spacing));
  const Box tex_box = scene.whole.box_of(sb.brick.tex_lo, sb.brick.tex_hi);
  vec3("tex_origin", tex_box.lo);
  const Vec3 extent = tex_box.hi - tex_box.lo;
  vec3("tex_scale", {1 / extent.x, 1 / extent.y, 1 / extent.z});
  vec3("voxel", {scene.whole.spacing[0], scene.whole.spacing[1], scene.whole.spacing[2]});
  // Texels to table coordinates: normalized = texel * scale + offset, then
  // nodes' centres; the table's clamp to its edge clamps the normalized value.
  const int n = settings.table_nodes();
  const double to_nodes = double(n - 1) / n;
  glUniform2f(program.uniform("table_map"), float(texels.scale * to_nodes),
              float(texels.offset * to_nodes + 0.5 / n));
  if (settings.lighting) glUniform1f(program.uniform("value_scale"), float(texels.scale));
  const struct {
    const char* name;
    const GlTexture& tex;
  } units[] = {{"volume", volume_tex}, {"scalars", scalar_tex}, {"table", table_tex}, {"table2d", table2d_tex}};
  for (int u = 0; u < 4; ++u) {
    glActiveTexture(GL_TEXTURE0 + u);
    glBindTexture(units[u].tex.target(), units[u].tex.id());
    glUniform1i(program.uniform(units[u].name), u);
  }
}

// The pixels the rank's brick can cover: its projected corners, or the whole
// image when a corner is behind the eye.
ScreenRect SliceRenderer::Impl::screen_rect(const Camera& cam) const {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  const Mat4& vp = cam.view_projection();
  for (int c = 0; c < 8; ++c) {
    const Vec3 p = scene.brick.box.corner(c);
    double clip[4];
    for (int r = 0; r < 4; ++r) clip[r] = vp.at(r, 0) * p.x + vp.at(r, 1) * p.y + vp.at(r, 2) * p.z + vp.at(r, 3);
    if (clip[3] <= 0) return {0, 0, width, height};
    const double sx = (clip[0] / clip[3] * 0.5 + 0.5) * width, sy = (clip[1] / clip[3] * 0.5 + 0.5) * height;
    x0 = std::min(x0, sx), x1 = std::max(x1, sx), y0 = std::min(y0, sy), y1 = std::max(y1, sy);
  }
  ScreenRect r;
  r.x0 = static_cast<int>(std::clamp(std::floor(x0) - 1, 0.0, double(width)));
  r.y0 = static_cast<int>(std::clamp(std::floor(y0) - 1, 0.0, double(height)));
  r.x1 = static_cast<int>(std::clamp(std::ceil(x1) + 1, 0.0, double(width)));
  r.y1 = static_cast<int>(std::clamp(std::ceil(y1) + 1, 0.0, double(height)));
  return r;
}

BlockSelection drawn_blocks(const VolumeGeometry& whole, const Brick& brick, const Volume& voxels,
                            const TransferFunction& tf, const ValueRange& range, const RenderSettings& settings,
                            bool visible_parts) {
  const TableVisibility table(tf, settings.table_nodes());
  const double nodes = settings.table_nodes() - 1;
  // A hundredth of a node wider: a range that ends on a node may still get a
  // little weight of the next one from the rounding of the table's lookup.
  auto visible = [&](double lo, double hi) { return table.can_be_visible(lo - 0.01 / nodes, hi + 0.01 / nodes); };
  return select_blocks(whole, brick, voxels, settings.skip_empty ? settings.block_size : 0, settings.ghost_voxels(),
                       visible, range, visible_parts && settings.classification != Classification::preintegrated);
}

RankScene whole_volume_scene(const Volume& v, const ValueRange& range, const TransferFunction& tf) {
  RankScene s;
  s.whole = VolumeGeometry::of(v);
  s.brick.hi = s.brick.tex_hi = v.dims;
  s.brick.box = s.whole.bounds();
  s.voxels = &v;
  s.range = range;
  s.tf = &tf;
  return s;
}

SliceRenderer::SliceRenderer(const GlContext& gl, const RenderSettings& requested,
                             const RankScene& scene, int width, int height)
    : settings_(requested) {
  const auto start = Clock::now();
  if (width < 1 || height < 1 || width > gl.max_image_size() || height > gl.max_image_size())
    throw InputError("--size", "image " + std::to_string(width) + "x" + std::to_string(height) +
                                   " is outside 1.." + std::to_string(gl.max_image_size()) +
                                   " per side (this driver's limit)");
  if (settings_.frame_stretch < scene.whole.frame_stretch())
    throw std::logic_error("SliceRenderer: RenderSettings::frame_stretch is below the volume's (its ghost is too thin)");
  impl_ = std::make_unique<Impl>(scene, settings_, width, height);

  max_3d_texture_size_ = gl.max_3d_texture_size();
  impl_->upload_tables();
  cut_sub_bricks(*scene.voxels);
  setup_ms_ = ms_since(start);
}

// Sub-bricks: what fits the 3D texture limit and the texture budget, each
// with the empty-space blocks of these voxels. The only sub-brick is uploaded
// here, straight from `voxels`; several keep copies of their regions, to
// upload in turn. The only one's upload ends with glFinish, so that it is
// timed and done.
void SliceRenderer::cut_sub_bricks(const Volume& voxels) {
  const RankScene& scene = impl_->scene;
  impl_->subs.clear();
  impl_->resident = -1;
  const int max_3d = max_3d_texture_size_;
  const bool pre = settings_.classification == Classification::pre;
  // Pre-classification without lighting has no scalar texture.
  impl_->scalar_bytes = pre && !settings_.lighting ? 0 : texel_bytes_for(voxels, scene.range, settings_.texture_format);
  const int64_t bytes_per_voxel = pre ? 8 + (settings_.lighting ? impl_->scalar_bytes : 0) : impl_->scalar_bytes;
  const int64_t max_voxels = settings_.texture_budget_mb > 0
                                 ? settings_.texture_budget_mb * (int64_t(1) << 20) / bytes_per_voxel
                                 : INT64_MAX;
  const int ghost = settings_.ghost_voxels();
  Index3 owned;
  for (int a = 0; a < 3; ++a) owned[a] = scene.brick.hi[a] - scene.brick.lo[a];
  // The smallest possible sub-brick is one voxel plus its ghost layers.
  const int64_t smallest = (1 + 2 * int64_t(ghost)) * (1 + 2 * int64_t(ghost)) * (1 + 2 * int64_t(ghost));
  if (smallest > max_voxels || 1 + 2 * ghost > max_3d)
    throw InputError("--texture-budget", "too small for a brick of " + std::to_string(1 + 2 * ghost) +
                                             "^3 voxels (one voxel and a ghost layer of " + std::to_string(ghost) +
                                             "; more slices per voxel need less ghost)");
  const Index3 counts = brick_counts_for_budget(owned, max_voxels, max_3d, ghost);
  blocks_ms_ = upload_ms_ = 0;
  if (counts == Index3{1, 1, 1}) {
    // The only sub-brick is the brick, uploaded straight from `voxels`. Its
    // empty-space blocks are found on a second thread meanwhile: both only
    // read the voxels, and the upload mostly waits on the driver's fresh
    // memory, so the two overlap (0.1-0.2 s of setup at 512x512x1734).
    const Brick b = split_brick(scene.whole, scene.brick, counts, ghost).front();
    if (b.tex_lo != scene.brick.tex_lo || b.tex_hi != scene.brick.tex_hi)
      throw std::logic_error("SliceRenderer: the only sub-brick is not the brick's texture region");
    // A plain thread, joined: with std::async's thread, LeakSanitizer's
    // tracer crashed at the exit of test processes that had run it.
    BlockSelection found;
    std::exception_ptr failed;
    std::thread finder([&] {
      try {
        const auto start = Clock::now();
        found = drawn_blocks(scene.whole, b, voxels, *scene.tf, scene.range, settings_);
        blocks_ms_ = ms_since(start);
      } catch (...) {
        failed = std::current_exception();
      }
    });
    try {
      const auto start = Clock::now();
      impl_->upload(0, voxels);
      glFinish();
      upload_ms_ = ms_since(start);
    } catch (...) {
      finder.join();
      throw;
    }
    finder.join();
    if (failed) {
      impl_->resident = -1;  // no sub-brick holds the texture
      std::rethrow_exception(failed);
    }
    impl_->subs.push_back(SubBrick{b, Volume{}, std::move(found)});
    return;
  }
  for (const Brick& b : split_brick(scene.whole, scene.brick, counts, ghost)) {
    int64_t texels = 1;
    for (int a = 0; a < 3; ++a) texels *= b.tex_hi[a] - b.tex_lo[a];
    if (texels > max_voxels)
      throw InputError("--texture-budget", "too small: even a brick of single voxels does not fit");
    Index3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = b.tex_lo[a] - scene.brick.tex_lo[a];
      hi[a] = b.tex_hi[a] - scene.brick.tex_lo[a];
    }
    SubBrick sb{b, extract_region(voxels, lo, hi), {}};
    const auto start = Clock::now();
    sb.blocks = drawn_blocks(scene.whole, b, sb.voxels, *scene.tf, scene.range, settings_);
    blocks_ms_ += ms_since(start);
    impl_->subs.push_back(std::move(sb));
  }
}

int SliceRenderer::scalar_texel_bytes() const { return impl_->scalar_bytes; }

double SliceRenderer::set_voxels(const Volume& voxels) {
  const auto start = Clock::now();
  for (int a = 0; a < 3; ++a)
    if (voxels.dims[a] != impl_->scene.brick.tex_hi[a] - impl_->scene.brick.tex_lo[a])
      throw std::invalid_argument("SliceRenderer::set_voxels: not the brick's texture region");
  cut_sub_bricks(voxels);
  return ms_since(start);
}

SliceRenderer::~SliceRenderer() = default;

size_t SliceRenderer::sub_brick_count() const { return impl_->subs.size(); }
size_t SliceRenderer::blocks_total() const {
  size_t n = 0;
  for (const auto& s : impl_->subs) n += s.blocks.total;
  return n;
}
size_t SliceRenderer::blocks_visible() const {
  size_t n = 0;
  for (const auto& s : impl_->subs) n += s.blocks.visible_blocks;
  return n;
}
int64_t SliceRenderer::voxels_visible() const {
  int64_t n = 0;
  for (const auto& s : impl_->subs) n += s.blocks.visible_voxels;
  return n;
}

ScreenRect SliceRenderer::render(const Camera& cam, Image& out, FrameStats& stats) {
  Impl& im = *impl_;
  stats = {};
  if (!(cam.axes() == impl_->scene.whole.axes))
    throw std::logic_error("SliceRenderer: the camera was not built for this volume's placement (Camera(view, geometry))");
  if (cam.max_ray_stretch() > settings_.max_ray_stretch * (1 + 1e-9))
    throw std::logic_error("SliceRenderer: the camera's field of view is wider than RenderSettings::max_ray_stretch");
  im.framebuffer.bind();
  glViewport(0, 0, im.width, im.height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(im.vao);
  glBindBuffer(GL_ARRAY_BUFFER, im.vbo);
  const GLsizei stride = 10 * sizeof(float);
  const GLint sizes[4] = {3, 1, 3, 3};
  for (GLuint a = 0, offset = 0; a < 4; offset += sizes[a], ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset * sizeof(float)));
  }
  const bool count_fragments = count_samples_ && GLEW_ARB_pipeline_statistics_query;
  if (count_samples_) glBeginQuery(GL_SAMPLES_PASSED, im.query);
  if (count_fragments) glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, im.fragment_query);

  // Back to front: the farthest sub-brick first.
  const std::vector<size_t> order = front_to_back([&] {
    std::vector<Brick> b;
    for (const auto& s : im.subs) b.push_back(s.brick);
    return b;
  }(), cam);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const SubBrick& sb = im.subs[*it];
    if (sb.blocks.visible.empty()) continue;
    auto t = Clock::now();
    if (im.resident != static_cast<int>(*it)) {
      // The only sub-brick keeps no voxels: it is resident unless its upload failed.
      if (im.subs.size() == 1) throw std::runtime_error("the volume's texture is not resident (its upload failed)");
      im.upload(*it, im.subs[*it].voxels);
      glFinish();
      stats.upload_ms += ms_since(t);
    }
    t = Clock::now();
    im.set_uniforms(cam, sb);
    // Geometry is the time cutting slices; draw, handing them to GL and
    // the rasterization, until glFinish returns.
    double draw_ms = 0;
    stats.polygons += im.append_slices(cam, sb, [&] {
      const auto d = Clock::now();
      im.draw_vertices();
      draw_ms += ms_since(d);
    });
    const auto d = Clock::now();
    glFinish();
    im.forget_batches();
    draw_ms += ms_since(d);
    stats.geometry_ms += ms_since(t) - draw_ms;
    stats.draw_ms += draw_ms;
  }
  if (count_samples_) {
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint64 n = 0;
    glGetQueryObjectui64v(im.query, GL_QUERY_RESULT, &n);
    stats.samples = static_cast<int64_t>(n);
    stats.fragments = -1;
  }
  if (count_fragments) {
    glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    GLuint64 n = 0;
    glGetQueryObjectui64v(im.fragment_query, GL_QUERY_RESULT, &n);
    stats.fragments = static_cast<int64_t>(n);
  }
  check_gl("drawing the slices");

  auto t = Clock::now();
  const ScreenRect r = im.screen_rect(cam);
  if (!r.empty()) {
    std::vector<float> pixels(static_cast<size_t>(r.pixels()) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RGBA, GL_FLOAT, pixels.data());
    for (int y = r.y0; y < r.y1; ++y)
      std::copy_n(&pixels[size_t(y - r.y0) * (r.x1 - r.x0) * 4], size_t(r.x1 - r.x0) * 4, out.pixel(r.x0, y));
  }
  check_gl("reading the image back");
  stats.readback_ms = ms_since(t);
  return r;
}

}  // namespace volren
