// SPDX-License-Identifier: GPL-2.0-or-later
// Private helpers of transport/: option range checks and number formatting for messages.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "vsrover/core/error.h"

namespace vsr::transport::detail {

inline std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Throws vsr::InvalidArgument "<what> option <field> = <v> is outside <lo> .. <hi><unit>".
inline void checkRange(const char* what, const char* field, double v, double lo, double hi,
                       const char* unit = "") {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw InvalidArgument(std::string(what) + " option " + field + " = " + num(v) +
                          " is outside " + num(lo) + " .. " + num(hi) + unit);
  }
}

}  // namespace vsr::transport::detail
