#include "composite/over_kernels.h"

#include <immintrin.h>

#include <algorithm>

// Bit-identical float results across instruction sets need the same
// operations in the same order, so this file is compiled with
// -ffp-contract=off (no a*b+c contracted into an FMA in one version only).

namespace volren {

namespace {

void over_rgba8_scalar(const uint8_t* f, const uint8_t* b, uint8_t* out, size_t pixels) {
  for (size_t p = 0; p < pixels * 4; p += 4) {
    const uint32_t t = 255u - f[p + 3];
    for (int c = 0; c < 4; ++c)
      out[p + c] = static_cast<uint8_t>(std::min<uint32_t>(255u, f[p + c] + div255(b[p + c] * t)));
  }
}

void over_rgba32f_scalar(const float* f, const float* b, float* out, size_t pixels) {
  for (size_t p = 0; p < pixels * 4; p += 4) {
    const float t = 1.0f - f[p + 3];
    for (int c = 0; c < 4; ++c) out[p + c] = f[p + c] + t * b[p + c];
  }
}

// SSE2: two pixels per 16-bit half. The alpha word of each pixel is spread
// over its four channels with shufflelo/shufflehi (SSE2 has no pshufb).
// div255(back * (255 - front alpha)) on 16-bit channels.
__attribute__((target("sse2"))) inline __m128i scaled_back_sse2(__m128i f16, __m128i b16) {
  const __m128i a = _mm_shufflehi_epi16(_mm_shufflelo_epi16(f16, 0xFF), 0xFF);
  __m128i x = _mm_mullo_epi16(b16, _mm_sub_epi16(_mm_set1_epi16(255), a));
  x = _mm_add_epi16(x, _mm_set1_epi16(128));
  return _mm_srli_epi16(_mm_add_epi16(x, _mm_srli_epi16(x, 8)), 8);
}

__attribute__((target("sse2"))) inline __m128i over8_sse2(__m128i f, __m128i b) {
  const __m128i zero = _mm_setzero_si128();
  const __m128i lo = scaled_back_sse2(_mm_unpacklo_epi8(f, zero), _mm_unpacklo_epi8(b, zero));
  const __m128i hi = scaled_back_sse2(_mm_unpackhi_epi8(f, zero), _mm_unpackhi_epi8(b, zero));
  return _mm_adds_epu8(f, _mm_packus_epi16(lo, hi));
}

__attribute__((target("sse2"))) void over_rgba8_sse2(const uint8_t* f, const uint8_t* b, uint8_t* out,
                                                     size_t pixels) {
  size_t p = 0;
  for (; p + 4 <= pixels; p += 4) {
    const __m128i r = over8_sse2(_mm_loadu_si128(reinterpret_cast<const __m128i*>(f + p * 4)),
                                 _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + p * 4)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + p * 4), r);
  }
  over_rgba8_scalar(f + p * 4, b + p * 4, out + p * 4, pixels - p);
}

__attribute__((target("sse2"))) void over_rgba32f_sse2(const float* f, const float* b, float* out,
                                                       size_t pixels) {
  const __m128 one = _mm_set1_ps(1.0f);
  for (size_t p = 0; p < pixels; ++p) {
    const __m128 fv = _mm_loadu_ps(f + p * 4);
    const __m128 t = _mm_sub_ps(one, _mm_shuffle_ps(fv, fv, 0xFF));
    _mm_storeu_ps(out + p * 4, _mm_add_ps(fv, _mm_mul_ps(t, _mm_loadu_ps(b + p * 4))));
  }
}

// AVX2: the same per 128-bit lane (unpack, shuffle and pack work in lanes).
__attribute__((target("avx2"))) inline __m256i scaled_back_avx2(__m256i f16, __m256i b16) {
  const __m256i a = _mm256_shufflehi_epi16(_mm256_shufflelo_epi16(f16, 0xFF), 0xFF);
  __m256i x = _mm256_mullo_epi16(b16, _mm256_sub_epi16(_mm256_set1_epi16(255), a));
  x = _mm256_add_epi16(x, _mm256_set1_epi16(128));
  return _mm256_srli_epi16(_mm256_add_epi16(x, _mm256_srli_epi16(x, 8)), 8);
}

__attribute__((target("avx2"))) void over_rgba8_avx2(const uint8_t* f, const uint8_t* b, uint8_t* out,
                                                     size_t pixels) {
  const __m256i zero = _mm256_setzero_si256();
  size_t p = 0;
  for (; p + 8 <= pixels; p += 8) {
    const __m256i fv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(f + p * 4));
    const __m256i bv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + p * 4));
    const __m256i lo = scaled_back_avx2(_mm256_unpacklo_epi8(fv, zero), _mm256_unpacklo_epi8(bv, zero));
    const __m256i hi = scaled_back_avx2(_mm256_unpackhi_epi8(fv, zero), _mm256_unpackhi_epi8(bv, zero));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + p * 4), _mm256_adds_epu8(fv, _mm256_packus_epi16(lo, hi)));
  }
  over_rgba8_scalar(f + p * 4, b + p * 4, out + p * 4, pixels - p);
}

__attribute__((target("avx2"))) void over_rgba32f_avx2(const float* f, const float* b, float* out,
                                                       size_t pixels) {
  const __m256 one = _mm256_set1_ps(1.0f);
  size_t p = 0;
  for (; p + 2 <= pixels; p += 2) {
    const __m256 fv = _mm256_loadu_ps(f + p * 4);
    const __m256 t = _mm256_sub_ps(one, _mm256_permute_ps(fv, 0xFF));
    _mm256_storeu_ps(out + p * 4, _mm256_add_ps(fv, _mm256_mul_ps(t, _mm256_loadu_ps(b + p * 4))));
  }
  over_rgba32f_scalar(f + p * 4, b + p * 4, out + p * 4, pixels - p);
}

// AVX-512 (F for floats, BW for the 16-bit arithmetic).
__attribute__((target("avx512f,avx512bw"))) inline __m512i scaled_back_avx512(__m512i f16, __m512i b16) {
  const __m512i a = _mm512_shufflehi_epi16(_mm512_shufflelo_epi16(f16, 0xFF), 0xFF);
  __m512i x = _mm512_mullo_epi16(b16, _mm512_sub_epi16(_mm512_set1_epi16(255), a));
  x = _mm512_add_epi16(x, _mm512_set1_epi16(128));
  return _mm512_srli_epi16(_mm512_add_epi16(x, _mm512_srli_epi16(x, 8)), 8);
}

__attribute__((target("avx512f,avx512bw"))) void over_rgba8_avx512(const uint8_t* f, const uint8_t* b,
                                                                   uint8_t* out, size_t pixels) {
  const __m512i zero = _mm512_setzero_si512();
  size_t p = 0;
  for (; p + 16 <= pixels; p += 16) {
    const __m512i fv = _mm512_loadu_si512(f + p * 4);
    const __m512i bv = _mm512_loadu_si512(b + p * 4);
    const __m512i lo = scaled_back_avx512(_mm512_unpacklo_epi8(fv, zero), _mm512_unpacklo_epi8(bv, zero));
    const __m512i hi = scaled_back_avx512(_mm512_unpackhi_epi8(fv, zero), _mm512_unpackhi_epi8(bv, zero));
    _mm512_storeu_si512(out + p * 4, _mm512_adds_epu8(fv, _mm512_packus_epi16(lo, hi)));
  }
  over_rgba8_scalar(f + p * 4, b + p * 4, out + p * 4, pixels - p);
}

__attribute__((target("avx512f"))) void over_rgba32f_avx512(const float* f, const float* b, float* out,
                                                            size_t pixels) {
  const __m512 one = _mm512_set1_ps(1.0f);
  size_t p = 0;
  for (; p + 4 <= pixels; p += 4) {
    const __m512 fv = _mm512_loadu_ps(f + p * 4);
    const __m512 t = _mm512_sub_ps(one, _mm512_shuffle_ps(fv, fv, 0xFF));
    _mm512_storeu_ps(out + p * 4, _mm512_add_ps(fv, _mm512_mul_ps(t, _mm512_loadu_ps(b + p * 4))));
  }
  over_rgba32f_scalar(f + p * 4, b + p * 4, out + p * 4, pixels - p);
}

constexpr OverKernels kKernels[] = {
    {over_rgba8_scalar, over_rgba32f_scalar},
    {over_rgba8_sse2, over_rgba32f_sse2},
    {over_rgba8_avx2, over_rgba32f_avx2},
    {over_rgba8_avx512, over_rgba32f_avx512},
};

}  // namespace

const char* kernel_isa_name(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::scalar: return "scalar";
    case KernelIsa::sse2: return "sse2";
    case KernelIsa::avx2: return "avx2";
    case KernelIsa::avx512: return "avx512";
  }
  return "unknown";
}

bool cpu_supports(KernelIsa isa) {
  __builtin_cpu_init();
  switch (isa) {
    case KernelIsa::scalar: return true;
    case KernelIsa::sse2: return __builtin_cpu_supports("sse2");
    case KernelIsa::avx2: return __builtin_cpu_supports("avx2");
    case KernelIsa::avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
  }
  return false;
}

const OverKernels& over_kernels(KernelIsa isa) { return kKernels[static_cast<int>(isa)]; }

KernelIsa best_kernel_isa() { return supported_kernel_isas().back(); }

KernelIsa fastest_isa_rgba8() { return best_kernel_isa(); }

KernelIsa fastest_isa_rgba32f() {
  const KernelIsa best = best_kernel_isa();
  return best == KernelIsa::avx512 ? KernelIsa::avx2 : best;
}

const OverKernels& fastest_over_kernels() {
  static const OverKernels k{over_kernels(fastest_isa_rgba8()).rgba8, over_kernels(fastest_isa_rgba32f()).rgba32f};
  return k;
}

std::vector<KernelIsa> supported_kernel_isas() {
  std::vector<KernelIsa> out;
  for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::sse2, KernelIsa::avx2, KernelIsa::avx512})
    if (cpu_supports(isa)) out.push_back(isa);
  return out;
}

}  // namespace volren
