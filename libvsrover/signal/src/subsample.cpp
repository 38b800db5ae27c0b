// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/subsample.h"

#include <cstdint>
#include <vector>

#include "vsrover/core/error.h"

namespace vsr {
namespace {

// Integer ratio kx x ky: sum each block in 16/32-bit and round to nearest.
void subsampleInteger(const GrayView& src, Size out, int kx, int ky, GrayImage& dst) {
  const int n = kx * ky;
  std::vector<std::uint32_t> columnSums(static_cast<std::size_t>(out.width * kx));
  for (int v = 0; v < out.height; ++v) {
    std::fill(columnSums.begin(), columnSums.end(), 0U);
    for (int j = 0; j < ky; ++j) {
      const std::uint8_t* s = src.row(v * ky + j);
      for (std::size_t i = 0; i < columnSums.size(); ++i) columnSums[i] += s[i];
    }
    std::uint8_t* d = dst.row(v);
    const std::uint32_t* c = columnSums.data();
    for (int u = 0; u < out.width; ++u, c += kx) {
      std::uint32_t sum = 0;
      for (int i = 0; i < kx; ++i) sum += c[i];
      d[u] = static_cast<std::uint8_t>((sum + static_cast<std::uint32_t>(n / 2)) /
                                       static_cast<std::uint32_t>(n));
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
    throw SizeError("subsampleArea: cannot area-average a " + toString(src.size()) +
                    " image to " + toString(out) + " (the output must be non-empty and no larger)");
  }
  dst.resize(out.width, out.height);
  if (src.width() % out.width == 0 && src.height() % out.height == 0) {
    subsampleInteger(src, out, src.width() / out.width, src.height() / out.height, dst);
  } else {
    subsampleGeneral(src, out, dst);
  }
}

}  // namespace vsr
