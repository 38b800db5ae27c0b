// SPDX-License-Identifier: GPL-2.0-or-later
#include "box_dog.h"

#include <algorithm>

#include "vsrover/core/multiversion.h"

namespace vsr::detail {
namespace {

// Column sums of rows [first, first + n) of src, each row index clamped into the image.
void initColumns(const GrayView& src, int first, int n, std::uint16_t* c) {
  const int w = src.width();
  std::fill(c, c + w, 0);
  for (int j = first; j < first + n; ++j) {
    const std::uint8_t* s = src.row(std::clamp(j, 0, src.height() - 1));
    for (int x = 0; x < w; ++x) c[x] = static_cast<std::uint16_t>(c[x] + s[x]);
  }
}

// The column sums one row further down: + the row entering, - the row leaving (16-bit modular
// arithmetic; the true sums are non-negative and fit).
VSR_MULTIVERSION void slideColumns(const std::uint16_t* above, const std::uint8_t* in,
                                   const std::uint8_t* out, int width, std::uint16_t* c) {
  for (int x = 0; x < width; ++x) c[x] = static_cast<std::uint16_t>(above[x] + in[x] - out[x]);
}

// Border replication commutes with column sums: extend each padded row by its edge values.
void replicateEdges(std::uint16_t* padded, int pad, int width) {
  std::fill(padded, padded + pad, padded[pad]);
  std::fill(padded + pad + width, padded + pad + width + pad, padded[pad + width - 1]);
}

// s[i] = sum of n consecutive c[i ...], i in [0, count), over the whole padded image at once (one
// long loop per pass; positions whose run crosses a row end are garbage and never used). By
// doubling: level k holds runs of 2^k, then one term per set bit of n.
template <class T>
inline void runSums(const std::uint16_t* c, int n, std::ptrdiff_t count, T* levels,
                    std::ptrdiff_t levelStride, T* s) {
  int top = 0;
  while ((2 << top) <= n) ++top;
  const std::ptrdiff_t total = count + n;  // values of c that runs may read
  for (std::ptrdiff_t i = 0; i < total; ++i) levels[i] = c[i];
  for (int k = 1; k <= top; ++k) {
    const T* in = levels + (k - 1) * levelStride;
    T* out = levels + k * levelStride;
    const std::ptrdiff_t step = std::ptrdiff_t{1} << (k - 1);
    const std::ptrdiff_t m = total - (std::ptrdiff_t{1} << k) + 1;
    for (std::ptrdiff_t i = 0; i < m; ++i) out[i] = static_cast<T>(in[i] + in[i + step]);
  }
  // The top bit is always set: its level initialises s, the other set bits add.
  const T* first = levels + top * levelStride;
  for (std::ptrdiff_t i = 0; i < count; ++i) s[i] = first[i];
  std::ptrdiff_t offset = std::ptrdiff_t{1} << top;
  for (int k = top - 1; k >= 0; --k) {
    if ((n >> k) & 1) {
      const T* l = levels + k * levelStride + offset;
      for (std::ptrdiff_t i = 0; i < count; ++i) s[i] = static_cast<T>(s[i] + l[i]);
      offset += std::ptrdiff_t{1} << k;
    }
  }
}

VSR_MULTIVERSION void runSums16(const std::uint16_t* c, int n, std::ptrdiff_t count,
                                std::uint16_t* levels, std::ptrdiff_t levelStride,
                                std::uint16_t* s) {
  runSums(c, n, count, levels, levelStride, s);
}

VSR_MULTIVERSION void runSums32(const std::uint16_t* c, int n, std::ptrdiff_t count,
                                std::uint32_t* levels, std::ptrdiff_t levelStride,
                                std::uint32_t* s) {
  runSums(c, n, count, levels, levelStride, s);
}

// DoG = sum_inner * outer^2 - sum_outer * inner^2, exact in 32 bits (see dog.h).
template <class T>
inline void combine(const T* sa, const T* sb, std::uint32_t wa, std::uint32_t wb,
                    std::ptrdiff_t count, std::int32_t* out) {
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    out[i] = static_cast<std::int32_t>(static_cast<std::uint32_t>(sa[i]) * wa -
                                       static_cast<std::uint32_t>(sb[i]) * wb);
  }
}

VSR_MULTIVERSION void combine16(const std::uint16_t* sa, const std::uint16_t* sb, std::uint32_t wa,
                                std::uint32_t wb, std::ptrdiff_t count, std::int32_t* out) {
  combine(sa, sb, wa, wb, count, out);
}

VSR_MULTIVERSION void combine32(const std::uint32_t* sa, const std::uint32_t* sb, std::uint32_t wa,
                                std::uint32_t wb, std::ptrdiff_t count, std::int32_t* out) {
  combine(sa, sb, wa, wb, count, out);
}

template <class T>
void windowSumsAndCombine(
    const std::vector<std::uint16_t>& ca, const std::vector<std::uint16_t>& cb, int a, int b,
    int pad, std::ptrdiff_t count, std::vector<T>& buffer, std::vector<std::int32_t>& dog,
    void (*sums)(const std::uint16_t*, int, std::ptrdiff_t, T*, std::ptrdiff_t, T*),
    void (*comb)(const T*, const T*, std::uint32_t, std::uint32_t, std::ptrdiff_t, std::int32_t*)) {
  // Run of n starting at padded column pad - n/2 + x is the window of side n at x.
  const std::ptrdiff_t levelStride = count + b + 1;
  const auto levels = static_cast<std::size_t>(7) * static_cast<std::size_t>(levelStride);
  buffer.resize(levels + 2 * static_cast<std::size_t>(count));
  T* sa = buffer.data() + levels;
  T* sb = sa + count;
  sums(ca.data() + (pad - a / 2), a, count, buffer.data(), levelStride, sa);
  sums(cb.data() + (pad - b / 2), b, count, buffer.data(), levelStride, sb);
  comb(sa, sb, static_cast<std::uint32_t>(b * b), static_cast<std::uint32_t>(a * a), count,
       dog.data());
}

}  // namespace

void DogRows::prepare(const GrayView& src, const DogOptions& options) {
  width_ = src.width();
  height_ = src.height();
  const int a = options.inner;
  const int b = options.outer;
  // A window of side n at x covers [x - n/2, x - n/2 + n); the padding covers the outer one.
  const int pad = b / 2 + 1;
  stride_ = width_ + 2 * pad;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(stride_) * height_;
  // One spare row: runs near the end of the last row read past it (garbage, unused).
  columnsInner_.resize(static_cast<std::size_t>(n + stride_));
  columnsOuter_.resize(static_cast<std::size_t>(n + stride_));
  dog_.resize(static_cast<std::size_t>(n));

  const auto clampedRow = [&](int j) { return src.row(std::clamp(j, 0, height_ - 1)); };
  for (int y = 0; y < height_; ++y) {
    std::uint16_t* ra = columnsInner_.data() + static_cast<std::ptrdiff_t>(y) * stride_;
    std::uint16_t* rb = columnsOuter_.data() + static_cast<std::ptrdiff_t>(y) * stride_;
    if (y == 0) {
      initColumns(src, -a / 2, a, ra + pad);
      initColumns(src, -b / 2, b, rb + pad);
    } else {
      slideColumns(ra - stride_ + pad, clampedRow(y - a / 2 + a - 1), clampedRow(y - 1 - a / 2),
                   width_, ra + pad);
      slideColumns(rb - stride_ + pad, clampedRow(y - b / 2 + b - 1), clampedRow(y - 1 - b / 2),
                   width_, rb + pad);
    }
    replicateEdges(ra, pad, width_);
    replicateEdges(rb, pad, width_);
  }
  std::fill(columnsInner_.begin() + n, columnsInner_.end(), 0);
  std::fill(columnsOuter_.begin() + n, columnsOuter_.end(), 0);

  // Window sums fit 16 bits while outer^2 * 255 does (outer <= 16); 32 bits otherwise.
  if (b <= 16) {
    windowSumsAndCombine<std::uint16_t>(columnsInner_, columnsOuter_, a, b, pad, n, sums16_, dog_,
                                        &runSums16, &combine16);
  } else {
    windowSumsAndCombine<std::uint32_t>(columnsInner_, columnsOuter_, a, b, pad, n, sums32_, dog_,
                                        &runSums32, &combine32);
  }
}

}  // namespace vsr::detail
