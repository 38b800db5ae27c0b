// SPDX-License-Identifier: GPL-2.0-or-later
#include "box_dog.h"

#include <algorithm>

#include "vsrover/core/multiversion.h"

namespace vsr::detail {
namespace {

// Column sums of rows [first, first + n) of src, each row index clamped into the image, written
// to out[pad .. pad + width) and replicated into the pad columns on either side.
void initColumns(const GrayView& src, int first, int n, int pad, std::uint16_t* out) {
  const int w = src.width();
  std::uint16_t* c = out + pad;
  std::fill(c, c + w, 0);
  for (int j = first; j < first + n; ++j) {
    const std::uint8_t* s = src.row(std::clamp(j, 0, src.height() - 1));
    for (int x = 0; x < w; ++x) c[x] = static_cast<std::uint16_t>(c[x] + s[x]);
  }
}

// Slides column sums down one row: + the row entering, - the row leaving (16-bit modular
// arithmetic; the true sums are non-negative and fit).
VSR_MULTIVERSION void slideColumns(std::uint16_t* c, const std::uint8_t* in,
                                   const std::uint8_t* out, int width) {
  for (int x = 0; x < width; ++x) c[x] = static_cast<std::uint16_t>(c[x] + in[x] - out[x]);
}

void replicateEdges(std::uint16_t* padded, int pad, int width) {
  std::fill(padded, padded + pad, padded[pad]);
  std::fill(padded + pad + width, padded + pad + width + pad, padded[pad + width - 1]);
}

// One doubling step: out[x] = in[x] + in[x + step] (a contiguous, vectorised pass).
template <class T>
inline void addShifted(const T* in, int step, int count, T* out) {
  for (int x = 0; x < count; ++x) out[x] = static_cast<T>(in[x] + in[x + step]);
}

// s[x] = sum of the n adjacent column sums starting at c[x], x in [0, width), by doubling:
// partial sums of 2, 4, 8, ... columns, then one term per set bit of n. About
// log2(n) + popcount(n) passes instead of n. `levels` is scratch of (log2(n) + 1) rows of
// `span` values, span >= width + n.
template <class T>
inline void windowSums(const std::uint16_t* c, int n, int width, int span, T* levels, T* s) {
  // levels row k holds sums of 2^k columns, valid for x in [0, span - 2^k].
  int top = 0;
  while ((2 << top) <= n) ++top;
  for (int x = 0; x < span; ++x) levels[x] = c[x];
  for (int k = 1; k <= top; ++k) {
    const int step = 1 << (k - 1);
    addShifted(levels + (k - 1) * span, step, span - (1 << k) + 1, levels + k * span);
  }
  // n = sum of its bits, highest first: s[x] = L_top[x] + L_j[x + 2^top] + ...
  std::fill(s, s + width, T{0});
  int offset = 0;
  for (int k = top; k >= 0; --k) {
    if ((n >> k) & 1) {
      const T* l = levels + k * span + offset;
      for (int x = 0; x < width; ++x) s[x] = static_cast<T>(s[x] + l[x]);
      offset += 1 << k;
    }
  }
}

VSR_MULTIVERSION void windowSums16(const std::uint16_t* c, int n, int width, int span,
                                   std::uint16_t* levels, std::uint16_t* s) {
  windowSums(c, n, width, span, levels, s);
}

VSR_MULTIVERSION void windowSums32(const std::uint16_t* c, int n, int width, int span,
                                   std::uint32_t* levels, std::uint32_t* s) {
  windowSums(c, n, width, span, levels, s);
}

// DoG = sum_inner * outer^2 - sum_outer * inner^2, exact in 32 bits (see dog.h).
VSR_MULTIVERSION void combine16(const std::uint16_t* sa, const std::uint16_t* sb, std::int32_t wa,
                                std::int32_t wb, int width, std::int32_t* out) {
  for (int x = 0; x < width; ++x) out[x] = sa[x] * wa - sb[x] * wb;
}

VSR_MULTIVERSION void combine32(const std::uint32_t* sa, const std::uint32_t* sb, std::uint32_t wa,
                                std::uint32_t wb, int width, std::int32_t* out) {
  for (int x = 0; x < width; ++x) out[x] = static_cast<std::int32_t>(sa[x] * wa - sb[x] * wb);
}

}  // namespace

void DogRows::prepare(const GrayView& src, const DogOptions& options) {
  const int w = src.width();
  const int h = src.height();
  const int a = options.inner;
  const int b = options.outer;
  // A window of side n at x covers [x - n/2, x - n/2 + n); the padding covers the outer one.
  const int pad = b / 2 + 1;
  const auto padded = static_cast<std::size_t>(w + 2 * pad);
  columnsInner_.resize(padded);
  columnsOuter_.resize(padded);
  dog_.reshape(w, h);
  const bool narrow = b <= 16;  // 16 * 16 * 255 < 2^16
  // Doubling levels: log2(outer) + 1 rows of `padded` values, then the two window sums.
  const auto levels = static_cast<std::size_t>(7) * padded;  // outer <= 45 < 2^6
  if (narrow) {
    sums16_.resize(levels + 2 * static_cast<std::size_t>(w));
  } else {
    sums32_.resize(levels + 2 * static_cast<std::size_t>(w));
  }
  const int span = static_cast<int>(padded);
  std::uint16_t* ca = columnsInner_.data();
  std::uint16_t* cb = columnsOuter_.data();
  const auto clampedRow = [&](int j) { return src.row(std::clamp(j, 0, h - 1)); };
  for (int y = 0; y < h; ++y) {
    if (y == 0) {
      initColumns(src, -a / 2, a, pad, ca);
      initColumns(src, -b / 2, b, pad, cb);
    } else {
      slideColumns(ca + pad, clampedRow(y - a / 2 + a - 1), clampedRow(y - 1 - a / 2), w);
      slideColumns(cb + pad, clampedRow(y - b / 2 + b - 1), clampedRow(y - 1 - b / 2), w);
    }
    replicateEdges(ca, pad, w);
    replicateEdges(cb, pad, w);
    const std::int32_t wa = b * b;  // weight of the inner sum
    const std::int32_t wb = a * a;  // weight of the outer sum
    if (narrow) {
      std::uint16_t* sa = sums16_.data() + levels;
      std::uint16_t* sb = sa + w;
      windowSums16(ca + pad - a / 2, a, w, span - (pad - a / 2), sums16_.data(), sa);
      windowSums16(cb + pad - b / 2, b, w, span - (pad - b / 2), sums16_.data(), sb);
      combine16(sa, sb, wa, wb, w, dog_.row(y));
    } else {
      std::uint32_t* sa = sums32_.data() + levels;
      std::uint32_t* sb = sa + w;
      windowSums32(ca + pad - a / 2, a, w, span - (pad - a / 2), sums32_.data(), sa);
      windowSums32(cb + pad - b / 2, b, w, span - (pad - b / 2), sums32_.data(), sb);
      combine32(sa, sb, static_cast<std::uint32_t>(wa), static_cast<std::uint32_t>(wb), w,
                dog_.row(y));
    }
  }
}

}  // namespace vsr::detail
