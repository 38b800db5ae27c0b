// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/sign_image.h"

#include <algorithm>

#include "vsrover/core/error.h"

namespace vsr {

SignImage::SignImage(Size size, bool withWeakMask, const SignImageInfo& info) {
  reset(size, withWeakMask, info);
}

void SignImage::reset(Size size, bool withWeakMask, const SignImageInfo& info) {
  if (size.empty()) throw SizeError("SignImage: size " + toString(size) + " is empty");
  size_ = size;
  info_ = info;
  if (info_.source.empty()) info_.source = size;
  // One whole word past the last pixel, so windows may be read without a bounds check.
  wordsPerRow_ = size.width / 64 + 2;
  const auto n = static_cast<std::size_t>(wordsPerRow_) * static_cast<std::size_t>(size.height);
  signs_.assign(n, 0);
  if (withWeakMask) {
    weak_.assign(n, 0);
  } else {
    weak_.clear();
  }
}

double SignImage::scaleX() const {
  return static_cast<double>(info_.source.width) / size_.width;
}

double SignImage::scaleY() const {
  return static_cast<double>(info_.source.height) / size_.height;
}

Point2d SignImage::toSource(Point2d p) const {
  return Point2d{(p.x + 0.5) * scaleX() - 0.5, (p.y + 0.5) * scaleY() - 0.5};
}

Point2d SignImage::fromSource(Point2d p) const {
  return Point2d{(p.x + 0.5) / scaleX() - 0.5, (p.y + 0.5) / scaleY() - 0.5};
}

}  // namespace vsr
