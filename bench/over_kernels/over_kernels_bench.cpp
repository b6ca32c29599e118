// Throughput of the over kernels per instruction set (Google Benchmark):
// one 1024x1024 front image over a back image, as one compositing step,
// in image pairs per second on one core. Beside them, in the same run:
// - stream3: a loop that reads two buffers and writes a third of the same
//   sizes, the memory-bandwidth bound for a kernel (summarize.py divides);
// - blend_threads: a whole layer blended with --composite-threads 1 and 2.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "composite/layer.h"
#include "composite/over_kernels.h"

namespace {

constexpr size_t kPixels = 1024 * 1024;

template <typename Pixels, typename T>
void fill(Pixels& v, T alpha_max) {
  for (size_t p = 0; p < v.size() / 4; ++p) {
    const T a = static_cast<T>((p * 37 % 256) * alpha_max / 255);
    v[p * 4 + 0] = v[p * 4 + 1] = v[p * 4 + 2] = static_cast<T>(a / 2);
    v[p * 4 + 3] = a;
  }
}

template <typename T>
void count_pairs(benchmark::State& state) {
  state.SetBytesProcessed(int64_t(state.iterations()) * kPixels * 4 * sizeof(T) * 3);
  state.counters["pairs/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

// Reads two images' bytes and writes a third: what any kernel must move.
template <typename T>
void stream3(benchmark::State& state) {
  const size_t words = kPixels * 4 * sizeof(T) / sizeof(uint64_t);
  std::vector<uint64_t> a(words, 1), b(words, 2), out(words);
  for (auto _ : state) {
    for (size_t i = 0; i < words; ++i) out[i] = a[i] + b[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  count_pairs<T>(state);
}

// A whole 1024x1024 layer behind an image, as a strategy blends it, on
// `threads` threads.
template <typename T>
void blend_threads(benchmark::State& state) {
  volren::ImageOf<T> front(1024, 1024), behind(1024, 1024);
  fill(front.rgba, sizeof(T) == 1 ? T(255) : T(1));
  fill(behind.rgba, sizeof(T) == 1 ? T(255) : T(1));
  const volren::Layer<T> back = volren::crop(behind, {0, 0, 1024, 1024});
  const volren::Blender blend{&volren::fastest_over_kernels(), static_cast<int>(state.range(0))};
  for (auto _ : state) {
    volren::composite_behind(front, back, blend);
    benchmark::DoNotOptimize(front.rgba.data());
  }
  count_pairs<T>(state);
}

// One pass of `kernel` (a member of OverKernels) over images of T channels.
template <typename T, auto kernel>
void over(benchmark::State& state, volren::KernelIsa isa, T alpha_max) {
  if (!volren::cpu_supports(isa)) return state.SkipWithError("not supported by this CPU");
  std::vector<T> f(kPixels * 4), b(kPixels * 4), out(kPixels * 4);
  fill(f, alpha_max);
  fill(b, alpha_max);
  const auto run = volren::over_kernels(isa).*kernel;
  for (auto _ : state) {
    run(f.data(), b.data(), out.data(), kPixels);
    benchmark::DoNotOptimize(out.data());
  }
  count_pairs<T>(state);
}

void over_rgba8(benchmark::State& state, volren::KernelIsa isa) {
  over<uint8_t, &volren::OverKernels::rgba8>(state, isa, 255);
}
void over_rgba32f(benchmark::State& state, volren::KernelIsa isa) {
  over<float, &volren::OverKernels::rgba32f>(state, isa, 1.0f);
}

}  // namespace

BENCHMARK_TEMPLATE(stream3, uint8_t)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(stream3, float)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(blend_threads, uint8_t)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(blend_threads, float)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

#define KERNEL_BENCH(fn, isa) BENCHMARK_CAPTURE(fn, isa, volren::KernelIsa::isa)->Unit(benchmark::kMicrosecond)
KERNEL_BENCH(over_rgba8, scalar);
KERNEL_BENCH(over_rgba8, sse2);
KERNEL_BENCH(over_rgba8, avx2);
KERNEL_BENCH(over_rgba8, avx512);
KERNEL_BENCH(over_rgba32f, scalar);
KERNEL_BENCH(over_rgba32f, sse2);
KERNEL_BENCH(over_rgba32f, avx2);
KERNEL_BENCH(over_rgba32f, avx512);

BENCHMARK_MAIN();
