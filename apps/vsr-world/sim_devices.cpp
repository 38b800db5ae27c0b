// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim_devices.h"

#include <numbers>

namespace vsr::worldapp {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

void SimDriveBase::command(double v, double w) {
  sim_.setDriveCommand(v, w);
  commanded_ = v != 0.0 || w != 0.0;
}

void SimDriveBase::stop() {
  sim_.setDriveCommand(0.0, 0.0);
  commanded_ = false;
}

robot::BaseState SimDriveBase::state() const {
  const sim::Truth t = sim_.truth();
  robot::BaseState s;
  s.time = t.time;
  s.v = t.drive.v;
  s.w = t.drive.w;
  s.stopped = !commanded_ && t.drive.v == 0.0 && t.drive.w == 0.0;
  s.odometer = t.odometer;
  return s;
}

robot::HeadLimits SimPanTilt::limits() const {
  const sim::PanTiltOptions& o = sim_.head().options();
  return robot::HeadLimits{o.panMinDeg * kDeg, o.panMaxDeg * kDeg, o.tiltMinDeg * kDeg,
                           o.tiltMaxDeg * kDeg, o.maxRateDegS * kDeg};
}

void SimPanTilt::commandAngles(double pan, double tilt) { sim_.setHeadAngles(pan, tilt); }

void SimPanTilt::commandRates(double panRate, double tiltRate) { sim_.setHeadRates(panRate, tiltRate); }

robot::HeadState SimPanTilt::state() const {
  const sim::Truth t = sim_.truth();
  return robot::HeadState{t.time, t.pan, t.tilt, t.panRate, t.tiltRate};
}

robot::CameraModel cameraModel(const sim::Simulator& sim) {
  const sim::CameraIntrinsics& k = sim.rig().intrinsics();
  return robot::CameraModel{k.width, k.height, k.px, k.py, k.u0, k.v0, sim.rig().options().baseline};
}

}  // namespace vsr::worldapp
