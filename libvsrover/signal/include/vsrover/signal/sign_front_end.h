// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// From camera image to packed sign image: subsample, DoG, sign, pack.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/signal/dog.h"
#include "vsrover/signal/sign_image.h"

namespace vsr {

namespace detail {
class DogRows;
}  // namespace detail

/// Settings of the correlator front end. Defaults are the paper's.
struct FrontEndOptions {
  /// Size the camera image is area-averaged to before the DoG; std::nullopt keeps the full
  /// resolution (foveal tracking, precise stereo). Default 128x120.
  std::optional<Size> subsample = Size{128, 120};
  /// DoG windows, in pixels of the subsampled image. Default 10 and 14.
  DogOptions dog;
  /// |DoG| in grey levels at or below which a pixel counts as weak (its sign can flip with sensor
  /// noise). Default 0.5: white sensor noise of sigma s gives DoG noise of 0.07 s through 10/14
  /// windows (sqrt(1/100 - 1/196) s), so 0.5 is 3.5 sigma for s = 2 grey levels at full
  /// resolution, and more after area averaging.
  double weakThreshold = 0.5;
  /// Compute the weak mask (needed for texture scores; costs ~10% of the front end).
  bool weakMask = true;

  /// Throws vsr::InvalidArgument naming the bad field.
  void validate() const;
  /// Throws vsr::SizeError when a \p source image cannot be processed with these options
  /// (subsample size larger than the image, or image smaller than the outer DoG window).
  void validateFor(Size source) const;
};

/// Turns camera images into sign images, reusing its buffers from frame to frame. Not
/// thread-safe: use one per thread.
class SignFrontEnd {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  explicit SignFrontEnd(const FrontEndOptions& options = {});
  ~SignFrontEnd();
  SignFrontEnd(SignFrontEnd&&) noexcept;
  SignFrontEnd& operator=(SignFrontEnd&&) noexcept;

  [[nodiscard]] const FrontEndOptions& options() const { return options_; }

  /// Computes the sign image of \p src into \p out (re-shaped as needed).
  /// \throws vsr::SizeError when the image does not fit the options (see validateFor()).
  void process(const GrayView& src, SignImage& out);

  /// Convenience: returns a new sign image.
  [[nodiscard]] SignImage process(const GrayView& src);

  /// The subsampled 8-bit image of the last process() call (empty when subsampling is off).
  [[nodiscard]] const GrayImage& subsampled() const { return subsampled_; }

 private:
  FrontEndOptions options_;
  GrayImage subsampled_;
  std::unique_ptr<detail::DogRows> rows_;  // DoG buffers, reused between frames
  std::vector<std::uint8_t> flags_;        // per-pixel sign and weak flags of one row
};

}  // namespace vsr
