// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The controller's operator-facing values, in plain types: what the operator asks for
/// (Designation) and what the controller reports back (ServoStatus). The controller node
/// (vsrover/control/servo_node.h) takes and gives them; transport/servo_messages.h converts them
/// to and from their DDS messages (vsrover_msgs/Designation, vsrover_msgs/ServoStatus), so
/// operator tools, launchers and tests use the same values in one process or across DDS.
/// Units: metres, radians, seconds, pixels.
#pragma once

#include <cstdint>
#include <string>

namespace vsr::robot {

/// What the operator asks for (the message's action byte).
enum class DesignationAction : std::uint8_t {
  kFixate = 0,    ///< Centre and track the pixel; the base does not move.
  kApproach = 1,  ///< Designate the pixel and drive to it (a NaN pixel: the one designated).
  kCancel = 2,    ///< Stop the base, hold the head, abort.
};

/// One operator designation: a pixel clicked in a left image, and what to do with it.
struct Designation {
  double time = 0.0;     ///< Capture time of the left image clicked in (s).
  std::uint32_t id = 0;  ///< Increases with each designation.
  DesignationAction action = DesignationAction::kFixate;
  double u = 0.0;                 ///< Clicked pixel, column (left image, full resolution).
  double v = 0.0;                 ///< Clicked pixel, row.
  double stoppingDistance = 0.0;  ///< m; 0 keeps the servo's parameter.
};

/// The controller's state after a control cycle or a designation.
struct ServoStatus {
  double time = 0.0;                     ///< Capture time of the frame the status answers (s).
  std::uint32_t designationId = 0;       ///< Designation served or last served (0: none yet).
  std::string state;                     ///< Supervisor state name ("idle", "approaching", ...).
  bool tracking = false;                 ///< The designated feature is tracked in this frame.
  double u = 0.0;                        ///< Tracked position, column (left image).
  double v = 0.0;                        ///< Tracked position, row.
  double score = 0.0;                    ///< Tracker correlation score.
  double range = 0.0;                    ///< Stereo range to the feature (m; 0: none).
  double rangeSigma = 0.0;               ///< Its standard deviation (m; 0: none).
  double pan = 0.0;                      ///< Head pan (rad).
  double tilt = 0.0;                     ///< Head tilt (rad).
  double vCommand = 0.0;                 ///< Forward speed sent to the base (m/s).
  double wCommand = 0.0;                 ///< Turn rate sent to the base (rad/s).
  std::uint32_t parametersRevision = 0;  ///< Parameter set in force (0: the start-up one).
  std::string message;                   ///< The last notable event (transition, refusal).
};

}  // namespace vsr::robot
