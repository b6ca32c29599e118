#include "app/parallel_frames.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "app/frame_loop.h"
#include "app/scene_setup.h"
#include "composite/strategies.h"
#include "core/timing.h"
#include "parallel/partition.h"
#include "render/slice_renderer.h"
#include "render/visibility.h"

namespace volren {

namespace {

// "min/mean/max" of one figure over the ranks, at rank 0.
std::string spread(const std::vector<double>& v) {
  if (v.empty()) return "";
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.2f/%.2f/%.2f", *std::min_element(v.begin(), v.end()), mean,
                *std::max_element(v.begin(), v.end()));
  return buf;
}

}  // namespace

int run_parallel_frames(const Options& o, MpiSession& mpi) {
  Transport& t = mpi.transport();
  const bool root = t.rank() == 0;
  // Every rank reads the whole file for now, and keeps only its brick.
  const LoadedScene scene = load_scene(o.scene);
  const VolumeGeometry whole = VolumeGeometry::of(scene.volume);
  RenderSettings settings = o.render;
  settings.max_ray_stretch = Camera(o.view, whole.bounds()).max_ray_stretch();
  const Index3 grid = rank_grid(scene.volume.dims, t.size());
  const std::vector<Brick> bricks = split_into_bricks(whole, grid, settings.ghost_voxels());
  const Brick& mine = bricks[static_cast<size_t>(t.rank())];
  const Volume region = extract_region(scene.volume, mine.tex_lo, mine.tex_hi);

  const GlContext gl(o.context);
  const RankScene rank{whole, mine, &region, scene.range, &scene.tf};
  SliceRenderer renderer(gl, settings, rank, o.view.width, o.view.height);
  if (root)
    for (const std::string& w : renderer.warnings()) std::fprintf(stderr, "volren: warning: %s\n", w.c_str());
  if (root && o.output.stats)
    std::printf("volren: %s on %d ranks (%lldx%lldx%lld bricks), %s compositing with %s kernels on %d threads\n",
                scene.description.c_str(), t.size(), static_cast<long long>(grid[0]),
                static_cast<long long>(grid[1]), static_cast<long long>(grid[2]),
                composite_strategy_name(o.composite), kernel_isa_name(best_kernel_isa()), o.composite_threads);

  const Blender blend{&over_kernels(best_kernel_isa()), o.composite_threads};
  for (int f = 0; f < o.output.frames; ++f) {
    const Camera cam(orbit_view(o, f), whole.bounds());
    Image img(o.view.width, o.view.height);
    FrameStats st;
    auto t0 = Clock::now();
    const ScreenRect rect = renderer.render(cam, img, st);
    const double render_ms = ms_since(t0);
    const std::vector<size_t> order = front_to_back(bricks, cam);
    CompositeStats cs;
    t0 = Clock::now();
    Image result = composite(o.composite, t, {&img, rect, std::vector<int>(order.begin(), order.end())}, blend, &cs);
    const double composite_ms = ms_since(t0);
    const auto renders = mpi.gather(render_ms), composites = mpi.gather(composite_ms);
    const auto bytes = mpi.gather(static_cast<double>(cs.bytes_sent));
    if (root && o.output.stats)
      std::printf("frame %d: render %s ms, composite %s ms, bytes sent %s (min/mean/max over ranks)\n", f,
                  spread(renders).c_str(), spread(composites).c_str(), spread(bytes).c_str());
    if (root && f == 0) write_outputs(o, std::move(result));
  }
  return 0;
}

}  // namespace volren
