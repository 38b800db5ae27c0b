// SPDX-License-Identifier: GPL-2.0-or-later
// The paper's camera for the control tests: 640x480 with a 28 x 26 degree field of view.
#pragma once

#include <cmath>

#include "vsrover/core/units.h"
#include "vsrover/robot/state.h"

namespace vsr::test {

inline robot::CameraModel paperCamera() {
  robot::CameraModel c;
  c.px = 320.0 / std::tan(14.0 * kRadPerDeg);
  c.py = 240.0 / std::tan(13.0 * kRadPerDeg);
  return c;
}

}  // namespace vsr::test
