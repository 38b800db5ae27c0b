// SPDX-License-Identifier: GPL-2.0-or-later
#include <chrono>
#include <thread>

#include "check.h"

#include "vsrover/transport/head.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {

void DdsPanTiltOptions::validate() const {
  validateNamespace(ns);
  detail::checkRange("pantilt client", "command_deadline", commandDeadline, 0.01, 10.0, " s");
}

DdsPanTilt::DdsPanTilt(const Participant& participant, const DdsPanTiltOptions& options)
    : cmdTopic_(participant, (options.validate(), topicName(options.ns, topic::kHeadCommand))),
      stateTopic_(participant, topicName(options.ns, topic::kHeadJointStates)),
      statusTopic_(participant, topicName(options.ns, topic::kHeadStatus)),
      writer_(participant, cmdTopic_, commandWriterQos(options.commandDeadline)),
      stateReader_(participant, stateTopic_, stateQos()),
      statusReader_(participant, statusTopic_, latchedQos()) {}

void DdsPanTilt::send(HeadMode mode, double pan, double tilt) const {
  Owned<JointStateMsg> m;
  m->header.stamp = toTimeMsg(realtimeNow());
  setSequence(m->name, {std::string(kPanJoint), std::string(kTiltJoint)});
  const double values[2] = {pan, tilt};
  setSequence(mode == HeadMode::kRate ? m->velocity : m->position, values);
  writer_.write(*m);
}

void DdsPanTilt::poll() const {
  stateReader_.take([&](const JointStateMsg& m, const SampleMeta&) {
    if (auto s = toHeadState(m)) state_ = *s;
  });
  statusReader_.take(
      [&](const HeadStatusMsg& m, const SampleMeta&) { status_ = toHeadStatusReport(m); });
  // A head server that (re)appeared never saw a position command written before it matched.
  const int matched = writer_.matched().current;
  if (matched > matched_ && lastAngles_)
    send(HeadMode::kPosition, lastAngles_->first, lastAngles_->second);
  matched_ = matched;
}

robot::HeadLimits DdsPanTilt::limits() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  poll();
  if (!status_) {
    throw DdsError("no head status on " + statusTopic_.name() +
                   " yet (is vsr-pantilt running? wait with waitForServer())");
  }
  return status_->limits;
}

void DdsPanTilt::commandAngles(double pan, double tilt) {
  const std::lock_guard<std::mutex> lock(mutex_);
  lastAngles_ = std::make_pair(pan, tilt);
  send(HeadMode::kPosition, pan, tilt);
}

void DdsPanTilt::commandRates(double panRate, double tiltRate) {
  const std::lock_guard<std::mutex> lock(mutex_);
  lastAngles_.reset();
  send(HeadMode::kRate, panRate, tiltRate);
}

robot::HeadState DdsPanTilt::state() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  poll();
  return state_.value_or(robot::HeadState{});
}

std::optional<HeadStatusReport> DdsPanTilt::status() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  poll();
  return status_;
}

bool DdsPanTilt::waitForServer(double timeoutSeconds) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  if (!writer_.waitForReaders(1, timeoutSeconds)) return false;
  while (true) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      poll();
      if (state_ && status_) return true;
    }
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool DdsPanTilt::connected() const {
  return writer_.waitForReaders(1, 0.0);
}

}  // namespace vsr::transport
