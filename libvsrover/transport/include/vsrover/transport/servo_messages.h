// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Value types of the operator's and the controller's messages (vsrover_msgs/Designation,
/// ServoStatus) and of the simulator's ground truth (SimTruth), with their conversions, for
/// vsr-servo, operator tools and tests. Write and read them with Writer<DesignationMsg> etc.
/// on topicName(ns, topic::kDesignation) (latchedQos()), topic::kServoStatus (stateQos()) and
/// topic::kTruth (stateQos()).
#pragma once

#include <cstdint>
#include <string>

#include "vsrover/transport/messages.h"

namespace vsr::transport {

/// What the operator asks for (Designation.action).
enum class DesignationAction : std::uint8_t { kFixate = 0, kApproach = 1, kCancel = 2 };

struct Designation {
  double time = 0.0;            ///< Capture time of the left image clicked in.
  std::uint32_t id = 0;         ///< Increases with each designation.
  DesignationAction action = DesignationAction::kFixate;
  double u = 0.0;               ///< Clicked pixel (left image, full resolution).
  double v = 0.0;
  double stoppingDistance = 0.0;  ///< m; 0 keeps the servo's parameter.
};

struct ServoStatus {
  double time = 0.0;
  std::uint32_t designationId = 0;
  std::string state;
  bool tracking = false;
  double u = 0.0;
  double v = 0.0;
  double score = 0.0;
  double range = 0.0;
  double rangeSigma = 0.0;
  double pan = 0.0;
  double tilt = 0.0;
  double vCommand = 0.0;
  double wCommand = 0.0;
  std::uint32_t parametersRevision = 0;
  std::string message;
};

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
[[nodiscard]] Designation approachTarget(const SimTruth& truth, std::uint32_t id);

/// Fills a message (strings allocated in the Owned sample).
void toMessage(const Designation& d, Owned<DesignationMsg>& msg);
void toMessage(const ServoStatus& s, Owned<ServoStatusMsg>& msg);
void toMessage(const SimTruth& t, Owned<SimTruthMsg>& msg);
/// Reads a received message. An unknown Designation action reads as kCancel (the safe one).
[[nodiscard]] Designation fromMessage(const DesignationMsg& msg);
[[nodiscard]] ServoStatus fromMessage(const ServoStatusMsg& msg);
[[nodiscard]] SimTruth fromMessage(const SimTruthMsg& msg);

}  // namespace vsr::transport
