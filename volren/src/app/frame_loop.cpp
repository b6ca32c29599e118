#include "app/frame_loop.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "app/progress.h"
#include "core/timing.h"
#include "app/scene_setup.h"
#include "io/image_writer.h"
#include "reference/ray_caster.h"
#include "render/slice_renderer.h"

namespace volren {

namespace {

int run_reference(const Options& o, const LoadedScene& scene) {
  const FieldSampler field(scene.volume, scene.range);
  ReferenceSettings rs;
  rs.samples_per_voxel = o.output.reference_rate > 0 ? o.output.reference_rate : o.render.slices_per_voxel;
  rs.lighting = o.render.lighting;
  const auto t = Clock::now();
  const Image img = render_reference(field, scene.tf, Camera(o.view, field.geometry().bounds()), rs);
  if (o.output.stats)
    std::printf("reference: %s, %g samples per voxel, %.1f ms\n", scene.description.c_str(),
                rs.samples_per_voxel, ms_since(t));
  write_outputs(o, img);
  return 0;
}

}  // namespace

ViewParams orbit_view(const Options& o, int frame) {
  ViewParams v = o.view;
  v.azimuth_deg += 360.0 * frame / o.output.frames;
  return v;
}

void write_outputs(const Options& o, Image img) {
  if (!o.output.nrrd.empty()) write_nrrd_float(o.output.nrrd, img);
  if (!o.output.png.empty()) {
    add_background(img, o.output.background);
    write_png(o.output.png, img, o.output.png_bits);
  }
}

int run_frames(const Options& o) {
  const LoadedScene scene = load_scene(o.scene);
  if (o.output.reference) return run_reference(o, scene);

  const GlContext gl(o.context);
  const RankScene rank = whole_volume_scene(scene.volume, scene.range, scene.tf);
  RenderSettings settings = o.render;
  settings.max_ray_stretch = Camera(o.view, rank.whole.bounds()).max_ray_stretch();
  SliceRenderer renderer(gl, settings, rank, o.view.width, o.view.height);
  renderer.set_count_samples(o.output.stats);
  for (const std::string& w : renderer.warnings()) std::fprintf(stderr, "volren: warning: %s\n", w.c_str());

  const RenderSettings& rs = renderer.settings();
  if (o.output.stats) {
    std::printf("volren: %s, range [%g, %g], %s on %s (%s)\n", scene.description.c_str(), scene.range.lo,
                scene.range.hi, context_platform_name(o.context), gl.renderer().c_str(),
                o.view.fov_deg > 0 ? "perspective" : "orthographic");
    std::printf("settings: %dx%d, %s, %s, %g slices/voxel, lighting %s, empty-space skipping %s\n",
                o.view.width, o.view.height, target_name(rs.target), classification_name(rs.classification),
                rs.slices_per_voxel, rs.lighting ? "on" : "off", rs.skip_empty ? "on" : "off");
    std::printf("bricks: %zu; blocks drawn: %zu of %zu (%.1f%% of the voxels); setup %.1f ms\n",
                renderer.sub_brick_count(), renderer.blocks_visible(), renderer.blocks_total(),
                100.0 * renderer.voxels_visible() / std::max<int64_t>(1, scene.volume.voxel_count()),
                renderer.setup_ms());
  }

  ProgressBar progress("rendering", o.output.frames);
  std::vector<double> frame_ms;
  for (int f = 0; f < o.output.frames; ++f) {
    const Camera cam(orbit_view(o, f), rank.whole.bounds());
    Image img(o.view.width, o.view.height);
    FrameStats st;
    const auto t = Clock::now();
    renderer.render(cam, img, st);
    frame_ms.push_back(ms_since(t));
    if (o.output.stats)
      std::printf("frame %d: geometry %.2f ms, upload %.2f ms, draw %.2f ms, readback %.2f ms, "
                  "total %.2f ms; %lld polygons, %lld fragments shaded, %lld samples blended\n",
                  f, st.geometry_ms, st.upload_ms, st.draw_ms, st.readback_ms, frame_ms.back(),
                  static_cast<long long>(st.polygons), static_cast<long long>(st.fragments),
                  static_cast<long long>(st.samples));
    progress.update(f + 1, std::to_string(static_cast<int>(frame_ms.back())) + " ms");
    if (f == 0) write_outputs(o, std::move(img));
  }
  if (o.output.stats && o.output.frames > 1) {
    const std::vector<double> warm(frame_ms.begin() + 1, frame_ms.end());
    std::printf("median frame after the first: %.2f ms (%.1f frames/s)\n", median(warm), 1000.0 / median(warm));
  }
  return 0;
}

}  // namespace volren
