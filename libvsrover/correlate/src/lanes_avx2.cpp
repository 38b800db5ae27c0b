// SPDX-License-Identifier: GPL-2.0-or-later
// Compiled with -mavx2 -mpopcnt (x86-64 only). AVX2 has no vector popcount, so each byte is
// counted with two 16-entry table look-ups (vpshufb on the low and high nibbles); byte counts
// are summed with vpaddb for up to 31 template lanes (31 * 8 = 248 fits a byte) and then
// widened with vpsadbw. Two vectors of four positions each are in flight per iteration.
#include <immintrin.h>

#include <bit>

#include "lane_kernels_x86.h"

namespace vsr::detail {
namespace {

inline __m256i popcountBytes(__m256i v, __m256i table, __m256i lowNibble) {
  const __m256i lo = _mm256_and_si256(v, lowNibble);
  const __m256i hi = _mm256_and_si256(_mm256_srli_epi16(v, 4), lowNibble);
  return _mm256_add_epi8(_mm256_shuffle_epi8(table, lo), _mm256_shuffle_epi8(table, hi));
}

inline void addLanes(std::int32_t* acc, __m256i sums) {
  alignas(32) std::uint64_t s[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(s), sums);  // NOLINT: intrinsic store
  for (int i = 0; i < 4; ++i) acc[i] += static_cast<std::int32_t>(s[i]);
}

constexpr int kMaxByteSteps = 31;

}  // namespace

void accumulateAvx2(const std::uint64_t* lanes, int ny, int stride, const std::uint64_t* templ,
                    int count, std::int32_t* acc) {
  const __m256i table = _mm256_setr_epi8(0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4,  //
                                         0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4);
  const __m256i lowNibble = _mm256_set1_epi8(0x0f);
  const __m256i zero = _mm256_setzero_si256();
  int y = 0;
  for (; y + 8 <= ny; y += 8) {
    __m256i sumA = zero;
    __m256i sumB = zero;
    for (int k0 = 0; k0 < count; k0 += kMaxByteSteps) {
      const int k1 = count < k0 + kMaxByteSteps ? count : k0 + kMaxByteSteps;
      __m256i bytesA = zero;
      __m256i bytesB = zero;
      const std::uint64_t* l = lanes + y + static_cast<std::ptrdiff_t>(k0) * stride;
      for (int k = k0; k < k1; ++k, l += stride) {
        const __m256i t = _mm256_set1_epi64x(static_cast<long long>(templ[k]));
        // NOLINTNEXTLINE: unaligned intrinsic loads
        const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(l));
        // NOLINTNEXTLINE
        const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(l + 4));
        bytesA = _mm256_add_epi8(bytesA, popcountBytes(_mm256_xor_si256(a, t), table, lowNibble));
        bytesB = _mm256_add_epi8(bytesB, popcountBytes(_mm256_xor_si256(b, t), table, lowNibble));
      }
      sumA = _mm256_add_epi64(sumA, _mm256_sad_epu8(bytesA, zero));
      sumB = _mm256_add_epi64(sumB, _mm256_sad_epu8(bytesB, zero));
    }
    addLanes(acc + y, sumA);
    addLanes(acc + y + 4, sumB);
  }
  for (; y < ny; ++y) {
    int s = 0;
    const std::uint64_t* l = lanes + y;
    for (int k = 0; k < count; ++k, l += stride) s += std::popcount(*l ^ templ[k]);
    acc[y] += s;
  }
}

}  // namespace vsr::detail
