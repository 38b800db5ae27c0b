// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/subsample.h"

#include <cstdint>
#include <cstring>
#include <vector>

#include "vsrover/core/error.h"
#include "vsrover/core/multiversion.h"

namespace vsr {
namespace {

// Exact division by a constant n, by multiply and shift for numerators below 2^24
// (Granlund-Montgomery: m = ceil(2^(24 + l) / n) with 2^l >= n); a hardware divide per output
// pixel costs more than the rest of the subsampling. Block sums stay below 2^24 while
// n <= 65536 (256 * n); larger blocks divide.
class Divider {
 public:
  explicit Divider(std::uint32_t n) : n_(n) {
    while ((std::uint64_t{1} << shift_) < n) ++shift_;
    shift_ += 24;
    multiplier_ = ((std::uint64_t{1} << shift_) + n - 1) / n;
  }
  [[nodiscard]] std::uint32_t operator()(std::uint32_t x) const {
    return n_ <= 65536 ? static_cast<std::uint32_t>((x * multiplier_) >> shift_) : x / n_;
  }
  [[nodiscard]] std::uint64_t multiplier() const { return multiplier_; }
  [[nodiscard]] int shift() const { return shift_; }

 private:
  std::uint32_t n_;
  int shift_ = 0;
  std::uint64_t multiplier_ = 0;
};

// The same for numerators below 2^15 and n <= 128 in 32-bit arithmetic (vectorises): with
// N = 15 and 2^l >= n, m = ceil(2^(N + l) / n) < 2^(N + 1) and x * m < 2^32 (checked for every
// numerator 0 .. 255 * n + n / 2 and n in 1..128 when this was written).
class SmallDivider {
 public:
  explicit SmallDivider(std::uint32_t n) {
    int l = 0;
    while ((1U << l) < n) ++l;
    shift_ = 15 + l;
    multiplier_ = static_cast<std::uint32_t>(((std::uint64_t{1} << shift_) + n - 1) / n);
  }
  [[nodiscard]] std::uint32_t multiplier32() const { return multiplier_; }
  [[nodiscard]] int shift() const { return shift_; }

 private:
  int shift_ = 0;
  std::uint32_t multiplier_ = 0;
};

// Vertical part: the column sums of ky rows of `width` pixels (16-bit while 255 * ky fits).
// Rows are added four at a time in one pass (the paper's ratio has ky = 4), so the sums are
// stored once per four rows.
VSR_MULTIVERSION void sumRows16(const GrayView& src, int firstRow, int ky, std::size_t width,
                                std::uint16_t* sums) {
  int j = 0;
  for (; j + 4 <= ky; j += 4) {
    const std::uint8_t* r0 = src.row(firstRow + j);
    const std::uint8_t* r1 = src.row(firstRow + j + 1);
    const std::uint8_t* r2 = src.row(firstRow + j + 2);
    const std::uint8_t* r3 = src.row(firstRow + j + 3);
    if (j == 0) {
      for (std::size_t i = 0; i < width; ++i) {
        sums[i] = static_cast<std::uint16_t>(r0[i] + r1[i] + r2[i] + r3[i]);
      }
    } else {
      for (std::size_t i = 0; i < width; ++i) {
        sums[i] = static_cast<std::uint16_t>(sums[i] + r0[i] + r1[i] + r2[i] + r3[i]);
      }
    }
  }
  for (; j < ky; ++j) {
    const std::uint8_t* r = src.row(firstRow + j);
    if (j == 0) {
      for (std::size_t i = 0; i < width; ++i) sums[i] = r[i];
    } else {
      for (std::size_t i = 0; i < width; ++i) sums[i] = static_cast<std::uint16_t>(sums[i] + r[i]);
    }
  }
}

VSR_MULTIVERSION void sumRows32(const GrayView& src, int firstRow, int ky, std::size_t width,
                                std::uint32_t* sums) {
  const std::uint8_t* first = src.row(firstRow);
  for (std::size_t i = 0; i < width; ++i) sums[i] = first[i];
  for (int j = 1; j < ky; ++j) {
    const std::uint8_t* s = src.row(firstRow + j);
    for (std::size_t i = 0; i < width; ++i) sums[i] += s[i];
  }
}

// Horizontal part: sums of kx adjacent column sums, rounded to nearest. The paper's kx = 5 gets
// its own loop: strided sums do not vectorise, so it first sums every run of five adjacent
// columns (a contiguous, vectorised loop doing five times the needed additions, still cheaper),
// then picks every fifth. The block size 5 * ky <= 128 allows a 32-bit reciprocal.
VSR_MULTIVERSION void reduceColumns5(const std::uint16_t* c, int outWidth, std::uint32_t half,
                                     std::uint32_t multiplier, int shift, std::uint16_t* runs,
                                     std::uint8_t* d) {
  const int n = 5 * outWidth - 4;
  for (int x = 0; x < n; ++x) {
    runs[x] = static_cast<std::uint16_t>(c[x] + c[x + 1] + c[x + 2] + c[x + 3] + c[x + 4]);
  }
  for (int u = 0; u < outWidth; ++u) {
    d[u] = static_cast<std::uint8_t>(((runs[5 * u] + half) * multiplier) >> shift);
  }
}

template <class Sum>
void reduceColumns(const Sum* c, int outWidth, int kx, std::uint32_t half, const Divider& divide,
                   std::uint8_t* d) {
  for (int u = 0; u < outWidth; ++u, c += kx) {
    std::uint32_t sum = 0;
    for (int i = 0; i < kx; ++i) sum += c[i];
    d[u] = static_cast<std::uint8_t>(divide(sum + half));
  }
}

void subsampleInteger(const GrayView& src, Size out, int kx, int ky, GrayImage& dst) {
  const auto n = static_cast<std::uint32_t>(kx * ky);
  const Divider divide(n);
  const SmallDivider small(n);
  const auto width = static_cast<std::size_t>(out.width * kx);
  if (255 * ky <= 65535) {
    std::vector<std::uint16_t> sums(width);
    std::vector<std::uint16_t> runs(kx == 5 ? width : 0);
    for (int v = 0; v < out.height; ++v) {
      sumRows16(src, v * ky, ky, width, sums.data());
      if (kx == 5 && n <= 128) {
        reduceColumns5(sums.data(), out.width, n / 2, small.multiplier32(), small.shift(),
                       runs.data(), dst.row(v));
      } else {
        reduceColumns(sums.data(), out.width, kx, n / 2, divide, dst.row(v));
      }
    }
  } else {
    std::vector<std::uint32_t> sums(width);
    for (int v = 0; v < out.height; ++v) {
      sumRows32(src, v * ky, ky, width, sums.data());
      reduceColumns(sums.data(), out.width, kx, n / 2, divide, dst.row(v));
    }
  }
}

// One axis of a general ratio, in exact integers: measured in units of 1/out of a source pixel,
// output pixel u covers [u * in, (u + 1) * in) and source pixel i covers [i * out, (i + 1) * out);
// the weight of i in u is the overlap length, and the weights of u sum to `in`.
struct AxisWeights {
  std::vector<int> first;   // first source index of each output pixel
  std::vector<int> count;   // number of source pixels
  std::vector<int> weight;  // flattened weights, count[u] per output pixel
  std::vector<int> start;   // offset of output pixel u's weights
};

AxisWeights axisWeights(int in, int out) {
  AxisWeights w;
  for (int u = 0; u < out; ++u) {
    const long lo = static_cast<long>(u) * in;
    const long hi = lo + in;
    const int i0 = static_cast<int>(lo / out);
    const int i1 = static_cast<int>((hi - 1) / out);
    w.first.push_back(i0);
    w.count.push_back(i1 - i0 + 1);
    w.start.push_back(static_cast<int>(w.weight.size()));
    for (int i = i0; i <= i1; ++i) {
      const long a = std::max(lo, static_cast<long>(i) * out);
      const long b = std::min(hi, static_cast<long>(i + 1) * out);
      w.weight.push_back(static_cast<int>(b - a));
    }
  }
  return w;
}

void subsampleGeneral(const GrayView& src, Size out, GrayImage& dst) {
  const AxisWeights wx = axisWeights(src.width(), out.width);
  const AxisWeights wy = axisWeights(src.height(), out.height);
  const std::int64_t total = static_cast<std::int64_t>(src.width()) * src.height();
  std::vector<std::int64_t> columns(static_cast<std::size_t>(src.width()));
  for (int v = 0; v < out.height; ++v) {
    std::fill(columns.begin(), columns.end(), 0);
    for (int k = 0; k < wy.count[static_cast<std::size_t>(v)]; ++k) {
      const std::uint8_t* s = src.row(wy.first[static_cast<std::size_t>(v)] + k);
      const std::int64_t w =
          wy.weight[static_cast<std::size_t>(wy.start[static_cast<std::size_t>(v)] + k)];
      for (int i = 0; i < src.width(); ++i) columns[static_cast<std::size_t>(i)] += w * s[i];
    }
    std::uint8_t* d = dst.row(v);
    for (int u = 0; u < out.width; ++u) {
      const auto uu = static_cast<std::size_t>(u);
      std::int64_t sum = 0;
      for (int k = 0; k < wx.count[uu]; ++k) {
        sum += wx.weight[static_cast<std::size_t>(wx.start[uu] + k)] *
               columns[static_cast<std::size_t>(wx.first[uu] + k)];
      }
      d[u] = static_cast<std::uint8_t>((sum + total / 2) / total);
    }
  }
}

}  // namespace

void subsampleArea(const GrayView& src, Size out, GrayImage& dst) {
  if (src.empty()) throw InvalidArgument("subsampleArea: the input image is empty");
  if (out.empty() || out.width > src.width() || out.height > src.height()) {
    throw SizeError("subsampleArea: cannot area-average a " + toString(src.size()) + " image to " +
                    toString(out) + " (the output must be non-empty and no larger)");
  }
  dst.resize(out.width, out.height);
  if (src.width() % out.width == 0 && src.height() % out.height == 0) {
    subsampleInteger(src, out, src.width() / out.width, src.height() / out.height, dst);
  } else {
    subsampleGeneral(src, out, dst);
  }
}

}  // namespace vsr
