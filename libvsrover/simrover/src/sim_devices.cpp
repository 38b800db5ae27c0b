// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/simrover/sim_devices.h"

#include <numbers>
#include <utility>

#include "vsrover/core/units.h"

namespace vsr::simrover {
namespace {}

double SimClock::now() const {
  return sim_.time();
}

robot::CameraModel SimStereoCamera::model() const {
  return cameraModel(sim_);
}

bool SimStereoCamera::grab(robot::StereoFrame& frame, double /*timeoutSeconds*/) {
  if (drop_ > 0) {
    --drop_;
    return false;
  }
  sim_.renderStereo(frame_);
  frame.time = frame_.truth.time;
  frame.sequence = sequence_++;
  // Hand the pixels over without a copy; the buffers come back to the renderer next time.
  std::swap(frame.left, frame_.left);
  std::swap(frame.right, frame_.right);
  return true;
}

robot::HeadLimits SimPanTilt::limits() const {
  const sim::PanTiltOptions& o = sim_.head().options();
  return robot::HeadLimits{o.panMinDeg * kRadPerDeg, o.panMaxDeg * kRadPerDeg,
                           o.tiltMinDeg * kRadPerDeg, o.tiltMaxDeg * kRadPerDeg,
                           o.maxRateDegS * kRadPerDeg};
}

void SimPanTilt::commandAngles(double pan, double tilt) {
  sim_.setHeadAngles(pan, tilt);
}

void SimPanTilt::commandRates(double panRate, double tiltRate) {
  sim_.setHeadRates(panRate, tiltRate);
}

robot::HeadState SimPanTilt::state() const {
  const sim::Truth t = sim_.truth();
  return robot::HeadState{t.time, t.pan, t.tilt, t.panRate, t.tiltRate};
}

void SimDriveBase::command(double v, double w) {
  sim_.setDriveCommand(v, w);
  stopped_ = false;
}

void SimDriveBase::stop() {
  sim_.setDriveCommand(0.0, 0.0);
  stopped_ = true;
  everStopped_ = true;
}

robot::BaseState SimDriveBase::state() const {
  const sim::Truth t = sim_.truth();
  robot::BaseState s;
  s.time = t.time;
  s.v = t.drive.v;
  s.w = t.drive.w;
  s.stopped = stopped_ && t.drive.v == 0.0 && t.drive.w == 0.0;
  if (s.stopped && everStopped_) s.stopReason = "command";
  s.odometer = t.odometer;
  return s;
}

SimAttitudeSensor::SimAttitudeSensor(const sim::Simulator& sim) : sim_(sim) {
  const sim::Truth t = sim_.truth();
  last_.time = t.time;
  last_.roll = t.chassis.roll;
  last_.pitch = t.chassis.pitch;
  yaw_ = t.chassis.yaw;
}

std::optional<robot::Attitude> SimAttitudeSensor::attitude() const {
  return last_;
}

void SimAttitudeSensor::update() {
  const sim::Truth t = sim_.truth();
  const double dt = t.time - last_.time;
  robot::Attitude a;
  a.time = t.time;
  a.roll = t.chassis.roll;
  a.pitch = t.chassis.pitch;
  if (dt > 0.0) {
    a.rollRate = (a.roll - last_.roll) / dt;
    a.pitchRate = (a.pitch - last_.pitch) / dt;
    double dyaw = t.chassis.yaw - yaw_;
    while (dyaw > std::numbers::pi) dyaw -= 2.0 * std::numbers::pi;
    while (dyaw < -std::numbers::pi) dyaw += 2.0 * std::numbers::pi;
    a.yawRate = dyaw / dt;
  }
  yaw_ = t.chassis.yaw;
  last_ = a;
}

SimRobot::SimRobot(sim::Simulator& sim, bool withAttitude)
    : clock(sim),
      camera(sim),
      head(sim),
      base(sim),
      attitude(sim),
      sim_(sim),
      withAttitude_(withAttitude) {}

robot::Devices SimRobot::devices() {
  return robot::Devices{&clock, &camera, &head, &base, withAttitude_ ? &attitude : nullptr};
}

void SimRobot::step(double dt) {
  sim_.step(dt);
  attitude.update();
}

robot::CameraModel cameraModel(const sim::Simulator& sim) {
  const sim::CameraIntrinsics& k = sim.rig().intrinsics();
  return robot::CameraModel{
      k.width, k.height, k.px, k.py, k.u0, k.v0, sim.rig().options().baseline};
}

}  // namespace vsr::simrover
