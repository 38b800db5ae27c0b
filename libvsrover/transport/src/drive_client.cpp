// SPDX-License-Identifier: GPL-2.0-or-later
#include <chrono>
#include <thread>

#include "check.h"

#include "vsrover/transport/drive.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {

void DdsDriveBaseOptions::validate() const {
  validateNamespace(ns);
  detail::checkRange("drive client", "command_deadline", commandDeadline, 0.01, 10.0, " s");
}

DdsDriveBase::DdsDriveBase(const Participant& participant, const DdsDriveBaseOptions& options)
    : cmdTopic_(participant, (options.validate(), topicName(options.ns, topic::kCmdVel))),
      stateTopic_(participant, topicName(options.ns, topic::kDriveState)),
      writer_(participant, cmdTopic_, commandWriterQos(options.commandDeadline)),
      reader_(participant, stateTopic_, stateQos()) {}

void DdsDriveBase::command(double v, double w) {
  TwistMsg t{};
  t.linear.x = v;
  t.angular.z = w;
  writer_.write(t);
}

void DdsDriveBase::stop() {
  command(0.0, 0.0);
}

void DdsDriveBase::poll() const {
  reader_.take([&](const DriveStateMsg& m, const SampleMeta&) { latest_ = toDriveReport(m); });
}

robot::BaseState DdsDriveBase::state() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  poll();
  if (!latest_) {
    robot::BaseState s;
    s.stopReason = "no state from the drive on " + stateTopic_.name() + " yet";
    return s;
  }
  return latest_->base;
}

std::optional<DriveReport> DdsDriveBase::report() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  poll();
  return latest_;
}

bool DdsDriveBase::waitForServer(double timeoutSeconds) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  if (!writer_.waitForReaders(1, timeoutSeconds)) return false;
  while (true) {
    if (report()) return true;
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool DdsDriveBase::connected() const {
  return writer_.waitForReaders(1, 0.0);
}

}  // namespace vsr::transport
