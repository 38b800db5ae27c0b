// SPDX-License-Identifier: GPL-2.0-or-later
// Triangle row walking shared by the span kernels; included by each kernel's .cpp so it is
// compiled with that kernel's instruction set. Everything here must give bit-identical results
// in every kernel: plain float arithmetic in a fixed order (no FMA contraction: the project
// builds in ISO C++ mode and no kernel enables -mfma).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "raster.h"

namespace vsr::sim::detail {

/// Start of a span: attribute values at pixel (c, r).
struct SpanStart {
  float w, s, t, h, lod;
};

inline float planeAt(const Plane& p, float c, float r) {
  return p.c0 + p.dx * c + p.dy * r;
}

/// Walks the rows of \p tri and calls span(start, count, color, depth) for each covered run.
/// Coverage rule: pixel centre (c, r) is covered when y_top <= r < y_bottom and
/// x_left(r) <= c < x_right(r), with edges always evaluated from their upper vertex, so
/// triangles sharing an edge neither overlap nor leave gaps.
template <class Span>
inline long walkTriangle(const Triangle& tri, const Frame& frame, Span&& span) {
  int i0 = 0;
  int i1 = 1;
  int i2 = 2;
  const auto above = [&](int a, int b) {
    return tri.y[a] < tri.y[b] || (tri.y[a] == tri.y[b] && tri.x[a] < tri.x[b]);
  };
  if (above(i1, i0)) std::swap(i0, i1);
  if (above(i2, i1)) std::swap(i1, i2);
  if (above(i1, i0)) std::swap(i0, i1);
  const float x0 = tri.x[i0];
  const float y0 = tri.y[i0];
  const float x1 = tri.x[i1];
  const float y1 = tri.y[i1];
  const float x2 = tri.x[i2];
  const float y2 = tri.y[i2];
  if (!(y2 > y0)) return 0;
  const int rBegin = std::max(0, static_cast<int>(std::ceil(y0)));
  const int rEnd = std::min(frame.height, static_cast<int>(std::ceil(y2)));
  if (rBegin >= rEnd) return 0;
  const float slope02 = (x2 - x0) / (y2 - y0);
  const float slope01 = y1 > y0 ? (x1 - x0) / (y1 - y0) : 0.0F;
  const float slope12 = y2 > y1 ? (x2 - x1) / (y2 - y1) : 0.0F;
  // Middle vertex right of the long edge: the long edge bounds the span on the left.
  const bool longLeft = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0) > 0.0F;
  const float maxX = static_cast<float>(frame.width);
  long covered = 0;
  for (int r = rBegin; r < rEnd; ++r) {
    const float yr = static_cast<float>(r);
    const float xl = x0 + (yr - y0) * slope02;
    const float xs = yr < y1 ? x0 + (yr - y0) * slope01 : x1 + (yr - y1) * slope12;
    const float left = longLeft ? xl : xs;
    const float right = longLeft ? xs : xl;
    const float cl = std::ceil(std::max(left, 0.0F));
    const float cr = std::ceil(std::min(right, maxX));
    if (!(cr > cl)) continue;
    const int c0 = static_cast<int>(cl);
    const int count = static_cast<int>(cr) - c0;
    const SpanStart st{planeAt(tri.w, cl, yr), planeAt(tri.s, cl, yr), planeAt(tri.t, cl, yr),
                       planeAt(tri.h, cl, yr), planeAt(tri.lod, cl, yr)};
    const std::size_t offset = static_cast<std::size_t>(r) * static_cast<std::size_t>(frame.width) +
                               static_cast<std::size_t>(c0);
    span(st, count, frame.color + offset, frame.depth + offset);
    covered += count;
  }
  return covered;
}

// Texture coordinates need no clamping before their conversion to int32: the renderer reduces
// each triangle's coordinates to within one texture period of its first vertex, and a pixel
// inside a triangle interpolates between its vertices' coordinates, so |s|, |t| stay far below
// 2^31 (a triangle would have to span thousands of kilometres of texture to overflow).

inline float bitsToFloat(std::uint32_t b) {
  float f = 0.0F;
  std::memcpy(&f, &b, sizeof f);
  return f;
}

/// Bilinear lookup in level L at level-0 texel coordinates (scalar reference).
inline float bilinearLevel(const TexInfo& T, int L, float s, float t) {
  const int ws = std::max(T.log2w - L, 0);
  const int hs = std::max(T.log2h - L, 0);
  const float scale = bitsToFloat(static_cast<std::uint32_t>(127 - L) << 23);  // 2^-L
  const float u = s * scale - 0.5F;
  const float v = t * scale - 0.5F;
  const float fu = std::floor(u);
  const float fv = std::floor(v);
  const std::uint32_t iu =
      static_cast<std::uint32_t>(static_cast<std::int32_t>(fu)) & ((1U << ws) - 1U);
  const std::uint32_t iv =
      static_cast<std::uint32_t>(static_cast<std::int32_t>(fv)) & ((1U << hs) - 1U);
  const std::uint32_t p = T.texels[T.offsets[L] + (iv << ws) + iu];
  const float ax = u - fu;
  const float ay = v - fv;
  const float b0 = static_cast<float>(p & 255U);
  const float b1 = static_cast<float>((p >> 8) & 255U);
  const float b2 = static_cast<float>((p >> 16) & 255U);
  const float b3 = static_cast<float>(p >> 24);
  const float top = b0 + ax * (b1 - b0);
  const float bot = b2 + ax * (b3 - b2);
  return top + ay * (bot - top);
}

inline float nearestLevel0(const TexInfo& T, float s, float t) {
  const float u = std::floor(s);
  const float v = std::floor(t);
  const std::uint32_t iu =
      static_cast<std::uint32_t>(static_cast<std::int32_t>(u)) & ((1U << T.log2w) - 1U);
  const std::uint32_t iv =
      static_cast<std::uint32_t>(static_cast<std::int32_t>(v)) & ((1U << T.log2h) - 1U);
  return static_cast<float>(T.texels[(iv << T.log2w) + iu] & 255U);
}

/// Mip levels of one run of up to eight pixels: L0 alone (f == 0) or L0 and L1 blended by f.
struct ChunkLevels {
  int L0 = 0;
  int L1 = 0;
  float f = 0.0F;
};

/// Pixels per level run: every kernel takes one set of mip levels per run of this many pixels
/// from the start of a span, so all kernels fetch from the same levels.
inline constexpr int kLevelRun = 16;

/// The levels of pixels [i, i + kLevelRun) of a span (clipped to \p count), from the
/// triangle's level plane at the middle of the run.
inline ChunkLevels chunkLevels(const Triangle& tri, const SpanStart& st, int i, int count) {
  ChunkLevels c;
  const TexInfo& T = *tri.tex;
  const int n = std::min(kLevelRun, count - i);
  const float ic = static_cast<float>(i) + static_cast<float>(n - 1) * 0.5F;
  const float lod =
      std::min(std::max(st.lod + tri.lod.dx * ic, 0.0F), static_cast<float>(T.maxLevel));
  if (tri.mode == Mode::kBilinear) {
    c.L0 = static_cast<int>(lod + 0.5F);  // NOLINT(bugprone-incorrect-roundings): lod >= 0
    c.L1 = c.L0;
    return c;
  }
  c.L0 = static_cast<int>(lod);
  c.L1 = std::min(c.L0 + 1, T.maxLevel);
  c.f = std::min(std::max((lod - static_cast<float>(c.L0) - tri.bandC0) * tri.bandK, 0.0F), 1.0F);
  if (c.f >= 1.0F) {
    c.L0 = c.L1;
    c.f = 0.0F;
  }
  return c;
}

/// Shades pixels [from, count) of a span one at a time (the scalar kernel, and the tails of the
/// vector kernels). \p from must be a multiple of kLevelRun (the level runs start there).
inline void shadeScalar(const Triangle& tri, const SpanStart& st, int from, int count,
                        std::uint8_t* color, float* depth) {
  const TexInfo& T = *tri.tex;
  ChunkLevels lv;
  for (int i = from; i < count; ++i) {
    if (tri.mode != Mode::kNearest && i % kLevelRun == 0) lv = chunkLevels(tri, st, i, count);
    const float fi = static_cast<float>(i);
    const float w = st.w + tri.w.dx * fi;
    if (!(w > depth[i])) continue;
    const float z = 1.0F / w;
    const float s = (st.s + tri.s.dx * fi) * z;
    const float t = (st.t + tri.t.dx * fi) * z;
    const float h = (st.h + tri.h.dx * fi) * z;
    float v = 0.0F;
    if (tri.mode == Mode::kNearest) {
      v = nearestLevel0(T, s, t);
    } else {
      v = bilinearLevel(T, lv.L0, s, t);
      if (lv.f > 0.0F) {
        const float vb = bilinearLevel(T, lv.L1, s, t);
        v = v + lv.f * (vb - v);
      }
    }
    const float o = std::min(std::max(v * h + 0.5F, 0.0F), 255.0F);
    color[i] = static_cast<std::uint8_t>(static_cast<int>(o));  // o >= 0: truncation, as cvttps
    depth[i] = w;
  }
}

}  // namespace vsr::sim::detail
