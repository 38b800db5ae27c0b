// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/simrover/lockstep.h"

#include <algorithm>
#include <sstream>

#include "vsrover/core/error.h"
#include "vsrover/transport/topics.h"

namespace vsr::simrover {
namespace {

namespace tr = vsr::transport;

void inRange(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << "lockstep option " << field << " = " << value << " s is outside " << lo << " .. " << hi
      << " s";
    throw InvalidArgument(s.str());
  }
}

// Tolerance on stamps: they travel as integer nanoseconds.
constexpr double kStampTolerance = 1e-6;

}  // namespace

void LockstepOptions::validate() const {
  inRange("timeout", timeout, 0.01, 10.0);
  inRange("command_wait", commandWait, 0.0, 1.0);
  inRange("grace", grace, 0.0, 0.1);
  inRange("state_wait", stateWait, 0.0, 1.0);
}

Lockstep::Lockstep(const tr::Participant& participant, std::string_view controllerNs,
                   const LockstepOptions& options)
    : options_((options.validate(), options)),
      statusTopic_(participant, tr::topicName(controllerNs, tr::topic::kServoStatus)),
      driveTopic_(participant, tr::topicName(controllerNs, tr::topic::kDriveState)),
      headTopic_(participant, tr::topicName(controllerNs, tr::topic::kHeadJointStates)),
      status_(participant, statusTopic_, tr::stateQos()),
      drive_(participant, driveTopic_, tr::stateQos()),
      head_(participant, headTopic_, tr::stateQos()) {}

void Lockstep::attach(tr::WaitSet& waitset) const {
  waitset.attach(status_.dataCondition());
  waitset.attach(drive_.dataCondition());
  waitset.attach(head_.dataCondition());
}

bool Lockstep::answered(double time) {
  status_.take([&](const tr::ServoStatusMsg& m, const tr::SampleMeta&) {
    const double t = tr::toSeconds(m.header.stamp);
    if (t >= latestStatus_) {
      latestStatus_ = t;
      answerV_ = m.v_command;
      answerW_ = m.w_command;
    }
  });
  return latestStatus_ + kStampTolerance >= time;
}

bool Lockstep::statesAt(double time) {
  drive_.take([&](const tr::DriveStateMsg& m, const tr::SampleMeta&) {
    latestDrive_ = std::max(latestDrive_, tr::toSeconds(m.header.stamp));
  });
  head_.take([&](const tr::JointStateMsg& m, const tr::SampleMeta&) {
    latestHead_ = std::max(latestHead_, tr::toSeconds(m.header.stamp));
  });
  const bool driveOk = latestDrive_ + kStampTolerance >= time || drive_.matched().current == 0;
  const bool headOk = latestHead_ + kStampTolerance >= time || head_.matched().current == 0;
  return driveOk && headOk;
}

LockstepStep Lockstep::poll(double time, const tr::DriveServer& drive) {
  // Take every waiting sample each pass (a waiting sample keeps the WaitSet triggered).
  const bool statesNow = statesAt(time);
  const bool answerNow = answered(time);
  LockstepStep next;
  switch (phase_) {
    case Phase::kStates:
      if (statesNow || inPhase() >= options_.stateWait) {
        next.action = LockstepAction::kPublishFrame;
      } else {
        next.wait = options_.stateWait - inPhase();
      }
      break;
    case Phase::kAnswer:
      if (answerNow) {
        ++answers_;
        enter(Phase::kCommand);
      } else if (inPhase() >= options_.timeout) {
        ++timeouts_;  // nobody answered: advance at once
        next.action = LockstepAction::kAdvance;
      } else {
        next.wait = options_.timeout - inPhase();
      }
      break;
    case Phase::kCommand: {
      const tr::DriveReport r = drive.report();
      if ((r.commandedV == answerV_ && r.commandedW == answerW_) ||
          inPhase() >= options_.commandWait) {
        enter(Phase::kGrace);
      } else {
        next.wait = std::min(0.001, options_.commandWait - inPhase());
      }
      break;
    }
    case Phase::kGrace:
      if (inPhase() >= options_.grace) {
        next.action = LockstepAction::kAdvance;
      } else {
        next.wait = options_.grace - inPhase();
      }
      break;
  }
  return next;
}

void Lockstep::framePublished() {
  enter(Phase::kAnswer);
}

void Lockstep::advanced() {
  enter(Phase::kStates);
}

void Lockstep::enter(Phase phase) {
  phase_ = phase;
  phaseStart_ = Clock::now();
}

double Lockstep::inPhase() const {
  return std::chrono::duration<double>(Clock::now() - phaseStart_).count();
}

}  // namespace vsr::simrover
