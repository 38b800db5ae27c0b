// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// A driver that cheats: it steers with the simulator's ground truth (rover pose, target
/// position) and keeps the head on the target by geometry. It is not the visual-servoing
/// controller (control/ does that from images alone); it makes repeatable traverses for
/// rendering scenario pictures and for measuring the simulator's speed.
#pragma once

#include "vsrover/sim/scenario.h"
#include "vsrover/sim/simulator.h"

namespace vsr::sim {

/// Drives toward the scenario's target with ground truth.
class TruthDriver {
 public:
  /// \throws vsr::InvalidArgument for an invalid route.
  explicit TruthDriver(const RouteSpec& route);

  /// Issues one control cycle's commands from sim.truth(): head angles that centre the target
  /// in the left image, and a speed and turn rate toward the target (holding route.panOffsetDeg
  /// off the nose, slowing when the heading error grows); stops within route.stopDistance.
  /// Returns false once arrived (the stop command has been issued).
  bool update(Simulator& sim);
  [[nodiscard]] bool arrived() const { return arrived_; }

 private:
  RouteSpec route_;
  bool arrived_ = false;
};

}  // namespace vsr::sim
