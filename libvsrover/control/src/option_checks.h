// SPDX-License-Identifier: GPL-2.0-or-later
// Private helpers of the control layer: option range checks that throw vsr::InvalidArgument
// naming the component, the field and the allowed range.
#pragma once

#include <cmath>
#include <string>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::control::detail {

/// Throws unless lo <= v <= hi and v is finite.
inline void inRange(const std::string& component, const std::string& field, double v, double lo,
                    double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw InvalidArgument(component + " option " + field + " = " + formatNumber(v) +
                          " is outside [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  }
}

/// Throws unless v > 0 and finite.
inline void positive(const std::string& component, const std::string& field, double v) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw InvalidArgument(component + " option " + field + " = " + formatNumber(v) +
                          " must be > 0");
  }
}

/// Throws unless v >= lo.
inline void atLeast(const std::string& component, const std::string& field, int v, int lo) {
  if (v < lo) {
    throw InvalidArgument(component + " option " + field + " = " + std::to_string(v) +
                          " must be >= " + std::to_string(lo));
  }
}

}  // namespace vsr::control::detail
