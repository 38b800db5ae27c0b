// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What the rover's hardware reports and accepts, in plain value types shared by the control
/// layer, the simulator and the DDS clients. Units: metres, radians, seconds.
#pragma once

#include <cstdint>
#include <string>

#include "vsrover/core/image.h"

namespace vsr::robot {

/// Pinhole model of the stereo pair (left camera; the right one has the same intrinsics and
/// sits `baseline` metres to its right).
struct CameraModel {
  int width = 640;         ///< Image columns.
  int height = 480;        ///< Image rows.
  double px = 1282.0;      ///< Focal length in pixels, horizontally (f / pixel width).
  double py = 1041.0;      ///< Focal length in pixels, vertically.
  double u0 = 319.5;       ///< Principal point, column.
  double v0 = 239.5;       ///< Principal point, row.
  double baseline = 0.25;  ///< Distance between the optical centres (m).
};

/// One stereo pair, taken at the same instant.
struct StereoFrame {
  double time = 0.0;           ///< Capture time (s, on the robot's clock).
  std::uint64_t sequence = 0;  ///< Increases by one per frame from the same source.
  GrayImage left;
  GrayImage right;
};

/// Limits of the pan-tilt head (the paper's mast: 360 deg pan, 120 deg tilt, 200 deg/s).
struct HeadLimits {
  double panMin = -3.14159265358979;  ///< rad
  double panMax = 3.14159265358979;   ///< rad
  double tiltMin = -1.0471975511966;  ///< rad (-60 deg)
  double tiltMax = 1.0471975511966;   ///< rad (+60 deg)
  double maxRate = 3.49065850398866;  ///< rad/s (200 deg/s)
};

/// What the head reports.
struct HeadState {
  double time = 0.0;      ///< When the angles were read (s).
  double pan = 0.0;       ///< rad, positive to the left (counter-clockwise seen from above)
  double tilt = 0.0;      ///< rad, positive up
  double panRate = 0.0;   ///< rad/s
  double tiltRate = 0.0;  ///< rad/s
};

/// What the base reports.
struct BaseState {
  double time = 0.0;
  double v = 0.0;          ///< Forward speed being executed (m/s).
  double w = 0.0;          ///< Turn rate being executed (rad/s, positive to the left).
  bool stopped = true;     ///< Not moving and not accepting motion until a fresh command.
  std::string stopReason;  ///< Why it stopped (watchdog, command, e-stop), empty when moving.
  double odometer = 0.0;   ///< Distance driven (m), from wheel odometry.
};

/// Chassis attitude, when the rover measures it (inclinometers, IMU).
struct Attitude {
  double time = 0.0;
  double roll = 0.0;       ///< rad, positive right side down
  double pitch = 0.0;      ///< rad, positive nose up
  double rollRate = 0.0;   ///< rad/s
  double pitchRate = 0.0;  ///< rad/s
  double yawRate = 0.0;    ///< rad/s
};

}  // namespace vsr::robot
