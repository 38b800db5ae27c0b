// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Area-average subsampling (the paper's 640x480 -> 128x120 step).
#pragma once

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"

namespace vsr {

/// Shrinks \p src to \p out by area averaging: every output pixel is the mean of the source area
/// it covers, with fractional weights at the edges of that area when the ratio is not an integer
/// (the same result as cv::resize(INTER_AREA) up to rounding). Integer ratios (640x480 ->
/// 128x120 is 5x4) take a faster path with identical results. Rounding is to nearest.
///
/// \throws vsr::SizeError when \p out is empty or larger than the source in either direction.
void subsampleArea(const GrayView& src, Size out, GrayImage& dst);

}  // namespace vsr
