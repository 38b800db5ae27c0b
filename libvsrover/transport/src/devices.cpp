// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/devices.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "vsrover/transport/topics.h"

namespace vsr::transport {

DdsClock::DdsClock(const Participant& participant, std::string_view ns)
    : topic_(participant, topicName(ns, topic::kClock)),
      reader_(participant, topic_, sensorQos()) {}

void DdsClock::poll() const {
  reader_.take([&](const ClockMsg& m, const SampleMeta&) { latest_ = toSeconds(m.clock); });
}

double DdsClock::now() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  poll();
  return latest_.value_or(0.0);
}

bool DdsClock::running() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  poll();
  return latest_.has_value();
}

bool DdsClock::waitForClock(double timeoutSeconds) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (!running()) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

void rollPitchFromQuaternion(double x, double y, double z, double w, double& roll, double& pitch) {
  // ZYX (yaw, pitch, roll) Euler angles of the body in a z-up world. The quaternion's pitch
  // about y is positive nose down in a right-handed x-forward, y-left, z-up frame; robot::Attitude
  // has pitch positive nose up and roll positive right side down, i.e. the same sign as a
  // rotation about +x. Hence the sign of pitch.
  const double sinr = 2.0 * (w * x + y * z);
  const double cosr = 1.0 - 2.0 * (x * x + y * y);
  roll = std::atan2(sinr, cosr);
  double sinp = 2.0 * (w * y - z * x);
  sinp = sinp > 1.0 ? 1.0 : (sinp < -1.0 ? -1.0 : sinp);
  pitch = -std::asin(sinp);
}

void quaternionFromRollPitchYaw(double roll, double pitch, double yaw, double& x, double& y,
                                double& z, double& w) {
  const double p = -pitch;  // about +y, see rollPitchFromQuaternion
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(p / 2), sp = std::sin(p / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  w = cr * cp * cy + sr * sp * sy;
  x = sr * cp * cy - cr * sp * sy;
  y = cr * sp * cy + sr * cp * sy;
  z = cr * cp * sy - sr * sp * cy;
}

DdsAttitudeSensor::DdsAttitudeSensor(const Participant& participant, std::string_view ns)
    : topic_(participant, topicName(ns, topic::kImu)), reader_(participant, topic_, sensorQos()) {}

std::optional<robot::Attitude> DdsAttitudeSensor::attitude() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  reader_.take([&](const ImuMsg& m, const SampleMeta&) {
    robot::Attitude a;
    a.time = toSeconds(m.header.stamp);
    rollPitchFromQuaternion(m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w,
                            a.roll, a.pitch);
    a.rollRate = m.angular_velocity.x;
    a.pitchRate = -m.angular_velocity.y;
    a.yawRate = m.angular_velocity.z;
    latest_ = a;
  });
  return latest_;
}

void DdsDevicesOptions::validate() const {
  DdsDriveBaseOptions{ns, commandDeadline}.validate();
}

DdsDevices::DdsDevices(const Participant& participant, const DdsDevicesOptions& options)
    : options_((options.validate(), options)),
      drive_(participant, DdsDriveBaseOptions{options.ns, options.commandDeadline}),
      head_(participant, DdsPanTiltOptions{options.ns, options.commandDeadline}),
      camera_(participant, DdsStereoCameraOptions{options.ns}) {
  if (options.useSimTime) {
    auto c = std::make_unique<DdsClock>(participant, options.ns);
    simClock_ = c.get();
    clock_ = std::move(c);
  } else {
    clock_ = std::make_unique<SystemClock>();
  }
  if (options.attitude) attitude_ = std::make_unique<DdsAttitudeSensor>(participant, options.ns);
}

robot::Devices DdsDevices::devices() {
  return robot::Devices{clock_.get(), &camera_, &head_, &drive_, attitude_.get()};
}

std::string DdsDevices::waitForServers(double timeoutSeconds) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  auto left = [&] {
    return std::max(0.0,
                    std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count());
  };
  std::string missing;
  auto add = [&](const char* what) {
    missing += missing.empty() ? what : std::string(", ") + what;
  };
  if (!drive_.waitForServer(left())) add("drive (vsr-drive)");
  if (!head_.waitForServer(left())) add("pan-tilt (vsr-pantilt)");
  if (!camera_.waitForServer(left())) add("camera (vsr-camera)");
  if (simClock_ != nullptr && !simClock_->waitForClock(left())) add("clock (vsr-world)");
  return missing;
}

}  // namespace vsr::transport
