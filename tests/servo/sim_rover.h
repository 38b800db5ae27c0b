// SPDX-License-Identifier: GPL-2.0-or-later
// The simulated rover in the test process, as robot/ devices over one vsr::sim::Simulator (the
// test steps simulated time between control cycles), with a drive that records every command
// it gets, and the scenario's calibration (computed once per test process).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "vsrover/control/servo.h"
#include "vsrover/robot/interfaces.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/sim/simulator.h"
#include "vsrover/simrover/sim_calibration.h"

namespace vsr::servotest {

inline std::string scenarioFile(const std::string& name) {
  return std::string(VSR_SCENARIO_DIR) + "/" + name;
}

/// The default controller's calibration of the scenario's cameras (once per process).
inline const StereoCalibration& calibrationFor(const sim::Scenario& s, const std::string& preset) {
  static const StereoCalibration c =
      simrover::calibrateSimCameras(s.sim, s.dataPath, control::ServoOptions::preset(preset).range,
                                    s.seed,
                                    std::filesystem::temp_directory_path() /
                                        ("vsr_servo_test_calib_" + std::to_string(::getpid())))
          .calibration;
  return c;
}

class SimClock : public robot::Clock {
 public:
  explicit SimClock(const sim::Simulator& s) : sim_(s) {}
  [[nodiscard]] double now() const override { return sim_.time(); }

 private:
  const sim::Simulator& sim_;
};

/// Renders a new pair on every grab() (at the current simulated time).
class SimCamera : public robot::StereoCamera {
 public:
  explicit SimCamera(sim::Simulator& s) : sim_(s) {}
  [[nodiscard]] robot::CameraModel model() const override {
    const sim::CameraIntrinsics& k = sim_.rig().intrinsics();
    return robot::CameraModel{k.width, k.height, k.px, k.py, k.u0, k.v0, sim_.rig().options().baseline};
  }
  bool grab(robot::StereoFrame& frame, double) override {
    sim::StereoFrame f;
    sim_.renderStereo(f);
    frame.time = sim_.time();
    frame.sequence = ++sequence_;
    frame.left = std::move(f.left);
    frame.right = std::move(f.right);
    return true;
  }

 private:
  sim::Simulator& sim_;
  std::uint64_t sequence_ = 0;
};

class SimHead : public robot::PanTilt {
 public:
  explicit SimHead(sim::Simulator& s) : sim_(s) {}
  [[nodiscard]] robot::HeadLimits limits() const override {
    constexpr double kDeg = std::numbers::pi / 180.0;
    const sim::PanTiltOptions& o = sim_.head().options();
    return robot::HeadLimits{o.panMinDeg * kDeg, o.panMaxDeg * kDeg, o.tiltMinDeg * kDeg,
                             o.tiltMaxDeg * kDeg, o.maxRateDegS * kDeg};
  }
  void commandAngles(double pan, double tilt) override {
    ++commands;
    sim_.setHeadAngles(pan, tilt);
  }
  void commandRates(double panRate, double tiltRate) override {
    ++commands;
    sim_.setHeadRates(panRate, tiltRate);
  }
  [[nodiscard]] robot::HeadState state() const override {
    const sim::Truth t = sim_.truth();
    return robot::HeadState{t.time, t.pan, t.tilt, t.panRate, t.tiltRate};
  }
  int commands = 0;

 private:
  sim::Simulator& sim_;
};

/// Counts what it is told: motion commands (v or w not 0), zero commands and stops.
class RecordingBase : public robot::DriveBase {
 public:
  explicit RecordingBase(sim::Simulator& s) : sim_(s) {}
  void command(double v, double w) override {
    if (v != 0.0 || w != 0.0) {
      ++moves;
      maxV = std::max(maxV, std::abs(v));
    } else {
      ++stops;
    }
    sim_.setDriveCommand(v, w);
    stopped_ = v == 0.0 && w == 0.0;
  }
  void stop() override {
    ++stops;
    sim_.setDriveCommand(0.0, 0.0);
    stopped_ = true;
  }
  [[nodiscard]] robot::BaseState state() const override {
    const sim::Truth t = sim_.truth();
    robot::BaseState s;
    s.time = t.time;
    s.v = t.drive.v;
    s.w = t.drive.w;
    s.stopped = stopped_ && t.drive.v == 0.0 && t.drive.w == 0.0;
    s.odometer = t.odometer;
    return s;
  }
  void reset() { moves = stops = 0; maxV = 0.0; }
  int moves = 0;
  int stops = 0;
  double maxV = 0.0;

 private:
  sim::Simulator& sim_;
  bool stopped_ = true;
};

/// The whole simulated rover.
struct SimRover {
  explicit SimRover(const sim::Scenario& s) : sim(s), clock(sim), camera(sim), head(sim), base(sim) {}
  robot::Devices devices() { return robot::Devices{&clock, &camera, &head, &base, nullptr}; }
  sim::Simulator sim;
  SimClock clock;
  SimCamera camera;
  SimHead head;
  RecordingBase base;
};

}  // namespace vsr::servotest
