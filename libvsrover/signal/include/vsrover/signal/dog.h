// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Difference of two box (averaging) windows in exact integer arithmetic.
///
/// The DoG at pixel (x, y) is mean(inner window) - mean(outer window), both windows centred on
/// the pixel. It is computed as an exact 32-bit integer
///
///     d = sum_inner * outer^2 - sum_outer * inner^2   (= DoG in grey levels * inner^2 * outer^2)
///
/// from one integral image, so its cost does not depend on the window sizes and its sign has no
/// rounding error. A window of size n at x covers columns x - n/2 ... x - n/2 + n - 1 (for even
/// n the window centre is half a pixel left of x; both windows and every image share that rule,
/// so it cancels in any displacement).
///
/// **Border rule**: pixels outside the image take the value of the nearest edge pixel
/// (replication), so the DoG image has the size of its input and every pixel has a defined value.
/// Within outer/2 pixels of the edge the DoG is computed partly from replicated pixels; callers
/// that care use DogOptions::borderMargin().
#pragma once

#include <cstdint>

#include "vsrover/core/image.h"

namespace vsr {

/// Window sizes of the DoG (the paper: 10 and 14, tunable by the operator).
struct DogOptions {
  int inner = 10;  ///< Side of the small averaging window, pixels (1 .. kMaxWindow).
  int outer = 14;  ///< Side of the large averaging window, pixels (inner < outer <= kMaxWindow).

  /// Largest window side: keeps sum * side^2 inside 32 bits (255 * 45^4 < 2^31).
  static constexpr int kMaxWindow = 45;

  /// Throws vsr::InvalidArgument naming the bad value unless 1 <= inner < outer <= kMaxWindow.
  void validate() const;
  /// inner^2 * outer^2: divide a DoG value by this to get grey levels.
  [[nodiscard]] std::int64_t scale() const;
  /// Pixels from each edge whose DoG uses replicated border pixels (outer / 2).
  [[nodiscard]] int borderMargin() const { return outer / 2; }
  friend bool operator==(const DogOptions&, const DogOptions&) = default;
};

/// Computes the DoG of \p src into \p dog (same size). Values are in units of 1 / scale() grey
/// levels (see the file comment). Validates \p options.
void computeDog(const GrayView& src, const DogOptions& options, Image<std::int32_t>& dog);

}  // namespace vsr
