#include "app/frame_pipeline.h"

#include <cstdio>

#include "app/scene_setup.h"
#include "core/timing.h"
#include "render/visibility.h"

namespace volren {

namespace {

constexpr size_t kRenderersKept = 2;

}  // namespace

Image composite_frame(const Options& o, Target rendered, Transport& t, const Image& img, const ScreenRect& rect,
                      const std::vector<int>& order, const Blender& blend, CompositeStats* cs) {
  if (!composites_rgba8(o.composite_pixels, rendered))
    return composite(o.composite, t, CompositeJob<float>{&img, rect, order, o.composite_format}, blend, cs);
  const Image8 mine = to_rgba8(img, rect);  // only the rectangle can travel
  return to_float(composite(o.composite, t, CompositeJob<uint8_t>{&mine, rect, order, o.composite_format}, blend, cs));
}

FramePipeline::FramePipeline(const Options& o, MpiSession* mpi, RankVolume&& rv, std::vector<TransferFunction> tfs)
    : o_(o), mpi_(mpi), rv_(std::move(rv)), tfs_(std::move(tfs)), gl_(o.context),
      blend_{&fastest_over_kernels(), o.composite_threads} {}

FramePipeline::~FramePipeline() = default;

FrameRequest FramePipeline::request(const ViewParams& view, int step) const {
  FrameRequest r;
  r.view = view;
  r.step = step;
  r.target = o_.render.target;
  r.slices_per_voxel = o_.render.slices_per_voxel;
  return r;
}

FramePipeline::Key FramePipeline::key_of(const FrameRequest& r) {
  return {r.tf, r.view.width, r.view.height, r.target, r.slices_per_voxel};
}

void FramePipeline::set_count_samples(bool on) {
  count_samples_ = on;
  for (auto& entry : renderers_) entry.renderer->set_count_samples(on);
}

// The views of a run of one orthographic frame share its direction; any
// other run (an orbit, the viewer, perspective rays) may cross the diagonal.
int FramePipeline::longest_ray_slices(double slices_per_voxel) const {
  const bool one_direction = !o_.serve.enabled && o_.output.frames == 1 && o_.view.fov_deg <= 0;
  const Vec3 forward = Camera(o_.view, rv_.whole).forward();
  return volren::longest_ray_slices(rv_.whole, slices_per_voxel, one_direction ? &forward : nullptr);
}

SliceRenderer& FramePipeline::renderer(const FrameRequest& r, double* setup_ms) {
  return *built(r, setup_ms).renderer;
}

const TargetChoice& FramePipeline::target_choice(const FrameRequest& r) { return built(r, nullptr).target; }

FramePipeline::Built& FramePipeline::built(const FrameRequest& r, double* setup_ms) {
  const Key k = key_of(r);
  for (auto it = renderers_.begin(); it != renderers_.end(); ++it)
    if (it->key == k) {
      renderers_.splice(renderers_.begin(), renderers_, it);
      return renderers_.front();
    }
  RenderSettings s = rv_.settings;
  s.target = k.target;
  s.slices_per_voxel = k.slices_per_voxel;
  const TransferFunction& tf = tfs_.at(static_cast<size_t>(k.tf));
  const TargetChoice choice = choose_target(tf, s, longest_ray_slices(s.slices_per_voxel));
  if (setup_ms) *setup_ms += choice.ms;
  s.target = choice.target;
  // The widest ray of the command line's camera at this size: zoom and
  // field of view stay the command line's, only the size changes.
  ViewParams widest = o_.view;
  widest.width = k.width;
  widest.height = k.height;
  s.max_ray_stretch = Camera(widest, rv_.whole).max_ray_stretch();
  const RankScene scene{rv_.whole, rv_.bricks[static_cast<size_t>(rank())], &rv_.region, rv_.scene.range, &tf};
  if (renderers_.size() >= kRenderersKept) renderers_.pop_back();  // before building: one fewer texture at a time
  renderers_.push_front({k, choice, std::make_unique<SliceRenderer>(gl_, s, scene, k.width, k.height)});
  Built& entry = renderers_.front();
  entry.renderer->set_count_samples(count_samples_);
  if (setup_ms) *setup_ms += entry.renderer->setup_ms();
  const std::string& w = choice.warning;
  if (!w.empty() && rank() == 0 && warned_.insert(w).second) std::fprintf(stderr, "volren: warning: %s\n", w.c_str());
  return entry;
}

// Replaces every renderer's voxels with those of `step`; returns the time taken.
double FramePipeline::show_step(int step) {
  if (step == shown_step_) return 0;
  const auto start = Clock::now();
  const SceneOptions options = options_for_step(o_.scene, step);
  rv_.region = mpi_ ? load_step_region(options, rv_, *mpi_) : load_volume(options);
  for (auto& entry : renderers_) entry.renderer->set_voxels(rv_.region);
  shown_step_ = step;
  return ms_since(start);
}

RankLayer FramePipeline::draw_layer(SliceRenderer& renderer, const FrameRequest& r, FrameStats& stats) {
  const Camera cam(r.view, rv_.whole);
  RankLayer out{Image(r.view.width, r.view.height), {}, {}};
  out.rect = renderer.render(cam, out.image, stats);
  for (size_t rank : front_to_back(rv_.bricks, cam)) out.front_to_back.push_back(static_cast<int>(rank));
  return out;
}

RankLayer FramePipeline::render_layer(const FrameRequest& r, FrameStats* stats) {
  show_step(r.step);
  FrameStats own;
  return draw_layer(*built(r, nullptr).renderer, r, stats ? *stats : own);
}

FrameResult FramePipeline::render(const FrameRequest& r) {
  FrameResult out;
  out.step_upload_ms = show_step(r.step);
  const Built& entry = built(r, &out.setup_ms);
  out.target = entry.target.target;
  out.target_warning = entry.target.warning;
  const auto start = Clock::now();
  RankLayer mine = draw_layer(*entry.renderer, r, out.render);
  out.rect = mine.rect;
  if (!mpi_) {
    out.image = std::move(mine.image);
    out.frame_ms = ms_since(start);
    return out;
  }
  // Waiting for the slowest renderer, apart from the compositing itself.
  const auto wait_start = Clock::now();
  mpi_->barrier();
  out.sync_wait_ms = ms_since(wait_start);
  const auto composite_start = Clock::now();
  out.image = composite_frame(o_, out.target, mpi_->transport(), mine.image, mine.rect, mine.front_to_back, blend_,
                              &out.composite);
  out.composite_ms = ms_since(composite_start);
  out.frame_ms = ms_since(start);
  return out;
}

}  // namespace volren
