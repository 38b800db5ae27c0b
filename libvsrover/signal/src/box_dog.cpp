// SPDX-License-Identifier: GPL-2.0-or-later
#include "box_dog.h"

#include <algorithm>

#include "vsrover/core/multiversion.h"

namespace vsr::detail {
namespace {

// One row of DoG values from the four integral-image rows bounding each window (see row()).
VSR_MULTIVERSION void dogRow(const std::uint32_t* a0, const std::uint32_t* a1,
                             const std::uint32_t* b0, const std::uint32_t* b1, int a, int b,
                             int width, std::int32_t* out) {
  const auto wa = static_cast<std::uint32_t>(b * b);  // inner sum weight
  const auto wb = static_cast<std::uint32_t>(a * a);  // outer sum weight
  for (int x = 0; x < width; ++x) {
    const std::uint32_t sa = a1[x + a] - a0[x + a] - a1[x] + a0[x];
    const std::uint32_t sb = b1[x + b] - b0[x + b] - b1[x] + b0[x];
    out[x] = static_cast<std::int32_t>(sa * wa - sb * wb);
  }
}

// Horizontal prefix sums of two border-replicated rows at once (two independent dependency
// chains): out[i] = sum of padded pixels [0, i), for i in [0, width + 2 * pad].
void prefixRows(const std::uint8_t* s0, const std::uint8_t* s1, int width, int pad,
                std::uint32_t* out0, std::uint32_t* out1) {
  out0[0] = 0;
  out1[0] = 0;
  for (int i = 1; i <= pad; ++i) {  // left border: i copies of the first pixel
    out0[i] = static_cast<std::uint32_t>(i) * s0[0];
    out1[i] = static_cast<std::uint32_t>(i) * s1[0];
  }
  std::uint32_t r0 = out0[pad];
  std::uint32_t r1 = out1[pad];
  for (int x = 0; x < width; ++x) {
    r0 += s0[x];
    r1 += s1[x];
    out0[pad + x + 1] = r0;
    out1[pad + x + 1] = r1;
  }
  for (int k = 1; k <= pad; ++k) {  // right border: copies of the last pixel
    out0[pad + width + k] = r0 + static_cast<std::uint32_t>(k) * s0[width - 1];
    out1[pad + width + k] = r1 + static_cast<std::uint32_t>(k) * s1[width - 1];
  }
}

// Vertical accumulation: row += above, making prefix rows into integral rows.
VSR_MULTIVERSION void addRow(const std::uint32_t* above, std::uint32_t* row, int n) {
  for (int i = 0; i < n; ++i) row[i] += above[i];
}

}  // namespace

void DogRows::prepare(const GrayView& src, const DogOptions& options) {
  options_ = options;
  width_ = src.width();
  height_ = src.height();
  // Covers the widest reach of an outer window on either side, for even and odd sizes.
  pad_ = options.outer / 2 + 1;
  const int ph = height_ + 2 * pad_;
  integralStride_ = width_ + 2 * pad_ + 1;
  integral_.resize(static_cast<std::size_t>(integralStride_) * static_cast<std::size_t>(ph + 1));
  std::fill(integral_.begin(), integral_.begin() + integralStride_, 0U);  // row 0

  // Integral row j + 1 covers padded rows [0, j]; padded row j replicates source row
  // clamp(j - pad). First each row's own prefix sums, then the running sum down the rows.
  const auto rowPtr = [&](int j) { return integral_.data() + static_cast<std::ptrdiff_t>(j) * integralStride_; };
  const auto source = [&](int j) { return src.row(std::clamp(j - pad_, 0, height_ - 1)); };
  int j = 0;
  for (; j + 1 < ph; j += 2) {
    prefixRows(source(j), source(j + 1), width_, pad_, rowPtr(j + 1), rowPtr(j + 2));
  }
  if (j < ph) prefixRows(source(j), source(j), width_, pad_, rowPtr(j + 1), rowPtr(j + 1));
  for (int r = 2; r <= ph; ++r) addRow(rowPtr(r - 1), rowPtr(r), integralStride_);
}

void DogRows::row(int y, std::int32_t* out) const {
  const int a = options_.inner;
  const int b = options_.outer;
  // Window of side n at x covers [x - n/2, x - n/2 + n); +pad_ moves to padded coordinates.
  const int ia0 = pad_ - a / 2;
  const int ib0 = pad_ - b / 2;
  dogRow(integralRow(y + ia0) + ia0, integralRow(y + ia0 + a) + ia0, integralRow(y + ib0) + ib0,
         integralRow(y + ib0 + b) + ib0, a, b, width_, out);
}

}  // namespace vsr::detail
