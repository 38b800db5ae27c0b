// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The packed sign-of-DoG image: one bit per pixel in 64-bit words.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/signal/dog.h"

namespace vsr {

/// Where a sign image came from: the size of the camera image it was made from and the DoG that
/// made it. Templates and images must share it to be compared (the correlator checks), and it
/// maps sign-image pixels back to camera pixels.
struct SignImageInfo {
  Size source;                 ///< Size of the camera image before subsampling.
  DogOptions dog;              ///< DoG windows used (in sign-image pixels).
  double weakThreshold = 0.0;  ///< |DoG| (grey levels) at or below which a pixel is weak.
  friend bool operator==(const SignImageInfo&, const SignImageInfo&) = default;
};

/// Sign of the DoG, packed: pixel x of row y is bit (x % 64) of word x / 64 of that row (least
/// significant bit first). Rows are padded to wordsPerRow() words with at least one whole word
/// past the last pixel, and padding bits are zero, so a kernel may read a 64-bit window starting
/// at any pixel of a row without a bounds check.
///
/// Bit value: 1 where DoG > 0, 0 where DoG <= 0 (**zero-DoG rule**: an exactly flat
/// neighbourhood has sign 0; such pixels are always weak). The optional weak mask has the same
/// layout and is 1 where |DoG| <= info().weakThreshold: pixels whose sign noise can flip, used to
/// score how textured a patch is.
///
/// Coordinates: sign-image pixel (u, v) covers camera pixels [u * sx, (u + 1) * sx) with
/// sx = source.width / width (likewise in y); toSource() and fromSource() map pixel centres.
class SignImage {
 public:
  SignImage() = default;
  /// An all-zero image of \p size (non-empty) with or without a weak mask.
  SignImage(Size size, bool withWeakMask, const SignImageInfo& info);

  /// Re-shapes to \p size and clears all bits, reusing storage when it is large enough.
  void reset(Size size, bool withWeakMask, const SignImageInfo& info);

  [[nodiscard]] int width() const { return size_.width; }
  [[nodiscard]] int height() const { return size_.height; }
  [[nodiscard]] Size size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_.empty(); }
  /// Words per row including the padding (>= width / 64 + 1).
  [[nodiscard]] int wordsPerRow() const { return wordsPerRow_; }
  [[nodiscard]] bool hasWeakMask() const { return !weak_.empty(); }
  [[nodiscard]] const SignImageInfo& info() const { return info_; }

  [[nodiscard]] const std::uint64_t* signRow(int y) const { return signs_.data() + offset(y); }
  [[nodiscard]] std::uint64_t* signRow(int y) { return signs_.data() + offset(y); }
  /// Row of the weak mask (only when hasWeakMask()).
  [[nodiscard]] const std::uint64_t* weakRow(int y) const { return weak_.data() + offset(y); }
  [[nodiscard]] std::uint64_t* weakRow(int y) { return weak_.data() + offset(y); }

  [[nodiscard]] bool sign(int x, int y) const { return bit(signRow(y), x); }
  [[nodiscard]] bool weak(int x, int y) const { return hasWeakMask() && bit(weakRow(y), x); }
  void setSign(int x, int y, bool value) { setBit(signRow(y), x, value); }
  /// Sets a weak-mask bit (only when hasWeakMask()).
  void setWeak(int x, int y, bool value) { setBit(weakRow(y), x, value); }

  /// Centre of sign-image point \p p in camera-image pixel coordinates.
  [[nodiscard]] Point2d toSource(Point2d p) const;
  /// Camera-image point \p p in sign-image pixel coordinates.
  [[nodiscard]] Point2d fromSource(Point2d p) const;
  /// Camera pixels per sign-image pixel, horizontally and vertically.
  [[nodiscard]] double scaleX() const;
  [[nodiscard]] double scaleY() const;

 private:
  [[nodiscard]] std::ptrdiff_t offset(int y) const {
    return static_cast<std::ptrdiff_t>(y) * wordsPerRow_;
  }
  static bool bit(const std::uint64_t* row, int x) { return ((row[x >> 6] >> (x & 63)) & 1U) != 0; }
  static void setBit(std::uint64_t* row, int x, bool value) {
    const std::uint64_t m = std::uint64_t{1} << (x & 63);
    row[x >> 6] = value ? (row[x >> 6] | m) : (row[x >> 6] & ~m);
  }

  Size size_;
  int wordsPerRow_ = 0;
  SignImageInfo info_;
  std::vector<std::uint64_t> signs_;
  std::vector<std::uint64_t> weak_;
};

}  // namespace vsr
