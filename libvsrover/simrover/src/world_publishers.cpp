// SPDX-License-Identifier: GPL-2.0-or-later
#include "world_publishers.h"

#include "vsrover/transport/devices.h"
#include "vsrover/transport/topics.h"

namespace vsr::simrover {

namespace tr = vsr::transport;

tr::SimTruth toSimTruth(const sim::Truth& t, std::uint64_t frame) {
  tr::SimTruth s;
  s.time = t.time;
  s.x = t.chassis.x;
  s.y = t.chassis.y;
  s.z = t.chassis.z;
  s.yaw = t.chassis.yaw;
  s.pitch = t.chassis.pitch;
  s.roll = t.chassis.roll;
  s.pan = t.pan;
  s.tilt = t.tilt;
  s.v = t.drive.v;
  s.w = t.drive.w;
  s.odometer = t.odometer;
  s.range = t.range;
  s.groundDistance = t.groundDistance;
  s.targetInImage = t.left.inFront && t.left.inImage;
  s.targetU = t.left.pixel.x;
  s.targetV = t.left.pixel.y;
  s.frame = frame;
  return s;
}

WorldPublishers::WorldPublishers(const tr::Participant& participant, std::string_view worldNs,
                                 std::string_view publicNs)
    : clockTopic_(participant, tr::topicName(publicNs, tr::topic::kClock)),
      clock_(participant, clockTopic_, tr::sensorQos()),
      imuTopic_(participant, tr::topicName(publicNs, tr::topic::kImu)),
      imu_(participant, imuTopic_, tr::sensorQos()),
      truthTopic_(participant, tr::topicName(worldNs, tr::topic::kTruth)),
      truth_(participant, truthTopic_, tr::stateQos()) {}

void WorldPublishers::clock(double time) const {
  tr::ClockMsg c{};
  c.clock = tr::toTimeMsg(time);
  (void)clock_.tryWrite(c);
}

void WorldPublishers::truth(const sim::Truth& t, std::uint64_t frame) const {
  tr::Owned<tr::SimTruthMsg> m;
  tr::toMessage(toSimTruth(t, frame), m);
  (void)truth_.tryWrite(*m);
  tr::ImuMsg i{};
  i.header.stamp = tr::toTimeMsg(t.time);
  i.header.frame_id = const_cast<char*>("base_link");
  tr::quaternionFromRollPitchYaw(t.chassis.roll, t.chassis.pitch, t.chassis.yaw, i.orientation.x,
                                 i.orientation.y, i.orientation.z, i.orientation.w);
  // Body rates (x forward, y left, z up): roll about x, pitch nose-up is about -y.
  i.angular_velocity.x = t.rollRate;
  i.angular_velocity.y = -t.pitchRate;
  i.angular_velocity.z = t.yawRate;
  i.linear_acceleration_covariance[0] = -1.0;  // not measured (ROS convention)
  (void)imu_.tryWrite(i);
}

}  // namespace vsr::simrover
