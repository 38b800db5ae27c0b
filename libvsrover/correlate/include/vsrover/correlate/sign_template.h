// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// A patch of a sign image, packed for the correlator.
#pragma once

#include <cstdint>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/correlate/texture.h"
#include "vsrover/signal/sign_image.h"

namespace vsr {

/// A width x height patch of signs (and weak bits, when the image had a weak mask), each row
/// packed into chunksPerRow() 64-bit words with bits past the width zero.
///
/// **Anchor convention**: a template's anchor is its pixel (width / 2, height / 2), counted from
/// the top-left pixel. cut() takes the anchor's position in the image; the correlator reports
/// where the anchor is found. Because the same convention is used on both sides, a displacement
/// between the two has no half-pixel bias for even sizes.
class SignTemplate {
 public:
  /// Smallest and largest side accepted (the paper's 32x32 sits in the middle).
  static constexpr int kMinSide = 4;
  static constexpr int kMaxSide = 512;

  SignTemplate() = default;
  /// A blank template of \p size that can be searched in images like \p like (same DoG and
  /// resolution), with a weak mask when \p like has one; to be filled with setSign() (e.g. a
  /// rotated or magnified template made by the tracker).
  /// \throws vsr::SizeError when a side is outside kMinSide..kMaxSide.
  SignTemplate(Size size, const SignImage& like);

  /// Cuts the patch of \p size whose anchor is at (\p anchorX, \p anchorY) of \p image.
  /// \throws vsr::SizeError (naming the sizes and position) when the template is larger than
  /// the image or would cross its border; vsr::SizeError when a side is outside the limits.
  static SignTemplate cut(const SignImage& image, int anchorX, int anchorY,
                          Size size = Size{32, 32});

  [[nodiscard]] int width() const { return size_.width; }
  [[nodiscard]] int height() const { return size_.height; }
  [[nodiscard]] Size size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_.empty(); }
  /// The perfect score: every bit agrees (1024 for 32x32).
  [[nodiscard]] int maxScore() const { return size_.width * size_.height; }
  [[nodiscard]] int chunksPerRow() const { return chunks_; }
  [[nodiscard]] int anchorOffsetX() const { return size_.width / 2; }
  [[nodiscard]] int anchorOffsetY() const { return size_.height / 2; }
  [[nodiscard]] bool hasWeakMask() const { return !weak_.empty(); }
  [[nodiscard]] const SignImageInfo& info() const { return info_; }
  /// Camera pixels per template pixel (that of the image it belongs to), horizontally and
  /// vertically.
  [[nodiscard]] double scaleX() const { return scaleX_; }
  [[nodiscard]] double scaleY() const { return scaleY_; }
  /// Where it was cut (anchor, in the source sign image); (0, 0) for a built template.
  [[nodiscard]] int sourceAnchorX() const { return sourceAnchorX_; }
  [[nodiscard]] int sourceAnchorY() const { return sourceAnchorY_; }

  [[nodiscard]] const std::uint64_t* row(int r) const { return signs_.data() + r * chunks_; }
  [[nodiscard]] const std::uint64_t* weakRow(int r) const { return weak_.data() + r * chunks_; }
  [[nodiscard]] bool sign(int x, int y) const { return bit(signs_, x, y); }
  [[nodiscard]] bool weak(int x, int y) const { return hasWeakMask() && bit(weak_, x, y); }
  void setSign(int x, int y, bool value) { setBit(signs_, x, y, value); }
  void setWeak(int x, int y, bool value) { setBit(weak_, x, y, value); }

  /// How much texture the patch has (see texture.h).
  [[nodiscard]] TextureReport texture() const;

 private:
  [[nodiscard]] bool bit(const std::vector<std::uint64_t>& v, int x, int y) const {
    return ((v[static_cast<std::size_t>(y * chunks_ + (x >> 6))] >> (x & 63)) & 1U) != 0;
  }
  void setBit(std::vector<std::uint64_t>& v, int x, int y, bool value) {
    std::uint64_t& w = v[static_cast<std::size_t>(y * chunks_ + (x >> 6))];
    const std::uint64_t m = std::uint64_t{1} << (x & 63);
    w = value ? (w | m) : (w & ~m);
  }

  Size size_;
  int chunks_ = 0;
  SignImageInfo info_;
  double scaleX_ = 1.0;
  double scaleY_ = 1.0;
  int sourceAnchorX_ = 0;
  int sourceAnchorY_ = 0;
  std::vector<std::uint64_t> signs_;
  std::vector<std::uint64_t> weak_;
};

}  // namespace vsr
