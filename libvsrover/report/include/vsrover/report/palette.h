// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Default series colours, markers and dash patterns: distinct for readers with colour-vision
/// deficiencies (Okabe & Ito's palette), and distinct in shape and dash too, so series stay
/// apart in grey print.
#pragma once

#include <string>

#include "vsrover/report/rgb_image.h"

namespace vsr::report {

/// Shape drawn at each data point of a points series.
enum class Marker { kCircle, kSquare, kTriangle, kDiamond, kCross, kPlus };

/// Line pattern.
enum class Dash { kSolid, kDashed, kDotted };

/// Number of colours before seriesColor() repeats.
inline constexpr int kPaletteSize = 7;

/// Colour of series \p index (>= 0): Okabe-Ito blue, vermillion, bluish green, reddish purple,
/// orange, sky blue, black, then repeating. (Okabe-Ito yellow is left out: it vanishes on white.)
Rgb seriesColor(int index);
/// Marker of series \p index: circle, square, triangle, diamond, cross, plus, repeating.
Marker seriesMarker(int index);
/// Dash of series \p index: solid for the first kPaletteSize series, then dashed, then dotted
/// (so a repeated colour comes with a different pattern).
Dash seriesDash(int index);

/// "circle", "square", ...; "solid", "dashed", "dotted".
std::string markerName(Marker m);
std::string dashName(Dash d);

}  // namespace vsr::report
