// SPDX-License-Identifier: GPL-2.0-or-later
// Private helpers of transport/: option range checks and number formatting for messages.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::transport::detail {

/// Throws vsr::InvalidArgument "<what> option <field> = <v> is outside <lo> .. <hi><unit>".
inline void checkRange(const char* what, const char* field, double v, double lo, double hi,
                       const char* unit = "") {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw InvalidArgument(std::string(what) + " option " + field + " = " + formatNumber(v, 6) +
                          " is outside " + formatNumber(lo, 6) + " .. " + formatNumber(hi, 6) +
                          unit);
  }
}

}  // namespace vsr::transport::detail
