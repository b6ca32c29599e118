// Compositing under mpirun, as the seed thesis's figures 3.4, 3.5 and 6.3:
//
//   composite_bench strategies [--sizes 256,...] [--active 0.1,...] [--sparse on,off]
//                              [--radix 0,2,...] [--reps R] [--runs K]
//     every rank holds a full-viewport layer, noise inside a disc of the
//     given share of its pixels; each strategy, layer format and pixel type
//     composites it R times, K times over. One JSON line per case: the median
//     of the slowest rank's mean time, bytes and active pixels sent per rank,
//     and the direct-send model (2t + c)(N-1)/N from t (one full image sent
//     between two ranks) and c (one full image pair blended), measured in the
//     same run.
//   composite_bench p2p [--max-bytes B]
//     pairwise MPI_Sendrecv between ranks 2k and 2k+1: one JSON line per
//     message size with the one-way bandwidth.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "composite/layer.h"
#include "composite/over_kernels.h"
#include "composite/strategies.h"
#include "core/timing.h"
#include "parallel/mpi_transport.h"

namespace {

using namespace volren;

// Seconds for one call of f, the slowest rank's mean over `reps`.
template <typename F>
double slowest_mean_s(int reps, F f) {
  MPI_Barrier(MPI_COMM_WORLD);
  const double start = MPI_Wtime();
  for (int i = 0; i < reps; ++i) f();
  double mine = (MPI_Wtime() - start) / reps, worst = 0;
  MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}

// One-way time of `bytes` between rank 0 and 1 (a ping-pong, halved).
double one_way_s(size_t bytes, int reps) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::vector<char> buf(bytes);
  const int n = static_cast<int>(bytes);
  return slowest_mean_s(reps, [&] {
           if (rank == 0) {
             MPI_Send(buf.data(), n, MPI_BYTE, 1, 7, MPI_COMM_WORLD);
             MPI_Recv(buf.data(), n, MPI_BYTE, 1, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
           } else if (rank == 1) {
             MPI_Recv(buf.data(), n, MPI_BYTE, 0, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
             MPI_Send(buf.data(), n, MPI_BYTE, 0, 7, MPI_COMM_WORLD);
           }
         }) / 2;
}

// Premultiplied noise inside a centred disc holding `active` of the pixels
// (all of them at 1); the rest empty, as around a brick's silhouette.
Image layer_image(int size, double active, int seed) {
  Image img(size, size);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  const double r2 = active * size * size / 3.14159265358979;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double dx = x + 0.5 - 0.5 * size, dy = y + 0.5 - 0.5 * size;
      if (active < 1 && dx * dx + dy * dy > r2) continue;
      float* p = img.pixel(x, y);
      p[3] = 0.05f + 0.95f * u(rng);  // never empty
      for (int c = 0; c < 3; ++c) p[c] = p[3] * u(rng);
    }
  return img;
}

template <typename T>
long long active_pixels_of(const ImageOf<T>& img) {
  return crop(img, {0, 0, img.width, img.height}, LayerFormat::sparse).active_pixels();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// What every strategy is compared with at this size and N: the direct-send
// model (2t + c)(N-1)/N, from t (one full image sent between two ranks) and
// c (one full pair blended), measured here.
struct Model {
  double t_s = 0, c_s = 0;
  double direct_send_s(int n) const { return (2 * t_s + c_s) * (n - 1) / n; }
};

template <typename T>
Model measure_model(const ImageOf<T>& mine, int n, int reps) {
  const Blender blend{&fastest_over_kernels(), 1};
  Model m;
  m.t_s = n > 1 ? one_way_s(mine.rgba.size() * sizeof(T), reps) : 0.0;
  ImageOf<T> acc = mine;
  const Layer<T> back = crop(mine, {0, 0, mine.width, mine.height});
  const auto start = Clock::now();
  for (int i = 0; i < reps; ++i) composite_behind(acc, back, blend);
  m.c_s = ms_since(start) / 1e3 / reps;
  return m;
}

struct Case {
  const char* pixels;
  double active;
  CompositeStrategy strategy;
  LayerFormat format;
};

// One case's timings: the slowest rank's mean over `reps`, once per run,
// and the stats of its last run.
struct Timings {
  std::vector<double> seconds;
  CompositeStats stats;
};

template <typename T>
void time_case(Transport& t, const ImageOf<T>& mine, const Case& c, int reps, Timings& out) {
  const int n = t.size(), size = mine.width;
  std::vector<int> order(n);  // every rank's layer covers the same pixels, so any order costs the same
  std::iota(order.begin(), order.end(), 0);
  const Blender blend{&fastest_over_kernels(), 1};
  const CompositeJob<T> job{&mine, {0, 0, size, size}, order, c.format};
  out.stats = {};
  out.seconds.push_back(slowest_mean_s(reps, [&] { composite(c.strategy, t, job, blend, &out.stats); }));
}

// One JSON line: the median over the runs, bytes and active pixels sent per
// rank (mean over ranks), and rank 0's split of its time (transport, blend,
// and the final gather apart).
template <typename T>
void print_case(Transport& t, const ImageOf<T>& mine, const Case& c, const Model& model, int reps,
                const Timings& timings) {
  const int n = t.size(), size = mine.width;
  const CompositeStats& stats = timings.stats;
  double mine_sent[3] = {double(stats.bytes_sent) / reps, double(stats.active_pixels_sent) / reps,
                         double(stats.messages_sent) / reps};
  double total[3] = {0, 0, 0};
  MPI_Allreduce(mine_sent, total, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  const double layer_active = double(active_pixels_of(mine));
  if (t.rank() == 0)
    std::printf("{\"ranks\": %d, \"size\": %d, \"strategy\": \"%s\", \"radix\": %d, \"pixels\": \"%s\", "
                "\"active\": %.2f, \"sparse\": \"%s\", \"ms\": %.3f, \"bytes_per_rank\": %.0f, "
                "\"active_pixels_sent_per_rank\": %.0f, \"messages_per_rank\": %.1f, "
                "\"layer_active_pixels\": %.0f, \"bytes_per_pixel\": %d, \"t_ms\": %.3f, \"c_ms\": %.3f, "
                "\"direct_model_ms\": %.3f, \"rank0_transport_ms\": %.3f, \"rank0_blend_ms\": %.3f, "
                "\"rank0_collect_ms\": %.3f}\n",
                n, size, composite_strategy_name(c.strategy), c.strategy.radix, c.pixels, c.active,
                layer_format_name(c.format), median(timings.seconds) * 1e3, total[0] / n, total[1] / n, total[2] / n,
                layer_active, int(4 * sizeof(T)), model.t_s * 1e3, model.c_s * 1e3, model.direct_send_s(n) * 1e3,
                stats.transport_ms / reps, stats.blend_ms / reps, stats.collect_ms / reps);
  std::fflush(stdout);
}

struct StrategyOptions {
  std::vector<int> sizes{256, 512, 1024, 2048};
  std::vector<double> active{1.0};
  std::vector<std::string> sparse{"off"};
  std::vector<int> radix{0};
  int reps = 5, runs = 5;
};

// Every strategy and layer format, the runs interleaved (run 1 of each case,
// then run 2, ...) so that the machine's drift falls on all cases alike.
template <typename T>
void strategies_for(Transport& t, const ImageOf<T>& mine, const char* pixels, double active, const StrategyOptions& so) {
  const Model model = measure_model(mine, t.size(), so.reps);
  std::vector<Case> cases;
  for (const CompositeStrategyInfo& info : composite_strategies())
    for (int radix : std::string(info.name) == "radixk" ? so.radix : std::vector<int>{0})
      for (const std::string& sparse : so.sparse)
        cases.push_back({pixels, active, parse_composite_strategy(info.name, radix), parse_layer_format(sparse)});
  std::vector<Timings> timings(cases.size());
  for (int run = 0; run < so.runs; ++run)
    for (size_t i = 0; i < cases.size(); ++i) time_case(t, mine, cases[i], so.reps, timings[i]);
  for (size_t i = 0; i < cases.size(); ++i) print_case(t, mine, cases[i], model, so.reps, timings[i]);
}

void strategies(MpiSession& mpi, const StrategyOptions& so) {
  for (int size : so.sizes)
    for (double active : so.active) {
      const Image mine = layer_image(size, active, mpi.transport().rank() + 1);
      strategies_for(mpi.transport(), mine, "rgba32f", active, so);
      strategies_for(mpi.transport(), to_rgba8(mine), "rgba8", active, so);
    }
}

void point_to_point(long long max_bytes) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int partner = rank ^ 1;
  for (long long bytes = 1024; bytes <= max_bytes; bytes *= 4) {
    std::vector<char> out(static_cast<size_t>(bytes)), in(static_cast<size_t>(bytes));
    const int reps = static_cast<int>(std::clamp(256LL * 1024 * 1024 / bytes, 4LL, 2000LL));
    const double s = slowest_mean_s(reps, [&] {
      if (partner < size)
        MPI_Sendrecv(out.data(), int(bytes), MPI_BYTE, partner, 9, in.data(), int(bytes), MPI_BYTE, partner, 9,
                     MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    });
    if (rank == 0)
      std::printf("{\"ranks\": %d, \"bytes\": %lld, \"us\": %.2f, \"MB_per_s\": %.1f}\n", size, bytes, s * 1e6,
                  bytes / s / 1e6);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compositing strategies and point-to-point bandwidth under mpirun (prints JSON lines)"};
  app.require_subcommand(1);
  StrategyOptions so;
  long long max_bytes = 16LL << 20;
  auto* st = app.add_subcommand("strategies", "each strategy's time and bytes per rank, beside the direct-send model");
  st->add_option("--sizes", so.sizes, "square image sizes")->delimiter(',')->check(CLI::Range(1, 8192));
  st->add_option("--active", so.active, "shares of each layer's pixels that are active")
      ->delimiter(',')->check(CLI::Range(0.0, 1.0));
  st->add_option("--sparse", so.sparse, "layer formats to try: on, off, auto")->delimiter(',')
      ->check(CLI::IsMember({"on", "off", "auto"}));
  st->add_option("--radix", so.radix, "radix-k's k values to try (0: its default)")->delimiter(',')
      ->check(CLI::Range(0, 1 << 20));
  st->add_option("--reps", so.reps, "composites per timing")->check(CLI::Range(1, 10000));
  st->add_option("--runs", so.runs, "timings per case (the median is printed)")->check(CLI::Range(1, 1000));
  auto* p2p = app.add_subcommand("p2p", "pairwise MPI_Sendrecv bandwidth against message size");
  p2p->add_option("--max-bytes", max_bytes, "largest message")->check(CLI::Range(1024LL, 1LL << 30));
  CLI11_PARSE(app, argc, argv);
  MpiSession mpi(&argc, &argv);
  if (st->parsed()) strategies(mpi, so);
  if (p2p->parsed()) point_to_point(max_bytes);
  return 0;
}
