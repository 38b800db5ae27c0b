// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Number constants the layers share.
#pragma once

#include <limits>

namespace vsr {

/// Quiet NaN: the value of a measure a cycle or a fit does not have (no range measured, no
/// disparity found, no residual). Tested with std::isfinite or std::isnan, never with ==.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace vsr
