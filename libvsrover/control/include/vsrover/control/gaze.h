// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Gaze fixation: image-based visual servoing of the pan-tilt head with ViSP.
///
/// The feature is a vpFeaturePoint (normalised image coordinates, depth Z from stereo range);
/// the task is vpServo::EYEINHAND_L_cVe_eJe with the head frame as end effector (cVe constant,
/// eJe(tilt) every cycle, HeadGeometry), so the joint rates are
///
///     qdot = -lambda J^+ (s - s*)  -  J^+ L cVb v_b,      J = L cVe eJe   (2x2)
///
/// where the second term feeds forward the base's own motion v_b (forward speed, yaw rate and,
/// when the attitude sensor measures them, chassis roll and pitch rates): the paper's named
/// improvement, so the head holds the gaze while the chassis turns and rocks instead of waiting
/// for the image error. A deadband zeroes the feedback term for errors of a pixel or two
/// (single-pixel jitter of the correlation peak must not make the head hunt); the rates are
/// saturated together (vpRobot::saturateVelocities keeps their direction) and the result says so.
#pragma once

#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include "vsrover/control/head_geometry.h"
#include "vsrover/core/geometry.h"
#include "vsrover/robot/state.h"

namespace vsr::control {

/// Gains and limits of the gaze servo. Defaults: the improved controller; GazeOptions::paper()
/// is the 1997 loop (constant gain, no feed-forward).
struct GazeOptions {
  /// Gain at zero error (1/s, > 0); with lambdaFar < lambdaNear the gain is ViSP's adaptive one
  /// (vpAdaptiveGain: high near the goal for precision, lower far from it against overshoot).
  /// Default 4.
  double lambdaNear = 4.0;
  /// Gain for large errors (1/s, 0 < lambdaFar <= lambdaNear; equal: a constant gain). Default 2.
  double lambdaFar = 2.0;
  /// Slope of the adaptive gain at zero error (vpAdaptiveGain's lambda'(0), > 0). Default 30.
  double lambdaSlope = 30.0;
  /// Errors at most this long (full-resolution pixels, >= 0) leave the feedback at zero.
  /// Default 1.5 (0.3 pixels of the 128x120 correlator).
  double deadbandPx = 1.5;
  /// Largest commanded rate of each axis (rad/s, > 0). Default 0.5 (~29 deg/s; the head can do
  /// 200 deg/s but the correlator must keep up).
  double maxRate = 0.5;
  /// Where the feature should sit, as an offset from the principal point (full-res pixels,
  /// x right, y down). Default (0, 0): the image centre.
  Point2d offset;
  /// Feed forward the base's motion (yaw rate, forward speed). Default true (paper: false).
  bool feedForward = true;
  /// Also feed forward chassis roll and pitch rates when the attitude sensor gives them.
  /// Default true (paper: false).
  bool feedForwardAttitude = true;
  /// Depth used until stereo gives one (m, > 0). Default 10.
  double defaultDepth = 10.0;

  /// The 1997 loop: constant gain 1.2/s at 2 Hz, deadband 2.5 px (half a 128x120 pixel), no
  /// feed-forward.
  static GazeOptions paper();
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// What the servo is given each cycle.
struct GazeInput {
  Point2d feature;     ///< Tracked feature, left image, full-resolution pixels.
  double depth = 0.0;  ///< Depth Z of the feature (m); <= 0: GazeOptions::defaultDepth.
  double pan = 0.0;    ///< Head angles now (rad).
  double tilt = 0.0;
  double v = 0.0;                  ///< Base forward speed (m/s).
  double w = 0.0;                  ///< Base yaw rate (rad/s, counter-clockwise).
  bool haveAttitudeRates = false;  ///< rollRate and pitchRate are measured.
  double rollRate = 0.0;           ///< Chassis roll rate (rad/s, left side up positive).
  double pitchRate = 0.0;          ///< Chassis pitch rate (rad/s, nose up positive).
  bool feedback = true;  ///< Use the image error (false: feed-forward only, e.g. no sighting).
};

/// The servo's output.
struct GazeCommand {
  double panRate = 0.0;  ///< rad/s, after saturation.
  double tiltRate = 0.0;
  Point2d errorPx;              ///< Feature minus desired position (full-resolution pixels).
  double errorNorm = 0.0;       ///< Length of errorPx.
  bool inDeadband = false;      ///< The feedback term was zeroed.
  bool saturated = false;       ///< The rates were scaled down to maxRate.
  double lambda = 0.0;          ///< Gain used.
  double feedForwardPan = 0.0;  ///< The feed-forward part of the rates (before saturation).
  double feedForwardTilt = 0.0;
};

/// Body motion over an interval, for predictImageMotion(): forward distance (m) and the yaw,
/// roll and pitch changes (rad; roll left side up, pitch nose up positive).
struct BodyMotion {
  double forward = 0.0;
  double yaw = 0.0;
  double roll = 0.0;
  double pitch = 0.0;
};

/// First-order image motion (full-resolution pixels, x right, y down) of a static point seen at
/// \p pixel with depth \p depth (m) when the head turns by (\p dpan, \p dtilt) from (\p pan,
/// \p tilt) and the body moves by \p body: ds = L (cVe eJe dq + cVb db). The tracker's motion
/// hint.
Point2d predictImageMotion(const HeadGeometry& geometry, const robot::CameraModel& camera,
                           Point2d pixel, double depth, double pan, double tilt, double dpan,
                           double dtilt, const BodyMotion& body);

/// The gaze servo (holds the vpServo task). Not thread-safe.
class GazeController {
 public:
  /// \throws vsr::InvalidArgument for invalid options or geometry.
  GazeController(const GazeOptions& options, const HeadGeometry& geometry,
                 const robot::CameraModel& camera);
  GazeController(const GazeController&) = delete;
  GazeController& operator=(const GazeController&) = delete;
  ~GazeController();

  [[nodiscard]] const GazeOptions& options() const { return options_; }
  /// Desired feature position (principal point + offset), full-resolution pixels.
  [[nodiscard]] Point2d desired() const;
  /// One cycle of the control law.
  [[nodiscard]] GazeCommand compute(const GazeInput& in);

 private:
  GazeOptions options_;
  HeadGeometry geometry_;
  robot::CameraModel camera_;
  vpFeaturePoint s_;   // current feature (the task keeps pointers to both)
  vpFeaturePoint sd_;  // desired feature
  vpServo task_;
};

}  // namespace vsr::control
