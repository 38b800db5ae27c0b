// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/servo_messages.h"

namespace vsr::transport {

using robot::Designation;
using robot::DesignationAction;
using robot::ServoStatus;

void toMessage(const Designation& d, Owned<DesignationMsg>& msg) {
  msg->header.stamp = toTimeMsg(d.time);
  setString(msg->header.frame_id, "camera_left");
  msg->id = d.id;
  msg->action = static_cast<uint8_t>(d.action);
  msg->u = d.u;
  msg->v = d.v;
  msg->stopping_distance = d.stoppingDistance;
}

void toMessage(const ServoStatus& s, Owned<ServoStatusMsg>& msg) {
  msg->header.stamp = toTimeMsg(s.time);
  setString(msg->header.frame_id, "");
  msg->designation_id = s.designationId;
  setString(msg->state, s.state);
  msg->tracking = s.tracking;
  msg->u = s.u;
  msg->v = s.v;
  msg->score = s.score;
  msg->range = s.range;
  msg->range_sigma = s.rangeSigma;
  msg->pan = s.pan;
  msg->tilt = s.tilt;
  msg->v_command = s.vCommand;
  msg->w_command = s.wCommand;
  msg->parameters_revision = s.parametersRevision;
  setString(msg->message, s.message);
}

void toMessage(const SimTruth& t, Owned<SimTruthMsg>& msg) {
  msg->header.stamp = toTimeMsg(t.time);
  setString(msg->header.frame_id, "world");
  msg->x = t.x;
  msg->y = t.y;
  msg->z = t.z;
  msg->yaw = t.yaw;
  msg->pitch = t.pitch;
  msg->roll = t.roll;
  msg->pan = t.pan;
  msg->tilt = t.tilt;
  msg->v = t.v;
  msg->w = t.w;
  msg->odometer = t.odometer;
  msg->range = t.range;
  msg->ground_distance = t.groundDistance;
  msg->target_in_image = t.targetInImage;
  msg->target_u = t.targetU;
  msg->target_v = t.targetV;
  msg->frame = t.frame;
}

Designation approachTarget(const SimTruth& truth, std::uint32_t id) {
  Designation d;
  d.id = id;
  d.action = DesignationAction::kApproach;
  d.time = truth.time;
  d.u = truth.targetU;
  d.v = truth.targetV;
  return d;
}

Designation fromMessage(const DesignationMsg& m) {
  Designation d;
  d.time = toSeconds(m.header.stamp);
  d.id = m.id;
  d.action = m.action <= 2 ? static_cast<DesignationAction>(m.action) : DesignationAction::kCancel;
  d.u = m.u;
  d.v = m.v;
  d.stoppingDistance = m.stopping_distance;
  return d;
}

ServoStatus fromMessage(const ServoStatusMsg& m) {
  ServoStatus s;
  s.time = toSeconds(m.header.stamp);
  s.designationId = m.designation_id;
  s.state = toString(m.state);
  s.tracking = m.tracking;
  s.u = m.u;
  s.v = m.v;
  s.score = m.score;
  s.range = m.range;
  s.rangeSigma = m.range_sigma;
  s.pan = m.pan;
  s.tilt = m.tilt;
  s.vCommand = m.v_command;
  s.wCommand = m.w_command;
  s.parametersRevision = m.parameters_revision;
  s.message = toString(m.message);
  return s;
}

SimTruth fromMessage(const SimTruthMsg& m) {
  SimTruth t;
  t.time = toSeconds(m.header.stamp);
  t.x = m.x;
  t.y = m.y;
  t.z = m.z;
  t.yaw = m.yaw;
  t.pitch = m.pitch;
  t.roll = m.roll;
  t.pan = m.pan;
  t.tilt = m.tilt;
  t.v = m.v;
  t.w = m.w;
  t.odometer = m.odometer;
  t.range = m.range;
  t.groundDistance = m.ground_distance;
  t.targetInImage = m.target_in_image;
  t.targetU = m.target_u;
  t.targetV = m.target_v;
  t.frame = m.frame;
  return t;
}

}  // namespace vsr::transport
