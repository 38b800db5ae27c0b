// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/correlate/sign_template.h"

#include <bit>
#include <string>

#include "vsrover/core/error.h"

namespace vsr {
namespace {

void checkSide(Size size) {
  const auto ok = [](int s) { return s >= SignTemplate::kMinSide && s <= SignTemplate::kMaxSide; };
  if (!ok(size.width) || !ok(size.height)) {
    throw SizeError("template size " + toString(size) + " is outside " +
                    std::to_string(SignTemplate::kMinSide) + ".." +
                    std::to_string(SignTemplate::kMaxSide) + " pixels per side");
  }
}

// Bits [x0, x0 + n) of a packed row, n <= 64, in the low bits.
std::uint64_t bitsAt(const std::uint64_t* row, int x0, int n) {
  const int k = x0 >> 6;
  const int s = x0 & 63;
  const std::uint64_t w = (row[k] >> s) | ((row[k + 1] << 1) << (63 - s));
  return n == 64 ? w : w & ((std::uint64_t{1} << n) - 1);
}

}  // namespace

SignTemplate::SignTemplate(Size size, const SignImage& like)
    : size_(size),
      chunks_((size.width + 63) / 64),
      info_(like.info()),
      scaleX_(like.scaleX()),
      scaleY_(like.scaleY()) {
  checkSide(size);
  const auto n = static_cast<std::size_t>(chunks_) * static_cast<std::size_t>(size.height);
  signs_.assign(n, 0);
  if (like.hasWeakMask()) weak_.assign(n, 0);
}

SignTemplate SignTemplate::cut(const SignImage& image, int anchorX, int anchorY, Size size) {
  checkSide(size);
  if (size.width > image.width() || size.height > image.height()) {
    throw SizeError("template " + toString(size) + " is larger than the " + toString(image.size()) +
                    " sign image");
  }
  const Rect r{anchorX - size.width / 2, anchorY - size.height / 2, size.width, size.height};
  if (!Rect{0, 0, image.width(), image.height()}.contains(r)) {
    throw SizeError("template " + toString(size) + " anchored at (" + std::to_string(anchorX) +
                    ", " + std::to_string(anchorY) + ") crosses the border of the " +
                    toString(image.size()) + " sign image (it would cover columns " +
                    std::to_string(r.x) + ".." + std::to_string(r.right() - 1) + ", rows " +
                    std::to_string(r.y) + ".." + std::to_string(r.bottom() - 1) + ")");
  }
  SignTemplate t(size, image);
  t.sourceAnchorX_ = anchorX;
  t.sourceAnchorY_ = anchorY;
  for (int y = 0; y < size.height; ++y) {
    for (int c = 0; c < t.chunks_; ++c) {
      const int n = std::min(64, size.width - 64 * c);
      const auto idx = static_cast<std::size_t>(y * t.chunks_ + c);
      t.signs_[idx] = bitsAt(image.signRow(r.y + y), r.x + 64 * c, n);
      if (t.hasWeakMask()) t.weak_[idx] = bitsAt(image.weakRow(r.y + y), r.x + 64 * c, n);
    }
  }
  return t;
}

TextureReport SignTemplate::texture() const {
  TextureReport report;
  report.pixels = maxScore();
  if (report.pixels == 0) return report;
  long ones = 0;
  long weak = 0;
  for (const std::uint64_t w : signs_) ones += std::popcount(w);
  for (const std::uint64_t w : weak_) weak += std::popcount(w);
  const double n = report.pixels;
  report.signBalance = 2.0 * static_cast<double>(std::min(ones, report.pixels - ones)) / n;
  if (hasWeakMask()) report.strongFraction = 1.0 - static_cast<double>(weak) / n;
  return report;
}

}  // namespace vsr
