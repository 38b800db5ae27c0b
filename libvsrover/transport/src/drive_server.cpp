// SPDX-License-Identifier: GPL-2.0-or-later
#include <algorithm>
#include <cmath>
#include <sstream>

#include "check.h"
#include "command_gate.h"
#include "elapsed.h"

#include "vsrover/transport/drive.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {

using detail::checkRange;
using detail::since;

void DriveServerOptions::validate() const {
  checkRange("drive", "max_speed", maxSpeed, 0.0, 10.0, " m/s");
  checkRange("drive", "max_turn_rate", maxTurnRate, 0.0, 10.0, " rad/s");
  checkRange("drive", "command_timeout", commandTimeout, 0.02, 10.0, " s");
  checkRange("drive", "max_command_age", maxCommandAge, 0.0, 10.0, " s");
  checkRange("drive", "state_period", statePeriod, 0.005, 1.0, " s");
  checkRange("drive", "backend_period", backendPeriod, 0.005, 1.0, " s");
}

std::string checkTwist(const TwistMsg& t, const DriveServerOptions& o) {
  const double values[6] = {t.linear.x,  t.linear.y,  t.linear.z,
                            t.angular.x, t.angular.y, t.angular.z};
  const char* names[6] = {"linear.x",  "linear.y",  "linear.z",
                          "angular.x", "angular.y", "angular.z"};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(values[i]))
      return std::string(names[i]) + " = " + formatNumber(values[i]) + " is not finite";
  }
  for (int i : {1, 2, 3, 4}) {
    if (values[i] != 0.0) {
      return std::string(names[i]) + " = " + formatNumber(values[i]) +
             ": a skid-steer base takes only linear.x and angular.z";
    }
  }
  if (std::abs(t.linear.x) > o.maxSpeed) {
    return "linear.x = " + formatNumber(t.linear.x) + " m/s exceeds max_speed " +
           formatNumber(o.maxSpeed) + " m/s";
  }
  if (std::abs(t.angular.z) > o.maxTurnRate) {
    return "angular.z = " + formatNumber(t.angular.z) + " rad/s exceeds max_turn_rate " +
           formatNumber(o.maxTurnRate) + " rad/s";
  }
  return {};
}

DriveReport toDriveReport(const DriveStateMsg& m) {
  DriveReport r;
  r.base.time = toSeconds(m.header.stamp);
  r.base.v = m.v;
  r.base.w = m.w;
  r.base.stopped = m.stopped;
  r.base.stopReason = toString(m.stop_reason);
  r.base.odometer = m.odometer;
  r.commandedV = m.commanded_v;
  r.commandedW = m.commanded_w;
  r.commandLatency = m.command_latency;
  r.accepted = m.commands_accepted;
  r.rejected = m.commands_rejected;
  r.dropped = m.commands_dropped;
  r.lastRejection = toString(m.last_rejection);
  r.maxSpeed = m.max_speed;
  r.maxTurnRate = m.max_turn_rate;
  r.commandTimeout = m.command_timeout;
  return r;
}

DriveServer::DriveServer(const Participant& participant, robot::DriveBase& backend,
                         const DriveServerOptions& options, std::string_view ns,
                         EventHandler events)
    : backend_(backend),
      options_((options.validate(), options)),
      cmdTopic_(participant, topicName(ns, topic::kCmdVel)),
      stateTopic_(participant, topicName(ns, topic::kDriveState)),
      reader_(participant, cmdTopic_,
              commandReaderQos(options.commandTimeout, options.requireDeadline)),
      writer_(participant, stateTopic_, stateQos()),
      gate_(std::make_unique<detail::CommandGate>(
          reader_, std::move(events),
          "commanders must be reliable" +
              (options_.requireDeadline
                   ? " and offer a deadline of at most " + formatNumber(options_.commandTimeout) +
                         " s (or run the drive with require_deadline: false)"
                   : std::string()),
          detail::FutureWording::kStampedAhead)) {
  const auto now = Clock::now();
  lastCommand_ = lastBackend_ = lastState_ = now;
  stopTime_ = dds_time();
  backend_.stop();
  publishState();
}

DriveServer::~DriveServer() = default;

void DriveServer::attach(WaitSet& waitset) const {
  gate_->attach(waitset);
}

double DriveServer::process() {
  bool changed = false;
  reader_.take([&](const TwistMsg& t, const SampleMeta& meta) {
    handleCommand(t, meta);
    changed = true;
  });
  handleStatuses();
  const auto now = Clock::now();
  if (moving_ && since(lastCommand_, now) > options_.commandTimeout) {
    stopBase("watchdog: no valid command for " + formatNumber(since(lastCommand_, now)) +
             " s (command_timeout " + formatNumber(options_.commandTimeout) + " s)");
  }
  if (since(lastBackend_, now) >= options_.backendPeriod) {
    if (moving_) {
      backend_.command(v_, w_);
    } else {
      backend_.stop();
    }
    lastBackend_ = now;
  }
  if (changed || since(lastState_, now) >= options_.statePeriod) publishState();
  const auto after = Clock::now();
  double next = std::min(options_.statePeriod - since(lastState_, after),
                         options_.backendPeriod - since(lastBackend_, after));
  if (moving_) next = std::min(next, options_.commandTimeout - since(lastCommand_, after) + 1e-4);
  return std::max(next, 0.0005);
}

void DriveServer::handleStatuses() {
  gate_->watchWriters([&](detail::WriterLoss loss, int count) {
    if (!moving_) return;
    switch (loss) {
      case detail::WriterLoss::kGone:
        stopBase("commander gone: the writer of the command in force on " + cmdTopic_.name() +
                 " disappeared (" + std::to_string(count) + " writers left)");
        break;
      case detail::WriterLoss::kNotAlive:
        stopBase("commander lost liveliness on " + cmdTopic_.name() + " (" + std::to_string(count) +
                 " writers alive)");
        break;
      case detail::WriterLoss::kDeadlineMissed:
        stopBase("deadline missed: no command on " + cmdTopic_.name() + " within " +
                 formatNumber(options_.commandTimeout) + " s");
        break;
    }
  });
}

void DriveServer::handleCommand(const TwistMsg& t, const SampleMeta& meta) {
  const bool fresh = gate_->admit(meta, options_.maxCommandAge, stopTime_, [&](double before) {
    return "written " + formatNumber(before) + " s before the stop (" + stopReason_ + ")";
  });
  if (!fresh) return;
  const std::string why = checkTwist(t, options_);
  if (!why.empty()) {
    gate_->reject(why);
    if (options_.stopOnRejected) stopBase("rejected command: " + why);
    return;
  }
  gate_->accept(meta);
  v_ = t.linear.x;
  w_ = t.angular.z;
  lastCommand_ = lastBackend_ = Clock::now();
  if (v_ == 0.0 && w_ == 0.0) {
    moving_ = false;
    stopReason_ = "zero command";
    backend_.stop();
  } else {
    if (!moving_) {
      gate_->event(EventLevel::kInfo, "drive moving on fresh commands from " + cmdTopic_.name());
    }
    moving_ = true;
    stopReason_.clear();
    backend_.command(v_, w_);
  }
  commandLatency_ = toSeconds(dds_time() - meta.sourceTimestamp);
}

void DriveServer::stopBase(const std::string& reason) {
  if (moving_) gate_->event(EventLevel::kWarning, "drive stopped: " + reason);
  moving_ = false;
  v_ = w_ = 0.0;
  stopReason_ = reason;
  stopTime_ = dds_time();
  backend_.stop();
  lastBackend_ = Clock::now();
  publishState();
}

void DriveServer::stop(const std::string& reason) {
  stopBase(reason);
}

void DriveServer::setOptions(const DriveServerOptions& o) {
  o.validate();
  if (o.commandTimeout != options_.commandTimeout ||
      o.requireDeadline != options_.requireDeadline || o.backendPeriod != options_.backendPeriod) {
    throw InvalidArgument(
        "drive options command_timeout, require_deadline and backend_period cannot change while "
        "the drive runs");
  }
  options_ = o;
  if (moving_ && (std::abs(v_) > o.maxSpeed || std::abs(w_) > o.maxTurnRate)) {
    stopBase("limits lowered below the command in force");
  }
}

DriveReport DriveServer::report() const {
  DriveReport r;
  r.base = backend_.state();
  r.base.stopped = !moving_;
  r.base.stopReason = moving_ ? std::string() : stopReason_;
  r.commandedV = v_;
  r.commandedW = w_;
  r.commandLatency = commandLatency_;
  gate_->countInto(r);
  r.maxSpeed = options_.maxSpeed;
  r.maxTurnRate = options_.maxTurnRate;
  r.commandTimeout = options_.commandTimeout;
  return r;
}

void DriveServer::publishState() {
  const DriveReport r = report();
  Owned<DriveStateMsg> m;
  m->header.stamp = toTimeMsg(r.base.time);
  setString(m->header.frame_id, "base_link");
  m->v = r.base.v;
  m->w = r.base.w;
  m->commanded_v = r.commandedV;
  m->commanded_w = r.commandedW;
  m->stopped = r.base.stopped;
  setString(m->stop_reason, r.base.stopReason);
  m->odometer = r.base.odometer;
  m->command_latency = r.commandLatency;
  m->commands_accepted = r.accepted;
  m->commands_rejected = r.rejected;
  m->commands_dropped = r.dropped;
  setString(m->last_rejection, r.lastRejection);
  m->max_speed = r.maxSpeed;
  m->max_turn_rate = r.maxTurnRate;
  m->command_timeout = r.commandTimeout;
  writer_.write(*m);
  lastState_ = Clock::now();
}

}  // namespace vsr::transport
