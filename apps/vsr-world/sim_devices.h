// SPDX-License-Identifier: GPL-2.0-or-later
// The simulated rover's devices as robot/ interfaces over one vsr::sim::Simulator (not
// thread-safe: vsr-world calls them from its one loop).
#pragma once

#include "vsrover/robot/interfaces.h"
#include "vsrover/sim/simulator.h"

namespace vsr::worldapp {

/// The simulated base: commands go to Simulator::setDriveCommand (its latency and acceleration
/// limits apply); the state is the simulator's truth, stamped with simulated time.
class SimDriveBase : public robot::DriveBase {
 public:
  explicit SimDriveBase(sim::Simulator& sim) : sim_(sim) {}
  void command(double v, double w) override;
  void stop() override;
  [[nodiscard]] robot::BaseState state() const override;

 private:
  sim::Simulator& sim_;
  bool commanded_ = false;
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

/// The camera model of the simulator's stereo rig.
robot::CameraModel cameraModel(const sim::Simulator& sim);

}  // namespace vsr::worldapp
