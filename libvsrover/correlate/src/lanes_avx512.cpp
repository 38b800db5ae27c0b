// SPDX-License-Identifier: GPL-2.0-or-later
// Compiled with -mavx512f -mavx512vpopcntdq (x86-64 only): vpopcntq counts eight 64-bit lanes
// per instruction. Up to four vectors of eight positions each are in flight per iteration.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <immintrin.h>

#include "lane_kernels_x86.h"

namespace {  // NOLINT(cert-dcl59-cpp)

inline __m512i load(const std::uint64_t* p) {
  return _mm512_loadu_si512(p);
}

// Adds eight 64-bit sums (each < 2^31) to acc[0..7].
inline void addSums(std::int32_t* acc, __m512i sums) {
  const __m256i low = _mm512_cvtepi64_epi32(sums);
  __m256i* a = reinterpret_cast<__m256i*>(acc);  // NOLINT: intrinsic store
  _mm256_storeu_si256(a, _mm256_add_epi32(_mm256_loadu_si256(a), low));
}

inline void accumulateLanes(const std::uint64_t* lanes, int n, std::ptrdiff_t stride,
                            const std::uint64_t* templ, int count, std::int32_t* acc) {
  int i = 0;
  for (; i + 32 <= n; i += 32) {
    __m512i sumA = _mm512_setzero_si512();
    __m512i sumB = _mm512_setzero_si512();
    __m512i sumC = _mm512_setzero_si512();
    __m512i sumD = _mm512_setzero_si512();
    const std::uint64_t* l = lanes + i;
    for (int k = 0; k < count; ++k, l += stride) {
      const __m512i t = _mm512_set1_epi64(static_cast<long long>(templ[k]));
      sumA = _mm512_add_epi64(sumA, _mm512_popcnt_epi64(_mm512_xor_si512(load(l), t)));
      sumB = _mm512_add_epi64(sumB, _mm512_popcnt_epi64(_mm512_xor_si512(load(l + 8), t)));
      sumC = _mm512_add_epi64(sumC, _mm512_popcnt_epi64(_mm512_xor_si512(load(l + 16), t)));
      sumD = _mm512_add_epi64(sumD, _mm512_popcnt_epi64(_mm512_xor_si512(load(l + 24), t)));
    }
    addSums(acc + i, sumA);
    addSums(acc + i + 8, sumB);
    addSums(acc + i + 16, sumC);
    addSums(acc + i + 24, sumD);
  }
  for (; i + 16 <= n; i += 16) {
    __m512i sumA = _mm512_setzero_si512();
    __m512i sumB = _mm512_setzero_si512();
    const std::uint64_t* l = lanes + i;
    for (int k = 0; k < count; ++k, l += stride) {
      const __m512i t = _mm512_set1_epi64(static_cast<long long>(templ[k]));
      sumA = _mm512_add_epi64(sumA, _mm512_popcnt_epi64(_mm512_xor_si512(load(l), t)));
      sumB = _mm512_add_epi64(sumB, _mm512_popcnt_epi64(_mm512_xor_si512(load(l + 8), t)));
    }
    addSums(acc + i, sumA);
    addSums(acc + i + 8, sumB);
  }
  for (; i + 8 <= n; i += 8) {
    __m512i sum = _mm512_setzero_si512();
    const std::uint64_t* l = lanes + i;
    for (int k = 0; k < count; ++k, l += stride) {
      const __m512i t = _mm512_set1_epi64(static_cast<long long>(templ[k]));
      sum = _mm512_add_epi64(sum, _mm512_popcnt_epi64(_mm512_xor_si512(load(l), t)));
    }
    addSums(acc + i, sum);
  }
  for (; i < n; ++i) {
    int s = 0;
    const std::uint64_t* l = lanes + i;
    for (int k = 0; k < count; ++k, l += stride) s += std::popcount(*l ^ templ[k]);
    acc[i] += s;
  }
}

}  // namespace

#include "surface_driver.inl"

namespace vsr::detail {

void scoreSurfaceAvx512(const SurfaceJob& job, const SurfaceBuffers& buffers) {
  scoreSurfaceWith(job, buffers);
}

}  // namespace vsr::detail
