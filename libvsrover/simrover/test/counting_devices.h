// SPDX-License-Identifier: GPL-2.0-or-later
// What the controller tells the simulated rover, counted: thin decorators over the robot/
// interfaces (any drive base, any head) and the scenario's simulated rover (simrover::SimRobot)
// with its drive and head counted, for tests that check what a node commanded, not only where the
// rover went.
#pragma once

#include "vsrover/robot/interfaces.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/sim/simulator.h"
#include "vsrover/simrover/sim_devices.h"

namespace vsr::simtest {

/// Passes every call on to the base it wraps and counts them: motion commands (v or w not 0),
/// and stops (stop() and zero commands alike: either holds the base).
class CountingDriveBase : public robot::DriveBase {
 public:
  explicit CountingDriveBase(robot::DriveBase& base) : base_(base) {}
  void command(double v, double w) override {
    if (v != 0.0 || w != 0.0) {
      ++moves;
    } else {
      ++stops;
    }
    base_.command(v, w);
  }
  void stop() override {
    ++stops;
    base_.stop();
  }
  [[nodiscard]] robot::BaseState state() const override { return base_.state(); }
  void reset() { moves = stops = 0; }

  int moves = 0;
  int stops = 0;

 private:
  robot::DriveBase& base_;
};

/// Passes every call on to the head it wraps and counts the commands (angles and rates).
class CountingPanTilt : public robot::PanTilt {
 public:
  explicit CountingPanTilt(robot::PanTilt& head) : head_(head) {}
  [[nodiscard]] robot::HeadLimits limits() const override { return head_.limits(); }
  void commandAngles(double pan, double tilt) override {
    ++commands;
    head_.commandAngles(pan, tilt);
  }
  void commandRates(double panRate, double tiltRate) override {
    ++commands;
    head_.commandRates(panRate, tiltRate);
  }
  [[nodiscard]] robot::HeadState state() const override { return head_.state(); }

  int commands = 0;

 private:
  robot::PanTilt& head_;
};

/// A scenario's simulated rover (simrover::SimRobot without the attitude sensor) with its drive and
/// head counted; devices() hands the counting ones to the controller.
struct CountedSimRover {
  explicit CountedSimRover(const sim::Scenario& s)
      : sim(s), robot(sim, /*withAttitude=*/false), base(robot.base), head(robot.head) {}
  CountedSimRover(const CountedSimRover&) = delete;
  CountedSimRover& operator=(const CountedSimRover&) = delete;

  [[nodiscard]] robot::Devices devices() {
    robot::Devices d = robot.devices();
    d.base = &base;
    d.head = &head;
    return d;
  }

  sim::Simulator sim;
  simrover::SimRobot robot;
  CountingDriveBase base;
  CountingPanTilt head;
};

}  // namespace vsr::simtest
