// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What travels down the link from the rover to the operator: the left camera's frames (as
/// JPEG, at the console's image rate), the servo's status, parameter answers, the simulator's
/// ground truth, the head's angles and its status (the pan-tilt's command counters and its
/// last rejection: what became of a look-around command), and an on-board sequence's panorama
/// frames and report.
/// The console's DDS side turns samples into these items as they arrive; they wait on the
/// downlink (link.h) and then reach the console's view of the rover (rover_view.h).
#pragma once

#include <string>
#include <variant>

#include "vsrover/robot/operator.h"
#include "vsrover/robot/state.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/parameters.h"
#include "vsrover/transport/servo_messages.h"

namespace vsr::console {

/// A left camera frame.
struct DownImage {
  double stamp = 0.0;  ///< Capture time (rover time, s).
  int width = 0;       ///< Pixels.
  int height = 0;      ///< Pixels.
  std::string jpeg;    ///< The frame, JPEG-encoded.
};

/// A node's answer to a parameter set.
struct DownAnswer {
  std::string node;                   ///< "servo", "drive" or "sequence".
  transport::ParameterAnswer answer;  ///< What the node said.
};

/// One frame of an on-board sequence's panorama.
struct DownPanorama {
  double stamp = 0.0;  ///< Capture time (rover time, s).
  std::string label;   ///< The frame's label (its pan and tilt), as the rover named it.
  std::string jpeg;    ///< The frame, JPEG-encoded.
};

/// An on-board sequence's report.
struct DownReport {
  std::string yaml;  ///< The report as the rover wrote it.
};

/// One item on the downlink.
using Down = std::variant<DownImage, robot::ServoStatus, DownAnswer, transport::SimTruth,
                          robot::HeadState, DownPanorama, DownReport, transport::HeadStatusReport>;

}  // namespace vsr::console
