// Throughput of the over kernels per instruction set (Google Benchmark):
// one 1024x1024 front image over a back image, as one compositing step.
#include <benchmark/benchmark.h>

#include <vector>

#include "composite/over_kernels.h"

namespace {

constexpr size_t kPixels = 1024 * 1024;

template <typename T>
void fill(std::vector<T>& v, T alpha_max) {
  for (size_t p = 0; p < v.size() / 4; ++p) {
    const T a = static_cast<T>((p * 37 % 256) * alpha_max / 255);
    v[p * 4 + 0] = v[p * 4 + 1] = v[p * 4 + 2] = static_cast<T>(a / 2);
    v[p * 4 + 3] = a;
  }
}

// One pass of `kernel` (a member of OverKernels) over images of T channels.
template <typename T, auto kernel>
void over(benchmark::State& state, volren::KernelIsa isa, T alpha_max) {
  if (!volren::cpu_supports(isa)) return state.SkipWithError("not supported by this CPU");
  std::vector<T> f(kPixels * 4), b(kPixels * 4), out(kPixels * 4);
  fill<T>(f, alpha_max);
  fill<T>(b, alpha_max);
  const auto run = volren::over_kernels(isa).*kernel;
  for (auto _ : state) {
    run(f.data(), b.data(), out.data(), kPixels);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * kPixels * 4 * sizeof(T) * 3);
  state.counters["Mpixel/s"] = benchmark::Counter(double(state.iterations()) * kPixels / 1e6, benchmark::Counter::kIsRate);
}

void over_rgba8(benchmark::State& state, volren::KernelIsa isa) {
  over<uint8_t, &volren::OverKernels::rgba8>(state, isa, 255);
}
void over_rgba32f(benchmark::State& state, volren::KernelIsa isa) {
  over<float, &volren::OverKernels::rgba32f>(state, isa, 1.0f);
}

}  // namespace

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
