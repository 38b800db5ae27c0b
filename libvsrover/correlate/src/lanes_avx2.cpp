// SPDX-License-Identifier: GPL-2.0-or-later
// Compiled with -mavx2 -mpopcnt (x86-64 only). AVX2 has no vector popcount, so each byte is
// counted with two 16-entry table look-ups (vpshufb on the low and high nibbles); byte counts
// are summed with vpaddb for up to 31 template lanes (31 * 8 = 248 fits a byte) and then
// widened with vpsadbw. Two vectors of four positions each are in flight per iteration.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <immintrin.h>

#include "lane_kernels_x86.h"

namespace {  // NOLINT(cert-dcl59-cpp)

inline __m256i popcountBytes(__m256i v, __m256i table, __m256i lowNibble) {
  const __m256i lo = _mm256_and_si256(v, lowNibble);
  const __m256i hi = _mm256_and_si256(_mm256_srli_epi16(v, 4), lowNibble);
  return _mm256_add_epi8(_mm256_shuffle_epi8(table, lo), _mm256_shuffle_epi8(table, hi));
}

inline __m256i load(const std::uint64_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));  // NOLINT: intrinsic load
}

// Adds the four 64-bit sums to acc[0..3] (each sum < 2^31).
inline void addSums(std::int32_t* acc, __m256i sums) {
  // Pick the low 32 bits of each 64-bit lane into the low 128 bits.
  const __m256i packed =
      _mm256_permutevar8x32_epi32(sums, _mm256_setr_epi32(0, 2, 4, 6, 0, 0, 0, 0));
  __m128i* a = reinterpret_cast<__m128i*>(acc);  // NOLINT: intrinsic store
  _mm_storeu_si128(a, _mm_add_epi32(_mm_loadu_si128(a), _mm256_castsi256_si128(packed)));
}

constexpr int kMaxByteSteps = 31;

inline void accumulateLanes(const std::uint64_t* lanes, int n, std::ptrdiff_t stride,
                            const std::uint64_t* templ, int count, std::int32_t* acc) {
  const __m256i table = _mm256_setr_epi8(0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4,  //
                                         0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4);
  const __m256i lowNibble = _mm256_set1_epi8(0x0f);
  const __m256i zero = _mm256_setzero_si256();
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    __m256i sumA = zero;
    __m256i sumB = zero;
    for (int k0 = 0; k0 < count; k0 += kMaxByteSteps) {
      const int k1 = count < k0 + kMaxByteSteps ? count : k0 + kMaxByteSteps;
      __m256i bytesA = zero;
      __m256i bytesB = zero;
      const std::uint64_t* l = lanes + i + k0 * stride;
      for (int k = k0; k < k1; ++k, l += stride) {
        const __m256i t = _mm256_set1_epi64x(static_cast<long long>(templ[k]));
        bytesA =
            _mm256_add_epi8(bytesA, popcountBytes(_mm256_xor_si256(load(l), t), table, lowNibble));
        bytesB = _mm256_add_epi8(bytesB,
                                 popcountBytes(_mm256_xor_si256(load(l + 4), t), table, lowNibble));
      }
      sumA = _mm256_add_epi64(sumA, _mm256_sad_epu8(bytesA, zero));
      sumB = _mm256_add_epi64(sumB, _mm256_sad_epu8(bytesB, zero));
    }
    addSums(acc + i, sumA);
    addSums(acc + i + 4, sumB);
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

void scoreSurfaceAvx2(const SurfaceJob& job, const SurfaceBuffers& buffers) {
  scoreSurfaceWith(job, buffers);
}

}  // namespace vsr::detail
