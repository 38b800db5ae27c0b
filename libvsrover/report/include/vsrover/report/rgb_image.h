// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Colour pixels and colour images: what the report tools draw into and hand back for
/// composition (Plot::renderImage(), renderHeatmap(), Overlay::image()).
#pragma once

#include <cstdint>

#include "vsrover/core/image.h"

namespace vsr::report {

/// An 8-bit-per-channel colour in red, green, blue order (also the pixel type of RgbImage).
struct Rgb {
  std::uint8_t r = 0;  ///< Red.
  std::uint8_t g = 0;  ///< Green.
  std::uint8_t b = 0;  ///< Blue.
  friend bool operator==(const Rgb&, const Rgb&) = default;
};
static_assert(sizeof(Rgb) == 3,
              "Rgb must be three packed bytes (RgbImage rows are r,g,b,r,g,b...)");

/// A colour image with contiguous rows of Rgb pixels.
using RgbImage = Image<Rgb>;

/// A few fixed colours (see palette.h for the series colours).
namespace colors {
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kGray{128, 128, 128};
inline constexpr Rgb kLightGray{225, 225, 225};
inline constexpr Rgb kRed{213, 94, 0};       ///< Okabe-Ito vermillion (reads as red).
inline constexpr Rgb kGreen{0, 158, 115};    ///< Okabe-Ito bluish green.
inline constexpr Rgb kBlue{0, 114, 178};     ///< Okabe-Ito blue.
inline constexpr Rgb kYellow{240, 228, 66};  ///< Okabe-Ito yellow.
inline constexpr Rgb kOrange{230, 159, 0};   ///< Okabe-Ito orange.
inline constexpr Rgb kCyan{86, 180, 233};    ///< Okabe-Ito sky blue.
}  // namespace colors

}  // namespace vsr::report
