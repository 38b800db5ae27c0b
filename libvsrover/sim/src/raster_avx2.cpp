// SPDX-License-Identifier: GPL-2.0-or-later
// AVX2 span kernel: eight pixels at a time, texels fetched with gathers of the packed 2x2
// neighbourhoods. Same operations in the same order as the scalar kernel, so the same pixels.
#include <immintrin.h>

#include "raster_impl.inl"

namespace vsr::sim::detail {
namespace {

// One mip level, in registers.
struct LevelV {
  __m256 scale;
  __m256i wmask;
  __m256i hmask;
  __m128i wshift;
  const int* base;
};

inline LevelV levelV(const TexInfo& T, int L) {
  const int ws = std::max(T.log2w - L, 0);
  const int hs = std::max(T.log2h - L, 0);
  return LevelV{_mm256_set1_ps(bitsToFloat(static_cast<std::uint32_t>(127 - L) << 23)),
                _mm256_set1_epi32(static_cast<int>((1U << ws) - 1U)),
                _mm256_set1_epi32(static_cast<int>((1U << hs) - 1U)), _mm_cvtsi32_si128(ws),
                reinterpret_cast<const int*>(T.texels + T.offsets[L])};
}

// Bilinear lookup of eight pixels in one level (bilinearLevel()).
inline __m256 bilinear8(const LevelV& L, __m256 s, __m256 t) {
  const __m256 half = _mm256_set1_ps(0.5F);
  const __m256 u = _mm256_sub_ps(_mm256_mul_ps(s, L.scale), half);
  const __m256 v = _mm256_sub_ps(_mm256_mul_ps(t, L.scale), half);
  const __m256 fu = _mm256_floor_ps(u);
  const __m256 fv = _mm256_floor_ps(v);
  const __m256i iu = _mm256_and_si256(_mm256_cvttps_epi32(fu), L.wmask);
  const __m256i iv = _mm256_and_si256(_mm256_cvttps_epi32(fv), L.hmask);
  const __m256i idx = _mm256_add_epi32(_mm256_sll_epi32(iv, L.wshift), iu);
  const __m256i p = _mm256_i32gather_epi32(L.base, idx, 4);
  const __m256 ax = _mm256_sub_ps(u, fu);
  const __m256 ay = _mm256_sub_ps(v, fv);
  const __m256i m255 = _mm256_set1_epi32(255);
  const __m256 b0 = _mm256_cvtepi32_ps(_mm256_and_si256(p, m255));
  const __m256 b1 = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(p, 8), m255));
  const __m256 b2 = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(p, 16), m255));
  const __m256 b3 = _mm256_cvtepi32_ps(_mm256_srli_epi32(p, 24));
  const __m256 top = _mm256_add_ps(b0, _mm256_mul_ps(ax, _mm256_sub_ps(b1, b0)));
  const __m256 bot = _mm256_add_ps(b2, _mm256_mul_ps(ax, _mm256_sub_ps(b3, b2)));
  return _mm256_add_ps(top, _mm256_mul_ps(ay, _mm256_sub_ps(bot, top)));
}

// Eight int32 lanes in [0, 255] to eight bytes.
inline __m128i packBytes(__m256i q) {
  const __m128i p16 = _mm_packus_epi32(_mm256_castsi256_si128(q), _mm256_extracti128_si256(q, 1));
  return _mm_packus_epi16(p16, p16);
}

// Eight lane masks (all ones / zero) to eight byte masks.
inline __m128i packMask(__m256 m) {
  const __m256i q = _mm256_castps_si256(m);
  const __m128i p16 = _mm_packs_epi32(_mm256_castsi256_si128(q), _mm256_extracti128_si256(q, 1));
  return _mm_packs_epi16(p16, p16);
}

void span8(const Triangle& tri, const SpanStart& st, int count, std::uint8_t* color, float* depth) {
  const TexInfo& T = *tri.tex;
  const __m256 lane = _mm256_setr_ps(0.0F, 1.0F, 2.0F, 3.0F, 4.0F, 5.0F, 6.0F, 7.0F);
  const __m256 one = _mm256_set1_ps(1.0F);
  const __m256 zero = _mm256_setzero_ps();
  const __m256 w0 = _mm256_set1_ps(st.w);
  const __m256 s0 = _mm256_set1_ps(st.s);
  const __m256 t0 = _mm256_set1_ps(st.t);
  const __m256 h0 = _mm256_set1_ps(st.h);
  const __m256 dw = _mm256_set1_ps(tri.w.dx);
  const __m256 ds = _mm256_set1_ps(tri.s.dx);
  const __m256 dt = _mm256_set1_ps(tri.t.dx);
  const __m256 dh = _mm256_set1_ps(tri.h.dx);
  int levelA = -1;
  int levelB = -1;
  ChunkLevels lv;
  LevelV A{};
  LevelV B{};
  for (int i = 0; i < count; i += 8) {
    const __m256 fi = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(i)), lane);
    const __m256 w = _mm256_add_ps(w0, _mm256_mul_ps(dw, fi));
    const __m256 zb = _mm256_loadu_ps(depth + i);
    __m256 pass = _mm256_cmp_ps(w, zb, _CMP_GT_OQ);
    if (count - i < 8) {
      pass = _mm256_and_ps(
          pass, _mm256_cmp_ps(lane, _mm256_set1_ps(static_cast<float>(count - i)), _CMP_LT_OQ));
    }
    if (i % kLevelRun == 0) lv = chunkLevels(tri, st, i, count);
    const int bits = _mm256_movemask_ps(pass);
    if (bits == 0) continue;
    const __m256 z = _mm256_div_ps(one, w);
    const __m256 s = _mm256_mul_ps(_mm256_add_ps(s0, _mm256_mul_ps(ds, fi)), z);
    const __m256 t = _mm256_mul_ps(_mm256_add_ps(t0, _mm256_mul_ps(dt, fi)), z);
    const __m256 h = _mm256_mul_ps(_mm256_add_ps(h0, _mm256_mul_ps(dh, fi)), z);
    if (lv.L0 != levelA) {
      A = levelV(T, lv.L0);
      levelA = lv.L0;
    }
    __m256 v = bilinear8(A, s, t);
    if (lv.f > 0.0F) {
      if (lv.L1 != levelB) {
        B = levelV(T, lv.L1);
        levelB = lv.L1;
      }
      const __m256 vb = bilinear8(B, s, t);
      v = _mm256_add_ps(v, _mm256_mul_ps(_mm256_set1_ps(lv.f), _mm256_sub_ps(vb, v)));
    }
    const __m256 o =
        _mm256_min_ps(_mm256_max_ps(_mm256_add_ps(_mm256_mul_ps(v, h), _mm256_set1_ps(0.5F)), zero),
                      _mm256_set1_ps(255.0F));
    const __m128i bytes = packBytes(_mm256_cvttps_epi32(o));
    __m128i* out = reinterpret_cast<__m128i*>(color + i);
    if (bits == 0xFF) {
      _mm_storel_epi64(out, bytes);
      _mm256_storeu_ps(depth + i, w);
    } else {
      const __m128i old = _mm_loadl_epi64(out);
      _mm_storel_epi64(out, _mm_blendv_epi8(old, bytes, packMask(pass)));
      _mm256_storeu_ps(depth + i, _mm256_blendv_ps(zb, w, pass));
    }
  }
}

}  // namespace

long rasterAvx2(const Triangle& tri, const Frame& frame) {
  if (tri.mode != Mode::kNearest) {
    return walkTriangle(tri, frame,
                        [&](const SpanStart& st, int count, std::uint8_t* color, float* depth) {
                          span8(tri, st, count, color, depth);
                        });
  }
  return walkTriangle(tri, frame,
                      [&](const SpanStart& st, int count, std::uint8_t* color, float* depth) {
                        shadeScalar(tri, st, 0, count, color, depth);
                      });
}

void exposeRowAvx2(const std::uint8_t* in, const std::int16_t* noise, int count, float gain,
                   float offset, std::uint8_t* out) {
  const __m256 g = _mm256_set1_ps(gain);
  const __m256 off = _mm256_set1_ps(offset);
  const __m256 k = _mm256_set1_ps(1.0F / 16.0F);
  const __m256 half = _mm256_set1_ps(0.5F);
  const __m256 lo = _mm256_setzero_ps();
  const __m256 hi = _mm256_set1_ps(255.0F);
  int i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m256 x = _mm256_cvtepi32_ps(
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(in + i))));
    const __m256 n = _mm256_cvtepi32_ps(
        _mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(noise + i))));
    const __m256 v = _mm256_add_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(x, g), off), _mm256_mul_ps(n, k)), half);
    const __m256 c = _mm256_min_ps(_mm256_max_ps(v, lo), hi);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + i), packBytes(_mm256_cvttps_epi32(c)));
  }
  exposeRowScalar(in + i, noise + i, count - i, gain, offset, out + i);
}

void skyRowAvx2(std::uint8_t* color, float* depth, int count, float e0, float de, float horizon,
                float zenith) {
  const __m256 lane = _mm256_setr_ps(0.0F, 1.0F, 2.0F, 3.0F, 4.0F, 5.0F, 6.0F, 7.0F);
  const __m256 vh = _mm256_set1_ps(horizon);
  const __m256 vs = _mm256_set1_ps(zenith - horizon);
  const __m256 ve = _mm256_set1_ps(e0);
  const __m256 vd = _mm256_set1_ps(de);
  int c = 0;
  for (; c + 8 <= count; c += 8) {
    const __m256 fc = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(c)), lane);
    const __m256 e =
        _mm256_min_ps(_mm256_max_ps(_mm256_add_ps(ve, _mm256_mul_ps(vd, fc)), _mm256_setzero_ps()),
                      _mm256_set1_ps(1.0F));
    const __m256 v = _mm256_add_ps(_mm256_add_ps(vh, _mm256_mul_ps(vs, e)), _mm256_set1_ps(0.5F));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(color + c), packBytes(_mm256_cvttps_epi32(v)));
    _mm256_storeu_ps(depth + c, _mm256_setzero_ps());
  }
  for (; c < count; ++c) {
    const float e = std::min(std::max(e0 + de * static_cast<float>(c), 0.0F), 1.0F);
    const float v = horizon + (zenith - horizon) * e + 0.5F;  // >= 0: truncation rounds
    color[c] = static_cast<std::uint8_t>(static_cast<int>(v));
    depth[c] = 0.0F;
  }
}

}  // namespace vsr::sim::detail
