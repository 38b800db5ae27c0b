// SPDX-License-Identifier: GPL-2.0-or-later
// Numbers for people in the runs' reports and tables (brief reports, report.md, the batch's
// tables): fixed decimals, and "n/a" for a measure a run does not have (NaN: no range estimate,
// no speed because it never drove).
#pragma once

#include <cmath>
#include <string>

#include "vsrover/core/format.h"

namespace vsr::simrover {

inline std::string fixedOrNa(double v, int decimals = 2) {
  return std::isfinite(v) ? formatFixed(v, decimals) : "n/a";
}

}  // namespace vsr::simrover
