// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The DDS conversions of the operator's and the controller's values (robot::Designation,
/// robot::ServoStatus of vsrover/robot/operator.h: vsrover_msgs/Designation, ServoStatus) and
/// the simulator's ground truth (SimTruth, a transport value: only DDS programs exchange it),
/// for vsr-servo, operator tools and tests. Write and read them with Writer<DesignationMsg>
/// etc. on topicName(ns, topic::kDesignation) (latchedQos()), topic::kServoStatus (stateQos())
/// and topic::kTruth (stateQos()).
#pragma once

#include <cstdint>
#include <string>

#include "vsrover/robot/operator.h"
#include "vsrover/transport/messages.h"

namespace vsr::transport {

/// The simulator's ground truth (vsrover_msgs/SimTruth), published by vsr-world.
struct SimTruth {
  double time = 0.0;
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0, pitch = 0.0, roll = 0.0;
  double pan = 0.0, tilt = 0.0;
  double v = 0.0, w = 0.0;
  double odometer = 0.0;
  double range = 0.0;
  double groundDistance = 0.0;
  bool targetInImage = false;
  double targetU = 0.0, targetV = 0.0;
  std::uint64_t frame = 0;
};

/// Designation \p id: approach the simulator's target where \p truth shows it (an operator's
/// click on the left image of truth.time). Launchers and tests designate with it.
[[nodiscard]] robot::Designation approachTarget(const SimTruth& truth, std::uint32_t id);

/// Fills a message (strings allocated in the Owned sample).
void toMessage(const robot::Designation& d, Owned<DesignationMsg>& msg);
void toMessage(const robot::ServoStatus& s, Owned<ServoStatusMsg>& msg);
void toMessage(const SimTruth& t, Owned<SimTruthMsg>& msg);
/// Reads a received message. An unknown Designation action reads as kCancel (the safe one).
[[nodiscard]] robot::Designation fromMessage(const DesignationMsg& msg);
[[nodiscard]] robot::ServoStatus fromMessage(const ServoStatusMsg& msg);
[[nodiscard]] SimTruth fromMessage(const SimTruthMsg& msg);

}  // namespace vsr::transport
