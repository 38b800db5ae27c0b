// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/truth_driver.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vsr::sim {

TruthDriver::TruthDriver(const RouteSpec& route) : route_(route) {
  route_.validate();
}

bool TruthDriver::update(Simulator& sim) {
  const Truth t = sim.truth();
  const auto [pan, tilt] = sim.headAnglesFor(t.target);
  sim.setHeadAngles(pan, tilt);
  if (arrived_ || t.groundDistance <= route_.stopDistance) {
    sim.setDriveCommand(0.0, 0.0);
    arrived_ = true;
    return false;
  }
  const double bearing = std::atan2(t.target.y() - t.chassis.y, t.target.x() - t.chassis.x);
  const double err =
      std::remainder(bearing - t.chassis.yaw - route_.panOffsetDeg * std::numbers::pi / 180.0,
                     2.0 * std::numbers::pi);
  const double w =
      std::clamp(1.0 * err, -sim.options().drive.maxTurnRate, sim.options().drive.maxTurnRate);
  const double v =
      route_.speed * std::max(0.0, std::cos(std::min(std::abs(err) * 2.0, std::numbers::pi / 2)));
  sim.setDriveCommand(v, w);
  return true;
}

}  // namespace vsr::sim
