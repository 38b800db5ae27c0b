// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Plain image containers with no third-party types, so the low layers (signal/, correlate/)
/// can run on a small embedded target. Adapters for vpImage and cv::Mat live in
/// vsrover/signal/adapt_visp.h and vsrover/signal/adapt_opencv.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "vsrover/core/geometry.h"

namespace vsr {

/// A read-only view of an 8-bit grey image owned by someone else: any size, any row stride.
///
/// The constructor validates the geometry (non-null data, positive size, stride >= width) and
/// throws vsr::InvalidArgument naming the bad value, so every function taking a GrayView can rely
/// on it. A default-constructed view is empty and refused by the functions that need pixels.
class GrayView {
 public:
  GrayView() = default;
  /// \param data   first pixel of the first row.
  /// \param width  columns (> 0).
  /// \param height rows (> 0).
  /// \param stride bytes from one row to the next (>= width); 0 means "equal to width".
  GrayView(const std::uint8_t* data, int width, int height, std::ptrdiff_t stride = 0);

  [[nodiscard]] const std::uint8_t* data() const { return data_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] Size size() const { return Size{width_, height_}; }
  [[nodiscard]] std::ptrdiff_t stride() const { return stride_; }
  [[nodiscard]] bool empty() const { return data_ == nullptr; }
  [[nodiscard]] const std::uint8_t* row(int y) const { return data_ + y * stride_; }
  [[nodiscard]] std::uint8_t at(int x, int y) const { return row(y)[x]; }
  /// A view of the pixels inside \p r, which must lie inside the image (vsr::SizeError if not).
  [[nodiscard]] GrayView crop(const Rect& r) const;

 private:
  const std::uint8_t* data_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::ptrdiff_t stride_ = 0;
};

/// An owning image with contiguous rows (stride == width) of any trivially copyable pixel type.
template <class T>
class Image {
 public:
  Image() = default;
  /// Allocates width x height pixels set to \p fill (sizes must be >= 0).
  Image(int width, int height, T fill = T{}) { resize(width, height, fill); }

  /// Reallocates only when the pixel count grows; contents are set to \p fill.
  void resize(int width, int height, T fill = T{}) {
    width_ = width < 0 ? 0 : width;
    height_ = height < 0 ? 0 : height;
    count_ = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    pixels_.assign(count_, fill);
  }

  /// Changes the size without setting the pixels (their values are unspecified afterwards), for
  /// buffers that are about to be overwritten; storage only grows.
  void reshape(int width, int height) {
    width_ = width < 0 ? 0 : width;
    height_ = height < 0 ? 0 : height;
    const auto n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    if (pixels_.size() < n) pixels_.resize(n);
    count_ = n;
  }

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] Size size() const { return Size{width_, height_}; }
  [[nodiscard]] bool empty() const { return width_ == 0 || height_ == 0; }
  [[nodiscard]] T* data() { return pixels_.data(); }
  [[nodiscard]] const T* data() const { return pixels_.data(); }
  [[nodiscard]] T* row(int y) { return pixels_.data() + static_cast<std::ptrdiff_t>(y) * width_; }
  [[nodiscard]] const T* row(int y) const {
    return pixels_.data() + static_cast<std::ptrdiff_t>(y) * width_;
  }
  [[nodiscard]] T& operator()(int x, int y) { return row(y)[x]; }
  [[nodiscard]] const T& operator()(int x, int y) const { return row(y)[x]; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::size_t count_ = 0;  // pixels in use (the storage may be larger after reshape())
  std::vector<T> pixels_;
};

/// 8-bit grey image.
using GrayImage = Image<std::uint8_t>;

/// A view of a whole GrayImage (which must not be empty).
GrayView view(const GrayImage& image);

}  // namespace vsr
