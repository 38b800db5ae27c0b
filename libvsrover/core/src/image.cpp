// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/core/image.h"

#include <string>

#include "vsrover/core/error.h"

namespace vsr {

GrayView::GrayView(const std::uint8_t* data, int width, int height, std::ptrdiff_t stride)
    : data_(data), width_(width), height_(height), stride_(stride == 0 ? width : stride) {
  if (data == nullptr) throw InvalidArgument("GrayView: image data pointer is null");
  if (width <= 0 || height <= 0) {
    throw InvalidArgument("GrayView: image size " + std::to_string(width) + "x" +
                          std::to_string(height) + " is not positive");
  }
  if (stride_ < width) {
    throw InvalidArgument("GrayView: row stride " + std::to_string(stride_) +
                          " bytes is smaller than the width " + std::to_string(width));
  }
}

GrayView GrayView::crop(const Rect& r) const {
  if (r.empty() || !Rect{0, 0, width_, height_}.contains(r)) {
    throw SizeError("GrayView::crop: rectangle " + toString(r) + " is not inside the " +
                    toString(size()) + " image");
  }
  return GrayView(row(r.y) + r.x, r.width, r.height, stride_);
}

GrayView view(const GrayImage& image) {
  return GrayView(image.data(), image.width(), image.height(), image.width());
}

}  // namespace vsr
