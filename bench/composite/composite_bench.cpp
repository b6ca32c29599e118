// Compositing under mpirun, as the seed thesis's figures 3.4, 3.5 and 6.3:
//
//   composite_bench strategies [--sizes 256,512,...] [--reps R]
//     every rank holds a full-viewport image of premultiplied noise; each
//     strategy and pixel type composites it R times. One JSON line per case:
//     the slowest rank's mean time, the mean bytes sent per rank, and the
//     direct-send model (2t + c)(N-1)/N from t (one full image sent between
//     two ranks) and c (one full image pair blended), measured in the same run.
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

Image noise_image(int size, int seed) {
  Image img(size, size);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  for (size_t p = 0; p < img.rgba.size(); p += 4) {
    img.rgba[p + 3] = u(rng);
    for (int c = 0; c < 3; ++c) img.rgba[p + c] = img.rgba[p + 3] * u(rng);
  }
  return img;
}

template <typename T>
void run_case(MpiSession& mpi, const ImageOf<T>& mine, const char* pixels, int reps) {
  Transport& t = mpi.transport();
  const int n = t.size(), size = mine.width;
  std::vector<int> order(n);  // every rank's image is full, so any order costs the same
  std::iota(order.begin(), order.end(), 0);
  const Blender blend{&fastest_over_kernels(), 1};
  // The model's inputs: one full image between two ranks, one blend of a full pair.
  const size_t image_bytes = mine.rgba.size() * sizeof(T);
  const double t_s = n > 1 ? one_way_s(image_bytes, reps) : 0.0;
  ImageOf<T> acc = mine;
  const Layer<T> back{{0, 0, size, size}, mine.rgba};
  const auto start = Clock::now();
  for (int i = 0; i < reps; ++i) composite_behind(acc, back, blend);
  const double c_s = ms_since(start) / 1e3 / reps;
  for (const CompositeStrategyInfo& info : composite_strategies()) {
    const CompositeStrategy s{info.name};
    CompositeStats stats;
    const double seconds = slowest_mean_s(reps, [&] {
      composite(s, t, CompositeJob<T>{&mine, {0, 0, size, size}, order}, blend, &stats);
    });
    double bytes = double(stats.bytes_sent) / reps, total = 0;
    MPI_Allreduce(&bytes, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    // Rank 0's own split of its time (it also collects the image).
    if (t.rank() == 0)
      std::printf("{\"ranks\": %d, \"size\": %d, \"strategy\": \"%s\", \"pixels\": \"%s\", \"ms\": %.3f, "
                  "\"bytes_per_rank\": %.0f, \"t_ms\": %.3f, \"c_ms\": %.3f, \"direct_model_ms\": %.3f, "
                  "\"rank0_transport_ms\": %.3f, \"rank0_blend_ms\": %.3f, \"rank0_collect_ms\": %.3f}\n",
                  n, size, composite_strategy_name(s), pixels, seconds * 1e3, total / n, t_s * 1e3, c_s * 1e3,
                  (2 * t_s + c_s) * (n - 1) / n * 1e3, stats.transport_ms / reps, stats.blend_ms / reps,
                  stats.collect_ms / reps);
  }
}

void strategies(MpiSession& mpi, const std::vector<int>& sizes, int reps) {
  for (int size : sizes) {
    const Image mine = noise_image(size, mpi.transport().rank() + 1);
    run_case(mpi, mine, "rgba32f", reps);
    run_case(mpi, to_rgba8(mine), "rgba8", reps);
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
  std::vector<int> sizes{256, 512, 1024, 2048};
  int reps = 5;
  long long max_bytes = 16LL << 20;
  auto* st = app.add_subcommand("strategies", "each strategy's time and bytes per rank, beside the direct-send model");
  st->add_option("--sizes", sizes, "square image sizes")->delimiter(',')->check(CLI::Range(1, 8192));
  st->add_option("--reps", reps, "composites per case")->check(CLI::Range(1, 10000));
  auto* p2p = app.add_subcommand("p2p", "pairwise MPI_Sendrecv bandwidth against message size");
  p2p->add_option("--max-bytes", max_bytes, "largest message")->check(CLI::Range(1024LL, 1LL << 30));
  CLI11_PARSE(app, argc, argv);
  MpiSession mpi(&argc, &argv);
  if (st->parsed()) strategies(mpi, sizes, reps);
  if (p2p->parsed()) point_to_point(max_bytes);
  return 0;
}
