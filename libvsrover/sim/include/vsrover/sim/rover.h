// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The simulated Marsokhod: a six-wheel skid-steer base whose passively articulated chassis
/// follows the ground, and a pan-tilt head on a mast.
///
/// Body frame: origin at the centre of the middle axle, x forward, y left, z up. Its pose in the
/// world is wMb = T(x, y, z) Rz(yaw) Ry(-pitch) Rx(roll): yaw counter-clockwise from +x, pitch
/// positive nose up, roll positive left side up.
///
/// Chassis: a front and a rear segment joined at the middle axle (like two bogies sharing it).
/// For each axle i (front, middle, rear) with wheel contact heights zL, zR: height
/// z_i = (zL + zR) / 2 and roll phi_i = atan2(zL - zR, track). Segment pitches:
/// theta_f = atan2(z_front - z_mid, axle_spacing), theta_r = atan2(z_mid - z_rear, axle_spacing);
/// segment rolls: (phi_front + phi_mid) / 2 and (phi_mid + phi_rear) / 2. The mast's body
/// bisects the two segments (the paper's averaging linkage): pitch = (theta_f + theta_r) / 2,
/// roll = (phi_front + 2 phi_mid + phi_rear) / 4, z = z_mid + wheel_radius. A rock of height h
/// under one middle wheel thus rolls the mast by atan(h / track) / 2 (about 2 degrees for
/// h = 5.6 cm and a 0.8 m track).
///
/// Head frame: bMh = T(mast) Rz(pan) Ry(-tilt): pan counter-clockwise seen from above (0 looks
/// along the body's x), tilt positive looking up.
#pragma once

#include <deque>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vsrover/sim/terrain.h"

namespace vsr::sim {

/// Skid-steer base: geometry and limits.
struct DriveOptions {
  double maxSpeed =
      0.09;  ///< Forward/backward speed limit (m/s, > 0). Default 0.09 (paper: 7-10 cm/s).
  double maxTurnRate = 0.25;    ///< Turn rate limit (rad/s, > 0). Default 0.25.
  double maxWheelSpeed = 0.12;  ///< Wheel ground speed limit (m/s, > 0); (v, w) are scaled down
                                ///< together. Default 0.12.
  double maxAccel = 0.2;        ///< Speed change limit (m/s^2, > 0). Default 0.2.
  double maxTurnAccel = 0.5;    ///< Turn rate change limit (rad/s^2, > 0). Default 0.5.
  double latency = 0.1;         ///< Time from a command to its effect (s, 0 .. 5). Default 0.1.
  double turnSlip =
      0.0;  ///< Share of the commanded turn rate lost by skidding (0 .. 0.9). Default 0.
  double track =
      0.8;  ///< Wheel centre to wheel centre across (m, > 0). Default 0.8 (1 m wide rover).
  double axleSpacing =
      0.6;  ///< Front-middle and middle-rear axle distance (m, > 0). Default 0.6 (1.5 m long).
  double wheelRadius = 0.175;  ///< Wheel radius (m, > 0). Default 0.175.

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// Mast and pan-tilt unit.
struct PanTiltOptions {
  double mastX =
      0.0;  ///< Pan axis position in the body frame (m). Default (0, 0.3, 1.3): 1.3 m above
  double mastY = 0.3;  ///< the centre axle, 0.3 m left of centre (the paper's mast).
  double mastZ = 1.3;
  double panMinDeg = -180.0;  ///< Pan range (degrees). Default [-180, 180] (360 degrees).
  double panMaxDeg = 180.0;
  double tiltMinDeg = -90.0;  ///< Tilt range (degrees). Default [-90, 30] (120 degrees).
  double tiltMaxDeg = 30.0;
  double maxRateDegS = 200.0;     ///< Rate limit of each axis (deg/s, > 0). Default 200.
  double resolutionArcmin = 3.0;  ///< Step of the axes (arcmin, >= 0; 0: continuous). Default 3.
  double latency = 0.05;          ///< Time from a command to its effect (s, 0 .. 5). Default 0.05.

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// Pose and shape of the chassis on the ground (angles in radians).
struct ChassisState {
  double x = 0.0;                        ///< Body origin (middle axle centre), world x (m).
  double y = 0.0;                        ///< World y (m).
  double z = 0.0;                        ///< World z (m).
  double yaw = 0.0;                      ///< Heading, counter-clockwise from +x.
  double pitch = 0.0;                    ///< Nose up positive (the bisector of the segments).
  double roll = 0.0;                     ///< Left side up positive.
  double frontPitch = 0.0;               ///< Front segment pitch.
  double rearPitch = 0.0;                ///< Rear segment pitch.
  double axleRoll[3] = {0.0, 0.0, 0.0};  ///< Roll of the front, middle, rear axle.
  /// Height of the bottom of each wheel (FL, FR, ML, MR, RL, RR), metres.
  double wheelZ[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

  /// Pose of the body in the world (world <- body).
  [[nodiscard]] vpHomogeneousMatrix wMb() const;
};

/// What the base did with the last command.
struct DriveStatus {
  double commandedV = 0.0;  ///< Active command (m/s, rad/s), after latency.
  double commandedW = 0.0;
  double v = 0.0;             ///< Actual forward speed (m/s).
  double w = 0.0;             ///< Actual turn rate (rad/s).
  bool speedLimited = false;  ///< The command exceeded maxSpeed.
  bool turnLimited = false;   ///< The command exceeded maxTurnRate.
  bool wheelLimited = false;  ///< A wheel would have exceeded maxWheelSpeed.
  bool accelLimited = false;  ///< The actual speed or turn rate is still ramping to the command.
};

/// Places the chassis at (x, y, yaw) on \p terrain: wheel contacts, segment angles, body pose.
ChassisState settleChassis(const Terrain& terrain, const DriveOptions& options, double x, double y,
                           double yaw);

/// The six-wheel skid-steer base.
class SkidSteerBase {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  SkidSteerBase(const DriveOptions& options, const Terrain& terrain, double x, double y,
                double yaw);

  [[nodiscard]] const DriveOptions& options() const { return options_; }
  /// Commands forward speed \p v (m/s) and turn rate \p w (rad/s) at time \p now; effective
  /// after the latency. Values beyond the limits are clipped (DriveStatus says so).
  void command(double now, double v, double w);
  /// Advances from \p now by \p dt seconds (internally in steps of at most 10 ms).
  void step(double now, double dt);
  /// Moves the base to (x, y, yaw) at rest (for setting up a run).
  void place(double x, double y, double yaw);

  [[nodiscard]] const ChassisState& chassis() const { return chassis_; }
  [[nodiscard]] const DriveStatus& status() const { return status_; }
  /// Distance driven so far (m, along the path).
  [[nodiscard]] double odometer() const { return odometer_; }

 private:
  void substep(double now, double dt);
  DriveOptions options_;
  const Terrain* terrain_;
  ChassisState chassis_;
  DriveStatus status_;
  std::deque<std::pair<double, std::pair<double, double>>> pending_;  // (effective time, (v, w))
  double odometer_ = 0.0;
};

/// Pan-tilt command: absolute angles (rad) or rates (rad/s).
struct PanTiltCommand {
  enum class Mode { kPosition, kRate };
  Mode mode = Mode::kPosition;
  double pan = 0.0;
  double tilt = 0.0;
};

/// What the pan-tilt unit did with the last command.
struct PanTiltStatus {
  bool panAtLimit = false;   ///< The pan target or motion hit the pan range.
  bool tiltAtLimit = false;  ///< Same for tilt.
  bool rateLimited = false;  ///< An axis moved at the rate limit.
};

/// The pan-tilt unit: rate-limited, stepped (resolution), with command latency.
class PanTiltUnit {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  explicit PanTiltUnit(const PanTiltOptions& options, double pan = 0.0, double tilt = 0.0);

  [[nodiscard]] const PanTiltOptions& options() const { return options_; }
  /// Commands the head at time \p now (effective after the latency).
  void command(double now, const PanTiltCommand& cmd);
  /// Advances from \p now by \p dt seconds.
  void step(double now, double dt);
  /// Sets the angles at once (no latency, no rate limit; clipped to the range), e.g. to start a
  /// run fixated on the target. Cancels pending commands.
  void place(double pan, double tilt);

  /// Actual angles (rad), on the resolution's steps: what the encoders read and the cameras see.
  [[nodiscard]] double pan() const { return quantise(pan_); }
  [[nodiscard]] double tilt() const { return quantise(tilt_); }
  /// Actual rates over the last step (rad/s).
  [[nodiscard]] double panRate() const { return panRate_; }
  [[nodiscard]] double tiltRate() const { return tiltRate_; }
  [[nodiscard]] const PanTiltStatus& status() const { return status_; }
  /// Pose of the head frame in the body frame for the actual angles.
  [[nodiscard]] vpHomogeneousMatrix bMh() const;
  /// Same for any angles.
  [[nodiscard]] vpHomogeneousMatrix bMh(double pan, double tilt) const;

 private:
  [[nodiscard]] double quantise(double a) const;
  PanTiltOptions options_;
  double pan_ = 0.0;
  double tilt_ = 0.0;
  double panRate_ = 0.0;
  double tiltRate_ = 0.0;
  PanTiltCommand active_;
  bool haveCommand_ = false;
  std::deque<std::pair<double, PanTiltCommand>> pending_;
  PanTiltStatus status_;
};

}  // namespace vsr::sim
