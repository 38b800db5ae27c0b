// SPDX-License-Identifier: GPL-2.0-or-later
// Private: the DoG of a whole image by separable box sums of the border-replicated input.
#pragma once

#include <cstdint>
#include <vector>

#include "vsrover/core/image.h"
#include "vsrover/signal/dog.h"

namespace vsr::detail {

/// Computes DoG images, reusing its buffers from call to call.
///
/// Box sums are separable: column sums over the window's rows (each row's from the row above:
/// one row in, one row out), then sums of runs of adjacent column sums along the rows by
/// doubling (runs of 2, 4, 8 columns combined by the bits of the window size). Every step is a
/// contiguous loop over the whole padded image that vectorises, in 16-bit lanes where the sums
/// fit (column sums always; window sums while the outer window is at most 16 pixels,
/// 16 * 16 * 255 < 2^16), 32-bit otherwise. Replicating the border commutes with column sums, so
/// the input is never copied: rows are clamped, and column sums are extended by their edge
/// values.
class DogRows {
 public:
  /// Computes the DoG of \p src for windows \p options (already validated).
  void prepare(const GrayView& src, const DogOptions& options);
  /// Row \p y of the last DoG (width() values, in the units of computeDog()).
  [[nodiscard]] const std::int32_t* row(int y) const {
    return dog_.data() + static_cast<std::ptrdiff_t>(y) * stride_;
  }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

 private:
  int width_ = 0;
  int height_ = 0;
  int stride_ = 0;                           // padded row length of every buffer
  std::vector<std::int32_t> dog_;            // DoG, padded rows (first width_ values valid)
  std::vector<std::uint16_t> columnsInner_;  // padded column sums, inner window
  std::vector<std::uint16_t> columnsOuter_;  // padded column sums, outer window
  std::vector<std::uint16_t> sums16_;        // doubling levels + window sums, 16-bit case
  std::vector<std::uint32_t> sums32_;        // the same, 32-bit case
};

}  // namespace vsr::detail
