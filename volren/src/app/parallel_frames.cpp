#include "app/parallel_frames.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <cstdio>
#include <numeric>

#include "app/frame_loop.h"
#include "app/scene_setup.h"
#include "composite/strategies.h"
#include "core/error.h"
#include "core/timing.h"
#include "parallel/partition.h"
#include "render/slice_renderer.h"
#include "render/visibility.h"

namespace volren {

namespace {

// The seed thesis's Table 9.1 columns, per frame, one value per rank.
constexpr int kColumns = 7;
constexpr const char* kColumnNames[kColumns] = {"render_ms", "readback_ms", "sync_wait_ms", "transport_ms",
                                                "blend_ms",  "collect_ms",  "bytes_sent"};
struct FrameBreakdown {
  std::vector<double> columns[kColumns];
};

// "min/mean/max" of one column over the ranks.
std::string spread(const std::vector<double>& v) {
  if (v.empty()) return "";
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.2f/%.2f/%.2f", *std::min_element(v.begin(), v.end()), mean,
                *std::max_element(v.begin(), v.end()));
  return buf;
}

void print_breakdown(int frame, const FrameBreakdown& fb) {
  std::printf("frame %d (min/mean/max over ranks):", frame);
  for (int i = 0; i < kColumns; ++i) std::printf(" %s %s%s", kColumnNames[i], spread(fb.columns[i]).c_str(), i + 1 < kColumns ? "," : "\n");
}

void write_stats_json(const Options& o, int ranks, const std::vector<FrameBreakdown>& frames) {
  std::FILE* f = std::fopen(o.stats_json.c_str(), "w");
  if (!f) throw InputError(o.stats_json, std::string("cannot write: ") + std::strerror(errno));
  std::fprintf(f, "{\"ranks\": %d, \"strategy\": \"%s\", \"composite_threads\": %d, \"frames\": [", ranks,
               composite_strategy_name(o.composite), o.composite_threads);
  for (size_t n = 0; n < frames.size(); ++n) {
    std::fprintf(f, "%s\n  {", n ? "," : "");
    for (int i = 0; i < kColumns; ++i) {
      std::fprintf(f, "%s\"%s\": [", i ? ", " : "", kColumnNames[i]);
      for (size_t r = 0; r < frames[n].columns[i].size(); ++r)
        std::fprintf(f, "%s%.4f", r ? ", " : "", frames[n].columns[i][r]);
      std::fprintf(f, "]");
    }
    std::fprintf(f, "}");
  }
  std::fprintf(f, "\n]}\n");
  if (std::fclose(f) != 0) throw InputError(o.stats_json, std::string("cannot write: ") + std::strerror(errno));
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
  std::vector<FrameBreakdown> frames;
  for (int f = 0; f < o.output.frames; ++f) {
    const Camera cam(orbit_view(o, f), whole.bounds());
    Image img(o.view.width, o.view.height);
    FrameStats st;
    const ScreenRect rect = renderer.render(cam, img, st);
    // Waiting for the slowest renderer, apart from the compositing itself.
    auto t0 = Clock::now();
    mpi.barrier();
    const double wait_ms = ms_since(t0);
    const std::vector<size_t> order = front_to_back(bricks, cam);
    CompositeStats cs;
    Image result = composite(o.composite, t, {&img, rect, std::vector<int>(order.begin(), order.end())}, blend, &cs);
    const double mine[] = {st.geometry_ms + st.upload_ms + st.draw_ms, st.readback_ms, wait_ms, cs.transport_ms,
                           cs.blend_ms, cs.collect_ms, static_cast<double>(cs.bytes_sent)};
    FrameBreakdown fb;
    for (int i = 0; i < kColumns; ++i) fb.columns[i] = mpi.gather(mine[i]);
    if (root && o.output.stats) print_breakdown(f, fb);
    if (root) frames.push_back(std::move(fb));
    if (root && f == 0) write_outputs(o, std::move(result));
  }
  if (root && !o.stats_json.empty()) write_stats_json(o, t.size(), frames);
  return 0;
}

}  // namespace volren
