// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The simulated rover's devices as robot/ interfaces over one vsr::sim::Simulator, in the same
/// process (vsr-sim run, vsr-demo, the closed-loop tests), and the drive, head and camera model
/// that vsr-world serves over DDS. Time is the simulator's: the caller advances it
/// (SimRobot::step() between control cycles in one process), so a run is deterministic. Not
/// thread-safe: one loop calls them.
#pragma once

#include <cstdint>
#include <optional>

#include "vsrover/robot/interfaces.h"
#include "vsrover/sim/simulator.h"

namespace vsr::simrover {

/// The simulator's clock.
class SimClock : public robot::Clock {
 public:
  explicit SimClock(const sim::Simulator& sim) : sim_(sim) {}
  [[nodiscard]] double now() const override;

 private:
  const sim::Simulator& sim_;
};

/// The simulator's stereo pair: grab() renders both cameras at the current simulated instant
/// (every call gives a new frame, sequence + 1) and keeps the frame's ground truth.
class SimStereoCamera : public robot::StereoCamera {
 public:
  explicit SimStereoCamera(sim::Simulator& sim) : sim_(sim) {}
  [[nodiscard]] robot::CameraModel model() const override;
  bool grab(robot::StereoFrame& frame, double timeoutSeconds) override;
  /// The next \p n grab() calls fail (a fault drill: dropped frames).
  void dropFrames(int n) { drop_ = n; }
  /// Ground truth of the last frame grabbed (target pixel, visibility, range ...).
  [[nodiscard]] const sim::Truth& lastTruth() const { return frame_.truth; }
  [[nodiscard]] std::uint64_t frames() const { return sequence_; }

 private:
  sim::Simulator& sim_;
  sim::StereoFrame frame_;
  std::uint64_t sequence_ = 0;
  int drop_ = 0;
};

/// The simulated head (Simulator::setHeadAngles / setHeadRates; limits from its options).
class SimPanTilt : public robot::PanTilt {
 public:
  explicit SimPanTilt(sim::Simulator& sim) : sim_(sim) {}
  [[nodiscard]] robot::HeadLimits limits() const override;
  void commandAngles(double pan, double tilt) override;
  void commandRates(double panRate, double tiltRate) override;
  [[nodiscard]] robot::HeadState state() const override;

 private:
  sim::Simulator& sim_;
};

/// The simulated base (Simulator::setDriveCommand: its latency, acceleration and wheel limits
/// apply); the state is the simulator's truth.
///
/// `stopped` follows robot::BaseState ("not moving and not accepting motion until a fresh
/// command"): stop() (or no command yet) makes the base stopped once its wheels are at rest, and
/// the next command() of any value is the fresh command that ends it. command(0, 0) included: a
/// zero command is a commanded standstill of a base that accepts motion, not a stop. stopReason
/// is "command" after a stop(), empty before the first command.
///
/// One rule for every host of the simulator. Behind a transport::DriveServer (vsr-world) it never
/// shows: the server sends zero commands as stop() and reports `stopped` and its reason from its
/// own state (watchdog, zero command, rejected command); only time, v, w and the odometer come
/// from here.
class SimDriveBase : public robot::DriveBase {
 public:
  explicit SimDriveBase(sim::Simulator& sim) : sim_(sim) {}
  void command(double v, double w) override;
  void stop() override;
  [[nodiscard]] robot::BaseState state() const override;

 private:
  sim::Simulator& sim_;
  bool stopped_ = true;
  bool everStopped_ = false;
};

/// An attitude sensor on the simulated chassis: roll and pitch of the mast body, rates from
/// the change over the last SimRobot::step().
class SimAttitudeSensor : public robot::AttitudeSensor {
 public:
  explicit SimAttitudeSensor(const sim::Simulator& sim);
  [[nodiscard]] std::optional<robot::Attitude> attitude() const override;
  /// Samples the chassis after a step (rates = change / dt).
  void update();

 private:
  const sim::Simulator& sim_;
  robot::Attitude last_;
  double yaw_ = 0.0;
};

/// All devices of the simulated rover; not copyable (the devices point at the simulator).
class SimRobot {
 public:
  /// \p withAttitude: give the controller the attitude sensor (the paper's rover had none).
  explicit SimRobot(sim::Simulator& sim, bool withAttitude = true);
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  /// The devices for the controller (attitude null without the sensor).
  [[nodiscard]] robot::Devices devices();
  /// Advances the simulator by \p dt seconds and samples the attitude sensor.
  void step(double dt);

  [[nodiscard]] sim::Simulator& simulator() { return sim_; }
  SimClock clock;
  SimStereoCamera camera;
  SimPanTilt head;
  SimDriveBase base;
  SimAttitudeSensor attitude;

 private:
  sim::Simulator& sim_;
  bool withAttitude_;
};

/// The camera model of the simulator's stereo rig.
robot::CameraModel cameraModel(const sim::Simulator& sim);

}  // namespace vsr::simrover
