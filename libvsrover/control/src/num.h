// SPDX-License-Identifier: GPL-2.0-or-later
// Private helpers of the control layer: number formatting and option range checks that throw
// vsr::InvalidArgument naming the component, the field and the allowed range.
#pragma once

#include <cmath>
#include <cstdio>
#include <ios>
#include <sstream>
#include <string>

#include "vsrover/core/error.h"

namespace vsr::control::detail {

/// Shortest readable form of a number (%.6g).
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Fixed-point form with \p decimals digits after the point.
inline std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

/// Throws unless lo <= v <= hi and v is finite.
inline void inRange(const std::string& component, const std::string& field, double v, double lo,
                    double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw InvalidArgument(component + " option " + field + " = " + num(v) + " is outside [" +
                          num(lo) + ", " + num(hi) + "]");
  }
}

/// Throws unless v > 0 and finite.
inline void positive(const std::string& component, const std::string& field, double v) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw InvalidArgument(component + " option " + field + " = " + num(v) + " must be > 0");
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
