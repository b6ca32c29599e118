#include "app/frame_loop.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "app/frame_pipeline.h"
#include "app/huge_pages.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "core/peak_memory.h"
#include "core/timing.h"
#include "app/scene_setup.h"
#include "io/image_writer.h"
#include "reference/ray_caster.h"

namespace volren {

namespace {

int run_reference(const Options& o, const LoadedScene& scene) {
  const FieldSampler field(scene.volume, scene.range);
  ReferenceSettings rs;
  rs.samples_per_voxel = o.output.reference_rate > 0 ? o.output.reference_rate : o.render.slices_per_voxel;
  rs.lighting = o.render.lighting;
  const auto t = Clock::now();
  const Image img = render_reference(field, scene.tf, Camera(o.view, field.geometry()), rs);
  if (o.output.stats)
    std::printf("reference: %s, %g samples per voxel, %.1f ms\n", scene.description.c_str(),
                rs.samples_per_voxel, ms_since(t));
  write_outputs(o, img);
  return 0;
}

}  // namespace

ViewParams frame_view(const Options& o, int frame, int steps) {
  ViewParams v = o.view;
  if (steps == 1) v.azimuth_deg += 360.0 * frame / o.output.frames;
  return v;
}

namespace {

// "frame_%03d.png" names one file per frame; a plain name is frame 0's.
std::string frame_path(const std::string& path, int frame) {
  if (path.find('%') == std::string::npos) return path;
  char name[4096];
  std::snprintf(name, sizeof name, path.c_str(), frame);
  return name;
}

// Where setup's time went, and what the scalar texture holds.
void print_setup(const LoadedScene& scene, const SliceRenderer& renderer) {
  const int texel = renderer.scalar_texel_bytes();
  const char* texture = texel == 0   ? "none (pre-classified RGBA16F)"
                        : texel == 4 ? "float"
                        : texel == 1 ? "8-bit normalized"
                                     : "16-bit normalized";
  char upload[64];
  if (renderer.sub_brick_count() == 1)
    std::snprintf(upload, sizeof upload, "%.1f ms", renderer.upload_ms());
  else
    std::snprintf(upload, sizeof upload, "in every frame (%zu sub-bricks)", renderer.sub_brick_count());
  std::printf("setup: %.1f ms since the program started: read %.1f ms, value range %.1f ms, empty-space blocks "
              "%.1f ms, upload %s; scalar texture %s; huge pages %s (%.0f MB in use)\n",
              ms_since(kProgramStart), scene.read_ms, scene.range_ms, renderer.blocks_ms(), upload, texture,
              huge_pages_state(), huge_page_mb());
}

}  // namespace

bool writes_every_frame(const Options& o) {
  return o.output.png.find('%') != std::string::npos || o.output.nrrd.find('%') != std::string::npos;
}

int report_interrupt(const Options& o, int finished, int signal_number) {
  std::fprintf(stderr, "volren: interrupted: %d of %d frames finished%s\n", finished, o.output.frames,
               o.output.png.empty() && o.output.nrrd.empty() ? ""
               : writes_every_frame(o)                       ? ", each written"
                                                             : ", frame 0 written");
  return interrupted_exit_status(signal_number);
}

void write_outputs(const Options& o, Image img, int frame) {
  if (!o.output.nrrd.empty()) write_nrrd_float(frame_path(o.output.nrrd, frame), img);
  if (!o.output.png.empty()) {
    add_background(img, o.output.background);
    write_png(frame_path(o.output.png, frame), img, o.output.png_bits);
  }
}

int run_frames(const Options& o) {
  const int steps = count_steps(o.scene);
  if (o.output.reference) {
    const SceneOptions first = options_for_step(o.scene, 0);
    return run_reference(o, load_scene(first));
  }

  RankVolume rv = load_whole_volume(o);
  const LoadedScene& scene = rv.scene;
  const std::string description = scene.description;
  const ValueRange range = scene.range;
  std::vector<TransferFunction> tfs{scene.tf};
  FramePipeline pipeline(o, nullptr, std::move(rv), std::move(tfs));
  pipeline.set_count_samples(o.output.stats);
  const SliceRenderer& renderer = pipeline.renderer(pipeline.request(o.view));
  const TargetChoice& target = pipeline.target_choice(pipeline.request(o.view));

  const RenderSettings& rs = renderer.settings();
  if (o.output.stats) {
    const Index3& dims = pipeline.volume().whole.dims;
    std::printf("volren: %s, range [%g, %g], %s on %s (%s)\n", description.c_str(), range.lo, range.hi,
                context_platform_name(o.context), pipeline.gl().renderer().c_str(),
                o.view.fov_deg > 0 ? "perspective" : "orthographic");
    std::printf("settings: %dx%d, %s, %s, %g slices/voxel, lighting %s, empty-space skipping %s\n",
                o.view.width, o.view.height, target_name(rs.target), classification_name(rs.classification),
                rs.slices_per_voxel, rs.lighting ? "on" : "off", rs.skip_empty ? "on" : "off");
    if (target.asked != Target::rgba32f) std::printf("target error: %s\n", describe_target_choice(target).c_str());
    if (steps > 1) std::printf("time series: %d steps, one per frame; value range of step 0\n", steps);
    std::printf("bricks: %zu; blocks drawn: %zu of %zu (%.1f%% of the voxels); setup %.1f ms\n",
                renderer.sub_brick_count(), renderer.blocks_visible(), renderer.blocks_total(),
                100.0 * renderer.voxels_visible() / std::max<int64_t>(1, dims[0] * dims[1] * dims[2]),
                renderer.setup_ms());
    print_setup(pipeline.volume().scene, renderer);
  }

  ProgressBar progress("rendering", o.output.frames);
  std::vector<double> frame_ms;
  const InterruptGuard interrupt;
  for (int f = 0; f < o.output.frames && !interrupt.interrupted(); ++f) {
    FrameResult r = pipeline.render(pipeline.request(frame_view(o, f, steps), f % steps));
    if (o.output.stats && steps > 1 && f > 0)  // one step per frame: each frame after the first switches
      std::printf("step %d: read and upload %.2f ms\n", f % steps, r.step_upload_ms);
    frame_ms.push_back(r.frame_ms);
    const FrameStats& st = r.render;
    if (o.output.stats)
      std::printf("frame %d: geometry %.2f ms, upload %.2f ms, draw %.2f ms, readback %.2f ms, "
                  "total %.2f ms; %lld polygons, %lld fragments shaded, %lld samples blended\n",
                  f, st.geometry_ms, st.upload_ms, st.draw_ms, st.readback_ms, frame_ms.back(),
                  static_cast<long long>(st.polygons), static_cast<long long>(st.fragments),
                  static_cast<long long>(st.samples));
    progress.update(f + 1, std::to_string(static_cast<int>(frame_ms.back())) + " ms");
    if (f == 0 || writes_every_frame(o)) write_outputs(o, std::move(r.image), f);
  }
  if (interrupt.interrupted()) return report_interrupt(o, static_cast<int>(frame_ms.size()), interrupt.signal_number());
  if (o.output.stats && o.output.frames > 1) {
    const std::vector<double> warm(frame_ms.begin() + 1, frame_ms.end());
    std::printf("median frame after the first: %.2f ms (%.1f frames/s)\n", median(warm), 1000.0 / median(warm));
  }
  if (o.output.stats) std::printf("peak resident memory: %.0f MB\n", peak_resident_mb());
  return 0;
}

}  // namespace volren
