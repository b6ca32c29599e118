// over_kernels.h - the premultiplied over operator on whole rows of pixels.
//
//   out = front + (1 - front.alpha) * back
//
// on RGBA8 (with exact x/255 rounding) and on float32, in scalar, SSE2, AVX2
// and AVX-512 versions that give bit-identical results; the best one the CPU
// supports is chosen at run time. Kernels know nothing of ranks or MPI.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace volren {

enum class KernelIsa { scalar, sse2, avx2, avx512 };

const char* kernel_isa_name(KernelIsa isa);

// Round-to-nearest x / 255 for x = a * b with a, b in 0..255, without a
// division: (x + ((x + 128) >> 8) + 128) >> 8.
constexpr uint32_t div255(uint32_t x) { return (x + ((x + 128) >> 8) + 128) >> 8; }

struct OverKernels {
  // `pixels` RGBA pixels; out may alias front or back.
  void (*rgba8)(const uint8_t* front, const uint8_t* back, uint8_t* out, size_t pixels);
  void (*rgba32f)(const float* front, const float* back, float* out, size_t pixels);
};

// The kernel of k for the pixel type, by overload (for code templated on it).
inline void over_row(const OverKernels& k, const float* front, const float* back, float* out, size_t pixels) {
  k.rgba32f(front, back, out, pixels);
}
inline void over_row(const OverKernels& k, const uint8_t* front, const uint8_t* back, uint8_t* out, size_t pixels) {
  k.rgba8(front, back, out, pixels);
}

bool cpu_supports(KernelIsa isa);
// The kernels of one instruction set (which the CPU must support).
const OverKernels& over_kernels(KernelIsa isa);
// The widest instruction set this CPU supports.
KernelIsa best_kernel_isa();
// The kernels compositing uses: the widest set for RGBA8, but AVX2 rather
// than AVX-512 for float, whose 64-byte loads made it 0.55 of the memory
// bound against AVX2's 1.0 (bench/over_kernels). Same bits either way.
const OverKernels& fastest_over_kernels();
KernelIsa fastest_isa_rgba8();
KernelIsa fastest_isa_rgba32f();
// Every instruction set this CPU supports, scalar first.
std::vector<KernelIsa> supported_kernel_isas();

}  // namespace volren
