// SPDX-License-Identifier: GPL-2.0-or-later
#include "box_dog.h"

#include <algorithm>

namespace vsr::detail {

void DogRows::prepare(const GrayView& src, const DogOptions& options) {
  options_ = options;
  width_ = src.width();
  height_ = src.height();
  // Covers the widest reach of an outer window on either side, for even and odd sizes.
  pad_ = options.outer / 2 + 1;
  const int pw = width_ + 2 * pad_;
  const int ph = height_ + 2 * pad_;
  integralStride_ = pw + 1;
  integral_.assign(static_cast<std::size_t>(integralStride_) * static_cast<std::size_t>(ph + 1), 0);

  // Padded row j replicates source row clamp(j - pad); padded column i likewise.
  padded_.resize(static_cast<std::size_t>(pw));
  auto& padded = padded_;
  for (int j = 0; j < ph; ++j) {
    const std::uint8_t* s = src.row(std::clamp(j - pad_, 0, height_ - 1));
    std::fill(padded.begin(), padded.begin() + pad_, s[0]);
    std::copy(s, s + width_, padded.begin() + pad_);
    std::fill(padded.begin() + pad_ + width_, padded.end(), s[width_ - 1]);
    const std::uint32_t* above = integralRow(j);
    std::uint32_t* out = integral_.data() + static_cast<std::ptrdiff_t>(j + 1) * integralStride_;
    std::uint32_t run = 0;
    for (int i = 0; i < pw; ++i) {
      run += padded[static_cast<std::size_t>(i)];
      out[i + 1] = above[i + 1] + run;
    }
  }
}

void DogRows::row(int y, std::int32_t* out) const {
  const int a = options_.inner;
  const int b = options_.outer;
  // Window of side n at x covers [x - n/2, x - n/2 + n); +pad_ moves to padded coordinates.
  const int ia0 = pad_ - a / 2;
  const int ib0 = pad_ - b / 2;
  const std::uint32_t* a0 = integralRow(y + ia0);
  const std::uint32_t* a1 = integralRow(y + ia0 + a);
  const std::uint32_t* b0 = integralRow(y + ib0);
  const std::uint32_t* b1 = integralRow(y + ib0 + b);
  const auto wa = static_cast<std::uint32_t>(b * b);  // inner sum weight
  const auto wb = static_cast<std::uint32_t>(a * a);  // outer sum weight
  for (int x = 0; x < width_; ++x) {
    const int xa = x + ia0;
    const int xb = x + ib0;
    const std::uint32_t sa = a1[xa + a] - a0[xa + a] - a1[xa] + a0[xa];
    const std::uint32_t sb = b1[xb + b] - b0[xb + b] - b1[xb] + b0[xb];
    out[x] = static_cast<std::int32_t>(sa * wa - sb * wb);
  }
}

}  // namespace vsr::detail
