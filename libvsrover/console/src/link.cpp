// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/console/link.h"

#include <algorithm>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::console {

void LinkOptions::validate() const {
  if (!(uplink >= 0.0 && uplink <= 7200.0)) {
    throw InvalidArgument("link uplink delay " + formatFixed(uplink, 2) +
                          " s is outside 0 .. 7200 s");
  }
  if (!(downlink >= 0.0 && downlink <= 7200.0)) {
    throw InvalidArgument("link downlink delay " + formatFixed(downlink, 2) +
                          " s is outside 0 .. 7200 s");
  }
}

double LinkOptions::designationAgeLimit() const {
  const double roundTrip = uplink + downlink;
  return roundTrip > 0.0 ? std::min(3600.0, 2.0 * roundTrip + 60.0) : -1.0;
}

}  // namespace vsr::console
