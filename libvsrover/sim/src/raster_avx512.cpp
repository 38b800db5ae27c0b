// SPDX-License-Identifier: GPL-2.0-or-later
// AVX-512 span kernel: sixteen pixels at a time (one level run), masked tails and stores. Same
// operations in the same order as the scalar kernel, so the same pixels.
#include <immintrin.h>

#include "raster_impl.inl"

namespace vsr::sim::detail {
namespace {

struct LevelZ {
  __m512 scale;
  __m512i wmask;
  __m512i hmask;
  __m128i wshift;
  const int* base;
};

inline LevelZ levelZ(const TexInfo& T, int L) {
  const int ws = std::max(T.log2w - L, 0);
  const int hs = std::max(T.log2h - L, 0);
  return LevelZ{_mm512_set1_ps(bitsToFloat(static_cast<std::uint32_t>(127 - L) << 23)),
                _mm512_set1_epi32(static_cast<int>((1U << ws) - 1U)),
                _mm512_set1_epi32(static_cast<int>((1U << hs) - 1U)), _mm_cvtsi32_si128(ws),
                reinterpret_cast<const int*>(T.texels + T.offsets[L])};
}

inline __m512 floor16(__m512 x) {
  return _mm512_roundscale_ps(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}

// Bilinear lookup of sixteen pixels in one level (bilinearLevel()).
inline __m512 bilinear16(const LevelZ& L, __m512 s, __m512 t) {
  const __m512 half = _mm512_set1_ps(0.5F);
  const __m512 u = _mm512_sub_ps(_mm512_mul_ps(s, L.scale), half);
  const __m512 v = _mm512_sub_ps(_mm512_mul_ps(t, L.scale), half);
  const __m512 fu = floor16(u);
  const __m512 fv = floor16(v);
  const __m512i iu = _mm512_and_si512(_mm512_cvttps_epi32(fu), L.wmask);
  const __m512i iv = _mm512_and_si512(_mm512_cvttps_epi32(fv), L.hmask);
  const __m512i idx = _mm512_add_epi32(_mm512_sll_epi32(iv, L.wshift), iu);
  const __m512i p = _mm512_i32gather_epi32(idx, L.base, 4);
  const __m512 ax = _mm512_sub_ps(u, fu);
  const __m512 ay = _mm512_sub_ps(v, fv);
  const __m512i m255 = _mm512_set1_epi32(255);
  const __m512 b0 = _mm512_cvtepi32_ps(_mm512_and_si512(p, m255));
  const __m512 b1 = _mm512_cvtepi32_ps(_mm512_and_si512(_mm512_srli_epi32(p, 8), m255));
  const __m512 b2 = _mm512_cvtepi32_ps(_mm512_and_si512(_mm512_srli_epi32(p, 16), m255));
  const __m512 b3 = _mm512_cvtepi32_ps(_mm512_srli_epi32(p, 24));
  const __m512 top = _mm512_add_ps(b0, _mm512_mul_ps(ax, _mm512_sub_ps(b1, b0)));
  const __m512 bot = _mm512_add_ps(b2, _mm512_mul_ps(ax, _mm512_sub_ps(b3, b2)));
  return _mm512_add_ps(top, _mm512_mul_ps(ay, _mm512_sub_ps(bot, top)));
}

void span16(const Triangle& tri, const SpanStart& st, int count, std::uint8_t* color,
            float* depth) {
  const TexInfo& T = *tri.tex;
  const __m512 lane = _mm512_set_ps(15.0F, 14.0F, 13.0F, 12.0F, 11.0F, 10.0F, 9.0F, 8.0F, 7.0F,
                                    6.0F, 5.0F, 4.0F, 3.0F, 2.0F, 1.0F, 0.0F);
  const __m512 one = _mm512_set1_ps(1.0F);
  const __m512 zero = _mm512_setzero_ps();
  const __m512 w0 = _mm512_set1_ps(st.w);
  const __m512 s0 = _mm512_set1_ps(st.s);
  const __m512 t0 = _mm512_set1_ps(st.t);
  const __m512 h0 = _mm512_set1_ps(st.h);
  const __m512 dw = _mm512_set1_ps(tri.w.dx);
  const __m512 ds = _mm512_set1_ps(tri.s.dx);
  const __m512 dt = _mm512_set1_ps(tri.t.dx);
  const __m512 dh = _mm512_set1_ps(tri.h.dx);
  int levelA = -1;
  int levelB = -1;
  LevelZ A{};
  LevelZ B{};
  for (int i = 0; i < count; i += kLevelRun) {
    const int n = std::min(kLevelRun, count - i);
    const __mmask16 inside = static_cast<__mmask16>((1U << n) - 1U);
    const __m512 fi = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(i)), lane);
    const __m512 w = _mm512_add_ps(w0, _mm512_mul_ps(dw, fi));
    const __m512 zb = _mm512_maskz_loadu_ps(inside, depth + i);
    const __mmask16 pass = _mm512_mask_cmp_ps_mask(inside, w, zb, _CMP_GT_OQ);
    if (pass == 0) continue;
    const ChunkLevels lv = chunkLevels(tri, st, i, count);
    const __m512 z = _mm512_div_ps(one, w);
    const __m512 s = _mm512_mul_ps(_mm512_add_ps(s0, _mm512_mul_ps(ds, fi)), z);
    const __m512 t = _mm512_mul_ps(_mm512_add_ps(t0, _mm512_mul_ps(dt, fi)), z);
    const __m512 h = _mm512_mul_ps(_mm512_add_ps(h0, _mm512_mul_ps(dh, fi)), z);
    if (lv.L0 != levelA) {
      A = levelZ(T, lv.L0);
      levelA = lv.L0;
    }
    __m512 v = bilinear16(A, s, t);
    if (lv.f > 0.0F) {
      if (lv.L1 != levelB) {
        B = levelZ(T, lv.L1);
        levelB = lv.L1;
      }
      const __m512 vb = bilinear16(B, s, t);
      v = _mm512_add_ps(v, _mm512_mul_ps(_mm512_set1_ps(lv.f), _mm512_sub_ps(vb, v)));
    }
    const __m512 o =
        _mm512_min_ps(_mm512_max_ps(_mm512_add_ps(_mm512_mul_ps(v, h), _mm512_set1_ps(0.5F)), zero),
                      _mm512_set1_ps(255.0F));
    _mm_mask_storeu_epi8(color + i, pass, _mm512_cvtusepi32_epi8(_mm512_cvttps_epi32(o)));
    _mm512_mask_storeu_ps(depth + i, pass, w);
  }
}

}  // namespace

long rasterAvx512(const Triangle& tri, const Frame& frame) {
  if (tri.mode != Mode::kNearest) {
    return walkTriangle(tri, frame,
                        [&](const SpanStart& st, int count, std::uint8_t* color, float* depth) {
                          span16(tri, st, count, color, depth);
                        });
  }
  return walkTriangle(tri, frame,
                      [&](const SpanStart& st, int count, std::uint8_t* color, float* depth) {
                        shadeScalar(tri, st, 0, count, color, depth);
                      });
}

}  // namespace vsr::sim::detail
