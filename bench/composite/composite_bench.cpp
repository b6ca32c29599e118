// Compositing under mpirun, as the seed thesis's figures 3.4, 3.5 and 6.3:
//
//   composite_bench strategies [--sizes 256,...] [--active 0.1,...] [--sparse on,off]
//                              [--radix 0,2,...] [--reps R] [--runs K]
//     every rank holds a full-viewport layer, noise inside a disc of the
//     given share of its pixels; each strategy, layer format and pixel type
//     composites it R times, K times over. One JSON line per case: the median
//     of the slowest rank's mean time, bytes and active pixels sent per rank,
//     and the direct-send model (2t + c)(N-1)/N from t (one full image sent
//     between two ranks) and c (one full image pair blended), timed in every
//     round of the runs, between the cases.
//   composite_bench volume [--reps R] [--runs K] [--sparse ...] [--radix ...] -- VOLREN_OPTIONS
//     the same, on each rank's real layer: volren's renderer draws this
//     rank's brick of the scene VOLREN_OPTIONS give (--input, --tf, --size,
//     --view, ...) once, and the strategies composite it in the bricks'
//     visibility order.
//   composite_bench p2p [--max-bytes B]
//     pairwise MPI_Sendrecv between ranks 2k and 2k+1: one JSON line per
//     message size with the one-way bandwidth.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "app/frame_pipeline.h"
#include "app/options.h"
#include "app/rank_volume.h"
#include "composite/layer.h"
#include "composite/over_kernels.h"
#include "composite/strategies.h"
#include "core/error.h"
#include "core/timing.h"
#include "parallel/mpi_transport.h"
#include "render/gl_context.h"

namespace {

using namespace volren;

// Seconds for one call of f, this rank's mean over `reps`, all ranks
// starting together.
template <typename F>
double my_mean_s(int reps, F f) {
  MPI_Barrier(MPI_COMM_WORLD);
  const double start = MPI_Wtime();
  for (int i = 0; i < reps; ++i) f();
  return (MPI_Wtime() - start) / reps;
}

// The largest of each value over the ranks.
template <size_t N>
std::array<double, N> max_over_ranks(std::array<double, N> mine) {
  std::array<double, N> worst{};
  MPI_Allreduce(mine.data(), worst.data(), int(N), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}

// Seconds for one call of f, the slowest rank's mean over `reps`.
template <typename F>
double slowest_mean_s(int reps, F f) {
  return max_over_ranks<1>({my_mean_s(reps, f)})[0];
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

// What every strategy is compared with at this size and N: the direct-send
// model (2t + c)(N-1)/N, from t (one full image sent between two ranks) and
// c (one full pair blended), measured here.
struct Model {
  double t_s = 0, c_s = 0;
  double direct_send_s(int n) const { return (2 * t_s + c_s) * (n - 1) / n; }
};

// Timings of t and c, taken in every round of a case's runs so that the
// model meets the same drift of the machine as the strategies; the model is
// their medians. c is taken on as many ranks at once as the node has cores,
// the others waiting: the ranks of a run blend at once and share the memory
// bus, but more ranks than cores share the cores too, which the table counts
// by stretching the model by N / cores.
struct ModelTimings {
  std::vector<double> t, c;

  template <typename T>
  void measure(const ImageOf<T>& mine, int n, int reps) {
    constexpr int kTimings = 3;
    const Blender blend{&fastest_over_kernels(), 1};
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    for (int i = 0; i < kTimings; ++i) t.push_back(n > 1 ? one_way_s(mine.rgba.size() * sizeof(T), reps) : 0.0);
    // Every pixel blended, active or not: the model's image is full.
    ImageOf<T> acc = mine;
    const size_t pixels = size_t(mine.width) * size_t(mine.height);
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    for (int turn = 0; turn * cores < n; ++turn) {
      MPI_Barrier(MPI_COMM_WORLD);
      if (rank / cores != turn) continue;
      for (int i = 0; i < kTimings; ++i) {
        const auto start = Clock::now();
        for (int r = 0; r < reps; ++r)
          over_row(*blend.kernels, acc.rgba.data(), mine.rgba.data(), acc.rgba.data(), pixels);
        c.push_back(ms_since(start) / 1e3 / reps);
      }
    }
  }
  // Rank 0's medians (the others blend the same image).
  Model model() const { return {median(t), median(c)}; }
};

// What every rank composites: its image, the rectangle it drew in, and the
// ranks' visibility order.
template <typename T>
struct RankLayers {
  const char* scene;  // "disc", or the volume's file
  double active;      // the active share asked for (discs), or found (the mean over ranks)
  ImageOf<T> image;
  ScreenRect valid;
  std::vector<int> order;
};

// Synthetic layers: every rank's disc covers the same pixels, so any order
// costs the same.
template <typename T>
RankLayers<T> disc_layers(int ranks, double active, ImageOf<T> image) {
  const ScreenRect whole{0, 0, image.width, image.height};
  std::vector<int> order(static_cast<size_t>(ranks));
  std::iota(order.begin(), order.end(), 0);
  return {"disc", active, std::move(image), whole, std::move(order)};
}

struct Case {
  const char* pixels;
  CompositeStrategy strategy;
  LayerFormat format;
};

// One run of a case: the slowest rank's mean time in all, the same without
// each rank's part in the final gather at rank 0 (which the model leaves
// out), that part alone (the slowest rank's), and rank 0's stats.
struct Run {
  double seconds = 0, before_gather_s = 0, gather_s = 0;
  CompositeStats stats;
};

// A case's runs, and the run whose total time is the median.
struct Timings {
  std::vector<Run> runs;
  const Run& median_run() const {
    std::vector<size_t> by_time(runs.size());
    std::iota(by_time.begin(), by_time.end(), 0);
    std::sort(by_time.begin(), by_time.end(), [&](size_t a, size_t b) { return runs[a].seconds < runs[b].seconds; });
    return runs[by_time[by_time.size() / 2]];
  }
  // Every run's total time in ms, in the order run: the runs of all cases
  // are interleaved, so run i of two cases ran close together.
  std::string list_ms() const {
    std::string list;
    for (const Run& r : runs) list += (list.empty() ? "" : ", ") + std::to_string(r.seconds * 1e3);
    return list;
  }
  double median_of(double Run::*field) const {
    std::vector<double> v;
    for (const Run& r : runs) v.push_back(r.*field);
    return median(std::move(v));
  }
};

template <typename T>
void time_case(Transport& t, const RankLayers<T>& layers, const Case& c, int reps, Timings& out) {
  const Blender blend{&fastest_over_kernels(), 1};
  const CompositeJob<T> job{&layers.image, layers.valid, layers.order, c.format};
  Run run;
  const double mine = my_mean_s(reps, [&] { composite(c.strategy, t, job, blend, &run.stats); });
  const double my_gather = run.stats.collect_ms / 1e3 / reps;
  const auto slowest = max_over_ranks<3>({mine, mine - my_gather, my_gather});
  run.seconds = slowest[0], run.before_gather_s = slowest[1], run.gather_s = slowest[2];
  out.runs.push_back(run);
}

// The mean over ranks of each value.
template <size_t N>
std::array<double, N> mean_over_ranks(std::array<double, N> mine, int ranks) {
  std::array<double, N> total{};
  MPI_Allreduce(mine.data(), total.data(), int(N), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  for (double& v : total) v /= ranks;
  return total;
}

// One JSON line: medians over the runs of the time in all, before the final
// gather and of the gather; bytes and active pixels sent per rank and the
// active pixels in each rank's layer (means over ranks); and rank 0's split
// of its time (transport, blend, and the final gather apart) in the run of
// the median time; then every run's time.
template <typename T>
void print_case(Transport& t, const RankLayers<T>& layers, const Case& c, const Model& model, int reps,
                const Timings& timings) {
  const int n = t.size();
  const CompositeStats& stats = timings.median_run().stats;
  const auto sent = mean_over_ranks<4>({double(stats.bytes_sent) / reps, double(stats.active_pixels_sent) / reps,
                                        double(stats.messages_sent) / reps, double(active_pixels_of(layers.image))},
                                       n);
  if (t.rank() == 0)
    std::printf("{\"ranks\": %d, \"size\": %d, \"layers\": \"%s\", \"strategy\": \"%s\", \"radix\": %d, "
                "\"pixels\": \"%s\", \"active\": %.3f, \"sparse\": \"%s\", \"ms\": %.3f, "
                "\"ms_before_gather\": %.3f, \"gather_ms\": %.3f, \"bytes_per_rank\": %.0f, "
                "\"active_pixels_sent_per_rank\": %.0f, \"messages_per_rank\": %.1f, "
                "\"layer_active_pixels\": %.0f, \"bytes_per_pixel\": %d, \"t_ms\": %.3f, \"c_ms\": %.3f, "
                "\"direct_model_ms\": %.3f, \"rank0_transport_ms\": %.3f, \"rank0_blend_ms\": %.3f, "
                "\"rank0_collect_ms\": %.3f, \"runs_ms\": [%s]}\n",
                n, layers.image.width, layers.scene, composite_strategy_name(c.strategy), c.strategy.radix, c.pixels,
                layers.active, layer_format_name(c.format), timings.median_of(&Run::seconds) * 1e3,
                timings.median_of(&Run::before_gather_s) * 1e3, timings.median_of(&Run::gather_s) * 1e3, sent[0],
                sent[1], sent[2], sent[3], int(4 * sizeof(T)), model.t_s * 1e3, model.c_s * 1e3,
                model.direct_send_s(n) * 1e3, stats.transport_ms / reps, stats.blend_ms / reps,
                stats.collect_ms / reps, timings.list_ms().c_str());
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
// then run 2, ...) so that the machine's drift falls on all cases alike, and
// each round starting one case later, so that no case always follows the
// same one.
template <typename T>
void strategies_for(Transport& t, const RankLayers<T>& layers, const char* pixels, const StrategyOptions& so) {
  ModelTimings model;
  std::vector<Case> cases;
  for (const CompositeStrategyInfo& info : composite_strategies())
    for (int radix : std::string(info.name) == "radixk" ? so.radix : std::vector<int>{0})
      for (const std::string& sparse : so.sparse)
        cases.push_back({pixels, parse_composite_strategy(info.name, radix), parse_layer_format(sparse)});
  std::vector<Timings> timings(cases.size());
  for (int run = 0; run < so.runs; ++run) {
    model.measure(layers.image, t.size(), so.reps);
    for (size_t j = 0; j < cases.size(); ++j) {
      const size_t i = (j + size_t(run)) % cases.size();
      time_case(t, layers, cases[i], so.reps, timings[i]);
    }
  }
  for (size_t i = 0; i < cases.size(); ++i) print_case(t, layers, cases[i], model.model(), so.reps, timings[i]);
}

// Both pixel types: float as given, and rounded to 8 bits.
void strategies_for_both(Transport& t, RankLayers<float> layers, const StrategyOptions& so) {
  RankLayers<uint8_t> eight{layers.scene, layers.active, to_rgba8(layers.image), layers.valid, layers.order};
  strategies_for(t, layers, "rgba32f", so);
  strategies_for(t, eight, "rgba8", so);
}

void strategies(MpiSession& mpi, const StrategyOptions& so) {
  Transport& t = mpi.transport();
  for (int size : so.sizes)
    for (double active : so.active) strategies_for_both(t, disc_layers(t.size(), active, layer_image(size, active, t.rank() + 1)), so);
}

// This rank's layer of the scene that volren's options describe, rendered
// once by volren's own pipeline.
void volume_strategies(MpiSession& mpi, std::vector<std::string> volren_args, const StrategyOptions& so) {
  volren_args.insert(volren_args.begin(), "volren");
  std::vector<char*> argv;
  for (std::string& a : volren_args) argv.push_back(a.data());
  const std::optional<Options> o = parse_options(static_cast<int>(argv.size()), argv.data());
  if (!o) return;
  RankVolume loaded = load_rank_volume(*o, mpi);
  std::vector<TransferFunction> tfs{loaded.scene.tf};
  FramePipeline pipeline(*o, &mpi, std::move(loaded), std::move(tfs));
  RankLayer layer = pipeline.render_layer(pipeline.request(o->view));
  Transport& t = mpi.transport();
  const double pixels = double(layer.image.width) * layer.image.height;
  const double active = mean_over_ranks<1>({double(active_pixels_of(layer.image)) / pixels}, t.size())[0];
  strategies_for_both(t, {o->scene.input.c_str(), active, std::move(layer.image), layer.rect, layer.front_to_back},
                      so);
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
  prefer_exact_texture_filtering();
  CLI::App app{"Compositing strategies and point-to-point bandwidth under mpirun (prints JSON lines)"};
  app.require_subcommand(1);
  StrategyOptions so;
  long long max_bytes = 16LL << 20;
  auto* st = app.add_subcommand("strategies", "each strategy's time and bytes per rank, beside the direct-send model");
  st->add_option("--sizes", so.sizes, "square image sizes")->delimiter(',')->check(CLI::Range(1, 8192));
  st->add_option("--active", so.active, "shares of each layer's pixels that are active")
      ->delimiter(',')->check(CLI::Range(0.0, 1.0));
  // What both strategy subcommands try, and how often.
  auto add_case_options = [&so](CLI::App* sub) {
    sub->add_option("--sparse", so.sparse, "layer formats to try: on, off, auto")->delimiter(',')
        ->check(CLI::IsMember({"on", "off", "auto"}));
    sub->add_option("--radix", so.radix, "radix-k's k values to try (0: its default)")->delimiter(',')
        ->check(CLI::Range(0, 1 << 20));
    sub->add_option("--reps", so.reps, "composites per timing")->check(CLI::Range(1, 10000));
    sub->add_option("--runs", so.runs, "timings per case (the median is printed)")->check(CLI::Range(1, 1000));
  };
  add_case_options(st);
  auto* volume = app.add_subcommand("volume", "the same, on each rank's real layer of a scene: volren's options after --");
  add_case_options(volume);
  auto* p2p = app.add_subcommand("p2p", "pairwise MPI_Sendrecv bandwidth against message size");
  p2p->add_option("--max-bytes", max_bytes, "largest message")->check(CLI::Range(1024LL, 1LL << 30));
  // volren's options, after "--", are volren's to parse.
  std::vector<std::string> volren_args;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--") {
      volren_args.assign(argv + i + 1, argv + argc);
      argc = i;
      break;
    }
  CLI11_PARSE(app, argc, argv);
  MpiSession mpi(&argc, &argv);
  try {
    if (st->parsed()) strategies(mpi, so);
    if (volume->parsed()) volume_strategies(mpi, volren_args, so);
    if (p2p->parsed()) point_to_point(max_bytes);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "composite_bench: error: %s: %s\n", e.where().c_str(), e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "composite_bench: error: %s\n", e.what());
  }
  mpi.abort(1);
  return 1;
}
