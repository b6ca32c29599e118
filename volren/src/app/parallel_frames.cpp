#include "app/parallel_frames.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <cstdio>
#include <numeric>

#include "app/frame_loop.h"
#include "app/frame_pipeline.h"
#include "app/huge_pages.h"
#include "app/interrupt.h"
#include "app/rank_volume.h"
#include "composite/strategies.h"
#include "core/error.h"
#include "core/peak_memory.h"
#include "core/timing.h"
#include "io/output_file.h"

namespace volren {

namespace {

// The seed thesis's Table 9.1 columns, per frame, one value per rank.
// step_upload_ms: reading and uploading this rank's brick of a new time step.
constexpr int kColumns = 8;
constexpr const char* kColumnNames[kColumns] = {"step_upload_ms", "render_ms", "readback_ms", "sync_wait_ms",
                                                "transport_ms",   "blend_ms",  "collect_ms",  "bytes_sent"};
struct FrameBreakdown {
  std::vector<double> columns[kColumns];
  std::vector<double> readback[4];  // per rank: the screen rectangle read back, x0 y0 x1 y1
};

// What each rank rendered, for checks that compare a trace with the run:
// the partition (its kind, the volume, the grid where it is one, each
// brick's voxels and texture region).
void write_partition_json(std::FILE* f, Partition partition, const Index3& dims, const Index3& grid, int ghost,
                          const std::vector<Brick>& bricks) {
  auto triple = [&](const Index3& v) {
    std::fprintf(f, "[%lld, %lld, %lld]", static_cast<long long>(v[0]), static_cast<long long>(v[1]),
                 static_cast<long long>(v[2]));
  };
  std::fprintf(f, "\"partition\": \"%s\", \"volume\": ", partition_name(partition));
  triple(dims);
  if (partition == Partition::grid) {
    std::fprintf(f, ", \"grid\": ");
    triple(grid);
  }
  std::fprintf(f, ", \"ghost\": %d, \"bricks\": [", ghost);
  for (size_t r = 0; r < bricks.size(); ++r) {
    std::fprintf(f, "%s\n  {\"lo\": ", r ? "," : "");
    triple(bricks[r].lo);
    std::fprintf(f, ", \"hi\": ");
    triple(bricks[r].hi);
    std::fprintf(f, ", \"tex_lo\": ");
    triple(bricks[r].tex_lo);
    std::fprintf(f, ", \"tex_hi\": ");
    triple(bricks[r].tex_hi);
    std::fprintf(f, "}");
  }
  std::fprintf(f, "], ");
}

// How the ranks divided the volume, for --stats.
std::string partition_text(const RankVolume& rv) {
  char buf[160];
  if (rv.partition == Partition::work)
    std::snprintf(buf, sizeof buf, "k-d bricks of equal visible work, cut in %.0f ms", rv.partition_ms);
  else
    std::snprintf(buf, sizeof buf, "%lldx%lldx%lld bricks", static_cast<long long>(rv.grid[0]),
                  static_cast<long long>(rv.grid[1]), static_cast<long long>(rv.grid[2]));
  return buf;
}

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

// Per rank: the time from the start of main to the first frame, the part of
// it spent on the work partition, the voxels of the empty-space blocks its
// renderer draws, and the peak resident memory at the end.
struct RankCosts {
  std::vector<double> setup_ms, partition_ms, visible_voxels, peak_resident_mb;
};

void write_list(std::FILE* f, const char* name, const std::vector<double>& v) {
  std::fprintf(f, "\"%s\": [", name);
  for (size_t r = 0; r < v.size(); ++r) std::fprintf(f, "%s%.1f", r ? ", " : "", v[r]);
  std::fprintf(f, "], ");
}

void write_stats_json(const Options& o, int ranks, bool rgba8_pixels, const RankVolume& rv,
                      const std::vector<FrameBreakdown>& frames, const RankCosts& costs) {
  OutputFile out(o.stats_json);
  std::FILE* f = out.file();
  std::fprintf(f, "{\"ranks\": %d, \"strategy\": \"%s\", \"composite_threads\": %d, \"composite_pixels\": \"%s\", "
               "\"composite_sparse\": \"%s\", ", ranks, composite_strategy_name(o.composite), o.composite_threads,
               rgba8_pixels ? "rgba8" : "rgba32f", layer_format_name(o.composite_format));
  write_partition_json(f, rv.partition, rv.whole.dims, rv.grid, rv.settings.ghost_voxels(), rv.bricks);
  std::fprintf(f, "\"huge_pages\": \"%s\", ", huge_pages_state());
  write_list(f, "setup_ms", costs.setup_ms);
  write_list(f, "partition_ms", costs.partition_ms);
  write_list(f, "visible_voxels", costs.visible_voxels);
  write_list(f, "peak_resident_mb", costs.peak_resident_mb);
  std::fprintf(f, "\"frames\": [");
  for (size_t n = 0; n < frames.size(); ++n) {
    std::fprintf(f, "%s\n  {", n ? "," : "");
    for (int i = 0; i < kColumns; ++i) {
      std::fprintf(f, "%s\"%s\": [", i ? ", " : "", kColumnNames[i]);
      for (size_t r = 0; r < frames[n].columns[i].size(); ++r)
        std::fprintf(f, "%s%.4f", r ? ", " : "", frames[n].columns[i][r]);
      std::fprintf(f, "]");
    }
    std::fprintf(f, ", \"readback\": [");
    for (size_t r = 0; r < frames[n].readback[0].size(); ++r)
      std::fprintf(f, "%s[%.0f, %.0f, %.0f, %.0f]", r ? ", " : "", frames[n].readback[0][r], frames[n].readback[1][r],
                   frames[n].readback[2][r], frames[n].readback[3][r]);
    std::fprintf(f, "]}");
  }
  std::fprintf(f, "\n]}\n");
  out.commit();
}

}  // namespace

int run_parallel_frames(const Options& o, MpiSession& mpi) {
  Transport& t = mpi.transport();
  const bool root = t.rank() == 0;
  RankVolume loaded = load_rank_volume(o, mpi);
  std::vector<TransferFunction> tfs{loaded.scene.tf};
  FramePipeline pipeline(o, &mpi, std::move(loaded), std::move(tfs));
  const RankVolume& rv = pipeline.volume();
  // Built, and its warning printed, before the first frame.
  const TargetChoice& target = pipeline.target_choice(pipeline.request(o.view));
  const bool rgba8_pixels = composites_rgba8(o.composite_pixels, target.target);
  RankCosts costs;
  costs.setup_ms = mpi.gather(ms_since(kProgramStart));
  costs.partition_ms = mpi.gather(rv.partition_ms);
  costs.visible_voxels = mpi.gather(static_cast<double>(pipeline.renderer(pipeline.request(o.view)).voxels_visible()));
  if (root && o.output.stats)
    std::printf("volren: %s on %d ranks (%s), %s compositing with %s kernels on %d threads, %s pixels, sparse %s\n",
                rv.scene.description.c_str(), t.size(), partition_text(rv).c_str(),
                composite_strategy_name(o.composite), kernel_isa_name(rgba8_pixels ? fastest_isa_rgba8() : fastest_isa_rgba32f()), o.composite_threads,
                rgba8_pixels ? "rgba8" : "rgba32f", layer_format_name(o.composite_format));
  if (root && o.output.stats && target.asked != Target::rgba32f)
    std::printf("target error: %s\n", describe_target_choice(target).c_str());
  if (root && o.output.stats)
    std::printf("input: %s\n", rv.read_brick_only ? "each rank read only its brick (raw data)"
                                                  : "rank 0 read the whole volume and sent each rank its brick (compressed, ascii or built-in)");

  if (root && o.output.stats)
    std::printf("visible voxels per rank (min/mean/max): %s\n", spread(costs.visible_voxels).c_str());

  std::vector<FrameBreakdown> frames;
  const int steps = count_steps(o.scene);
  const InterruptGuard interrupt;
  int finished = 0, signal_number = 0;
  for (int f = 0; f < o.output.frames; ++f) {
    // The ranks stop together: a signal may reach some of them a frame late.
    signal_number = static_cast<int>(mpi.max_over_ranks(interrupt.signal_number()));
    if (signal_number) break;
    FrameResult r = pipeline.render(pipeline.request(frame_view(o, f, steps), f % steps));
    const FrameStats& st = r.render;
    const CompositeStats& cs = r.composite;
    const double figures[] = {r.step_upload_ms, st.geometry_ms + st.upload_ms + st.draw_ms, st.readback_ms,
                              r.sync_wait_ms, cs.transport_ms, cs.blend_ms, cs.collect_ms,
                              static_cast<double>(cs.bytes_sent)};
    FrameBreakdown fb;
    for (int i = 0; i < kColumns; ++i) fb.columns[i] = mpi.gather(figures[i]);
    const int corners[4] = {r.rect.x0, r.rect.y0, r.rect.x1, r.rect.y1};
    for (int i = 0; i < 4; ++i) fb.readback[i] = mpi.gather(corners[i]);
    if (root && o.output.stats) print_breakdown(f, fb);
    if (root) frames.push_back(std::move(fb));
    if (root && (f == 0 || writes_every_frame(o))) write_outputs(o, std::move(r.image), f);
    finished = f + 1;
  }
  costs.peak_resident_mb = mpi.gather(peak_resident_mb());
  if (root && o.output.stats)
    std::printf("setup since the start (min/mean/max over ranks) %s ms; peak resident memory %s MB; huge pages %s\n",
                spread(costs.setup_ms).c_str(), spread(costs.peak_resident_mb).c_str(), huge_pages_state());
  if (root && !o.stats_json.empty()) write_stats_json(o, t.size(), rgba8_pixels, rv, frames, costs);
  if (signal_number) return root ? report_interrupt(o, finished, signal_number) : interrupted_exit_status(signal_number);
  return 0;
}

}  // namespace volren
