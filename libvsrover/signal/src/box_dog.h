// SPDX-License-Identifier: GPL-2.0-or-later
// Private: row-by-row DoG from one integral image of the border-replicated input.
#pragma once

#include <cstdint>
#include <vector>

#include "vsrover/core/image.h"
#include "vsrover/signal/dog.h"

namespace vsr::detail {

/// Holds the integral image of the input padded by replication, then produces DoG rows. The
/// integral image is unsigned 32-bit: box sums are differences of four entries, which modular
/// arithmetic gets right as long as each box sum fits (255 * 45^2 does), even when the entries
/// themselves wrap for very large images.
class DogRows {
 public:
  /// Builds the integral image of \p src for windows \p options (already validated).
  void prepare(const GrayView& src, const DogOptions& options);
  /// Writes the DoG of row \p y (width() values) to \p out.
  void row(int y, std::int32_t* out) const;
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

 private:
  [[nodiscard]] const std::uint32_t* integralRow(int paddedRow) const {
    return integral_.data() + static_cast<std::ptrdiff_t>(paddedRow) * integralStride_;
  }

  DogOptions options_;
  int width_ = 0;
  int height_ = 0;
  int pad_ = 0;
  int integralStride_ = 0;
  std::vector<std::uint32_t> integral_;
};

}  // namespace vsr::detail
