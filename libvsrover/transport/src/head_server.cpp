// SPDX-License-Identifier: GPL-2.0-or-later
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "check.h"
#include "command_gate.h"
#include "elapsed.h"

#include "vsrover/transport/head.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {

using detail::checkRange;
using detail::since;

namespace {

void checkOptionalAngle(const char* field, const std::optional<double>& v, double bound) {
  if (v) checkRange("pantilt", field, *v, -bound, bound, " rad");
}

}  // namespace

void PanTiltServerOptions::validate() const {
  checkRange("pantilt", "rate_timeout", rateTimeout, 0.02, 10.0, " s");
  checkRange("pantilt", "max_command_age", maxCommandAge, 0.0, 10.0, " s");
  checkRange("pantilt", "state_period", statePeriod, 0.005, 1.0, " s");
  checkRange("pantilt", "status_period", statusPeriod, 0.01, 10.0, " s");
  checkRange("pantilt", "backend_period", backendPeriod, 0.005, 1.0, " s");
  checkOptionalAngle("pan_min", panMin, 2.0 * std::numbers::pi);
  checkOptionalAngle("pan_max", panMax, 2.0 * std::numbers::pi);
  checkOptionalAngle("tilt_min", tiltMin, std::numbers::pi);
  checkOptionalAngle("tilt_max", tiltMax, std::numbers::pi);
  if (maxRate) checkRange("pantilt", "max_rate", *maxRate, 1e-6, 100.0, " rad/s");
}

robot::HeadLimits PanTiltServerOptions::effectiveLimits(const robot::HeadLimits& b) const {
  robot::HeadLimits l = b;
  auto narrow = [](const char* field, const std::optional<double>& v, double lo, double hi,
                   double& out) {
    if (!v) return;
    if (*v < lo - 1e-12 || *v > hi + 1e-12) {
      throw InvalidArgument(std::string("pantilt option ") + field + " = " + formatNumber(*v) +
                            " rad lies outside the head's own range " + formatNumber(lo) + " .. " +
                            formatNumber(hi) + " rad");
    }
    out = *v;
  };
  narrow("pan_min", panMin, b.panMin, b.panMax, l.panMin);
  narrow("pan_max", panMax, b.panMin, b.panMax, l.panMax);
  narrow("tilt_min", tiltMin, b.tiltMin, b.tiltMax, l.tiltMin);
  narrow("tilt_max", tiltMax, b.tiltMin, b.tiltMax, l.tiltMax);
  if (maxRate) {
    if (*maxRate > b.maxRate + 1e-12) {
      throw InvalidArgument("pantilt option max_rate = " + formatNumber(*maxRate) +
                            " rad/s exceeds the head's own " + formatNumber(b.maxRate) + " rad/s");
    }
    l.maxRate = *maxRate;
  }
  if (l.panMin > l.panMax || l.tiltMin > l.tiltMax) {
    throw InvalidArgument("pantilt limits are empty: pan " + formatNumber(l.panMin) + " .. " +
                          formatNumber(l.panMax) + ", tilt " + formatNumber(l.tiltMin) + " .. " +
                          formatNumber(l.tiltMax));
  }
  return l;
}

std::optional<HeadCommand> parseHeadCommand(const JointStateMsg& m, const robot::HeadLimits& limits,
                                            std::string& why) {
  const uint32_t n = m.name._length;
  if (n == 0 || m.name._buffer == nullptr) {
    why = "name is empty (expected \"pan\" and/or \"tilt\")";
    return std::nullopt;
  }
  if (m.effort._length != 0) {
    why = "effort is not supported (give position or velocity)";
    return std::nullopt;
  }
  const uint32_t np = m.position._length;
  const uint32_t nv = m.velocity._length;
  if (np != 0 && nv != 0) {
    why = "give position or velocity, not both";
    return std::nullopt;
  }
  if (np == 0 && nv == 0) {
    why = "neither position nor velocity is given";
    return std::nullopt;
  }
  const bool rate = nv != 0;
  const uint32_t count = rate ? nv : np;
  const double* values = rate ? m.velocity._buffer : m.position._buffer;
  if (count != n || values == nullptr) {
    why = std::string(rate ? "velocity" : "position") + " has " + std::to_string(count) +
          " values for " + std::to_string(n) + " names";
    return std::nullopt;
  }
  HeadCommand c;
  c.mode = rate ? HeadMode::kRate : HeadMode::kPosition;
  for (uint32_t i = 0; i < n; ++i) {
    const std::string name = toString(m.name._buffer[i]);
    const double v = values[i];
    const bool pan = name == kPanJoint;
    if (!pan && name != kTiltJoint) {
      why = "unknown joint '" + name + "' (expected \"pan\" or \"tilt\")";
      return std::nullopt;
    }
    std::optional<double>& slot = pan ? c.pan : c.tilt;
    if (slot) {
      why = "joint '" + name + "' is named twice";
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      why = name + (rate ? " rate" : " angle") + " = " + formatNumber(v) + " is not finite";
      return std::nullopt;
    }
    if (rate) {
      if (std::abs(v) > limits.maxRate) {
        why = name + " rate = " + formatNumber(v) + " rad/s exceeds max_rate " +
              formatNumber(limits.maxRate) + " rad/s";
        return std::nullopt;
      }
    } else {
      const double lo = pan ? limits.panMin : limits.tiltMin;
      const double hi = pan ? limits.panMax : limits.tiltMax;
      if (v < lo || v > hi) {
        why = name + " angle = " + formatNumber(v) + " rad is outside " + formatNumber(lo) +
              " .. " + formatNumber(hi) + " rad";
        return std::nullopt;
      }
    }
    slot = v;
  }
  return c;
}

HeadStatusReport toHeadStatusReport(const HeadStatusMsg& m) {
  HeadStatusReport r;
  r.time = toSeconds(m.header.stamp);
  r.mode = m.mode <= 2 ? static_cast<HeadMode>(m.mode) : HeadMode::kHold;
  r.targetPan = m.target_pan;
  r.targetTilt = m.target_tilt;
  r.panRate = m.pan_rate_command;
  r.tiltRate = m.tilt_rate_command;
  r.limits = robot::HeadLimits{m.pan_min, m.pan_max, m.tilt_min, m.tilt_max, m.max_rate};
  r.rateTimeout = m.rate_timeout;
  r.accepted = m.commands_accepted;
  r.rejected = m.commands_rejected;
  r.dropped = m.commands_dropped;
  r.lastRejection = toString(m.last_rejection);
  return r;
}

std::optional<robot::HeadState> toHeadState(const JointStateMsg& m) {
  std::optional<uint32_t> ip;
  std::optional<uint32_t> it;
  for (uint32_t i = 0; i < m.name._length && m.name._buffer != nullptr; ++i) {
    const std::string name = toString(m.name._buffer[i]);
    if (name == kPanJoint) ip = i;
    if (name == kTiltJoint) it = i;
  }
  if (!ip || !it || m.position._length <= std::max(*ip, *it)) return std::nullopt;
  robot::HeadState s;
  s.time = toSeconds(m.header.stamp);
  s.pan = m.position._buffer[*ip];
  s.tilt = m.position._buffer[*it];
  if (m.velocity._length > std::max(*ip, *it)) {
    s.panRate = m.velocity._buffer[*ip];
    s.tiltRate = m.velocity._buffer[*it];
  }
  return s;
}

PanTiltServer::PanTiltServer(const Participant& participant, robot::PanTilt& backend,
                             const PanTiltServerOptions& options, std::string_view ns,
                             EventHandler events)
    : backend_(backend),
      options_((options.validate(), options)),
      limits_(options.effectiveLimits(backend.limits())),
      cmdTopic_(participant, topicName(ns, topic::kHeadCommand)),
      stateTopic_(participant, topicName(ns, topic::kHeadJointStates)),
      statusTopic_(participant, topicName(ns, topic::kHeadStatus)),
      reader_(participant, cmdTopic_, commandReaderQos(options.rateTimeout, false)),
      stateWriter_(participant, stateTopic_, stateQos()),
      statusWriter_(participant, statusTopic_, latchedQos()),
      gate_(std::make_unique<detail::CommandGate>(reader_, std::move(events),
                                                  "head commands must be reliable",
                                                  detail::FutureWording::kAge)) {
  const auto now = Clock::now();
  lastRate_ = lastBackend_ = lastState_ = lastStatus_ = now;
  // No hold yet: the command reader is volatile, so every sample it delivers was written after it
  // matched the writer. Stamping the start here instead dropped a client's re-sent position
  // command as "written before the head last stopped" whenever the writer matched while this
  // constructor was still creating its writers (a restarted head under load). The age check
  // still refuses old commands.
  holdTime_ = 0;
  const robot::HeadState s = backend_.state();
  targetPan_ = s.pan;
  targetTilt_ = s.tilt;
  backend_.commandRates(0.0, 0.0);
  publishState(s);
  publishStatus();
}

PanTiltServer::~PanTiltServer() = default;

void PanTiltServer::attach(WaitSet& waitset) const {
  gate_->attach(waitset);
}

void PanTiltServer::hold(const std::string& reason) {
  if (mode_ == HeadMode::kRate) {
    gate_->event(EventLevel::kWarning, "head holding position: " + reason);
  }
  if (mode_ != HeadMode::kPosition) {
    mode_ = HeadMode::kHold;
    const robot::HeadState s = backend_.state();
    targetPan_ = s.pan;
    targetTilt_ = s.tilt;
  }
  panRate_ = tiltRate_ = sentPanRate_ = sentTiltRate_ = 0.0;
  if (mode_ == HeadMode::kHold) backend_.commandRates(0.0, 0.0);
  holdTime_ = dds_time();
  lastBackend_ = Clock::now();
  statusDirty_ = true;
}

double PanTiltServer::process() {
  bool changed = false;
  reader_.take([&](const JointStateMsg& m, const SampleMeta& meta) {
    handleCommand(m, meta);
    changed = true;
  });
  handleStatuses();
  auto now = Clock::now();
  if (mode_ == HeadMode::kRate && since(lastRate_, now) > options_.rateTimeout) {
    hold("rate commands stopped: none for " + formatNumber(since(lastRate_, now)) +
         " s (rate_timeout " + formatNumber(options_.rateTimeout) + " s)");
  }
  const robot::HeadState s = backend_.state();
  double next = 1.0;
  if (mode_ == HeadMode::kRate) {
    enforceRateLimits(s);
    // Wake up in time to stop an axis at its limit.
    auto reach = [](double angle, double rate, double lo, double hi) {
      if (rate > 0.0) return (hi - angle) / rate;
      if (rate < 0.0) return (lo - angle) / rate;
      return 1.0;
    };
    next = std::min({next, reach(s.pan, sentPanRate_, limits_.panMin, limits_.panMax),
                     reach(s.tilt, sentTiltRate_, limits_.tiltMin, limits_.tiltMax),
                     options_.rateTimeout - since(lastRate_, now) + 1e-4,
                     options_.backendPeriod - since(lastBackend_, now)});
  }
  now = Clock::now();
  if (changed || since(lastState_, now) >= options_.statePeriod) publishState(s);
  if (statusDirty_ || since(lastStatus_, now) >= options_.statusPeriod) publishStatus();
  now = Clock::now();
  next = std::min({next, options_.statePeriod - since(lastState_, now),
                   options_.statusPeriod - since(lastStatus_, now)});
  return std::max(next, 0.0005);
}

void PanTiltServer::enforceRateLimits(const robot::HeadState& s) {
  double pan = panRate_;
  double tilt = tiltRate_;
  if ((pan > 0.0 && s.pan >= limits_.panMax) || (pan < 0.0 && s.pan <= limits_.panMin)) pan = 0.0;
  if ((tilt > 0.0 && s.tilt >= limits_.tiltMax) || (tilt < 0.0 && s.tilt <= limits_.tiltMin)) {
    tilt = 0.0;
  }
  const auto now = Clock::now();
  if (pan != sentPanRate_ || tilt != sentTiltRate_ ||
      since(lastBackend_, now) >= options_.backendPeriod) {
    if ((pan != sentPanRate_ && pan == 0.0) || (tilt != sentTiltRate_ && tilt == 0.0)) {
      statusDirty_ = true;
    }
    sentPanRate_ = pan;
    sentTiltRate_ = tilt;
    backend_.commandRates(pan, tilt);
    lastBackend_ = now;
  }
}

void PanTiltServer::handleStatuses() {
  gate_->watchWriters([&](detail::WriterLoss loss, int) {
    if (mode_ != HeadMode::kRate) return;
    if (loss == detail::WriterLoss::kGone) {
      hold("the writer of the rate command on " + cmdTopic_.name() + " disappeared");
    } else if (loss == detail::WriterLoss::kNotAlive) {
      hold("the writer of the rate command on " + cmdTopic_.name() + " lost liveliness");
    }
    // The head's reader requests no deadline: rate commands expire by rate_timeout instead.
  });
}

void PanTiltServer::handleCommand(const JointStateMsg& msg, const SampleMeta& meta) {
  statusDirty_ = true;  // a sample changes the counters or the mode, whatever happens to it
  const bool fresh = gate_->admit(meta, options_.maxCommandAge, holdTime_, [](double) {
    return std::string("written before the head last stopped");
  });
  if (!fresh) return;
  std::string why;
  const std::optional<HeadCommand> c = parseHeadCommand(msg, limits_, why);
  if (!c) {
    gate_->reject(why);
    if (mode_ == HeadMode::kRate) hold("rejected command: " + why);
    return;
  }
  gate_->accept(meta);
  if (c->mode == HeadMode::kPosition) {
    const robot::HeadState s = backend_.state();
    const bool wasPosition = mode_ == HeadMode::kPosition;
    targetPan_ = c->pan ? *c->pan : (wasPosition ? targetPan_ : s.pan);
    targetTilt_ = c->tilt ? *c->tilt : (wasPosition ? targetTilt_ : s.tilt);
    targetPan_ = std::clamp(targetPan_, limits_.panMin, limits_.panMax);
    targetTilt_ = std::clamp(targetTilt_, limits_.tiltMin, limits_.tiltMax);
    mode_ = HeadMode::kPosition;
    panRate_ = tiltRate_ = sentPanRate_ = sentTiltRate_ = 0.0;
    backend_.commandAngles(targetPan_, targetTilt_);
    lastBackend_ = Clock::now();
  } else if (c->pan.value_or(0.0) == 0.0 && c->tilt.value_or(0.0) == 0.0) {
    // Zero rates: stop and hold (no refresh needed).
    mode_ = HeadMode::kHold;
    const robot::HeadState s = backend_.state();
    targetPan_ = s.pan;
    targetTilt_ = s.tilt;
    panRate_ = tiltRate_ = sentPanRate_ = sentTiltRate_ = 0.0;
    backend_.commandRates(0.0, 0.0);
    lastBackend_ = Clock::now();
  } else {
    mode_ = HeadMode::kRate;
    panRate_ = c->pan.value_or(0.0);
    tiltRate_ = c->tilt.value_or(0.0);
    lastRate_ = Clock::now();
    sentPanRate_ = sentTiltRate_ = std::nan("");  // force a send
    enforceRateLimits(backend_.state());
  }
}

void PanTiltServer::setOptions(const PanTiltServerOptions& o) {
  o.validate();
  if (o.rateTimeout != options_.rateTimeout || o.backendPeriod != options_.backendPeriod) {
    throw InvalidArgument(
        "pantilt options rate_timeout and backend_period cannot change while "
        "the head runs");
  }
  limits_ = o.effectiveLimits(backend_.limits());
  options_ = o;
  statusDirty_ = true;
  if (mode_ == HeadMode::kPosition) {
    const double p = std::clamp(targetPan_, limits_.panMin, limits_.panMax);
    const double t = std::clamp(targetTilt_, limits_.tiltMin, limits_.tiltMax);
    if (p != targetPan_ || t != targetTilt_) {
      gate_->event(EventLevel::kWarning, "head target moved inside the new limits");
      targetPan_ = p;
      targetTilt_ = t;
      backend_.commandAngles(p, t);
    }
  }
  if (mode_ == HeadMode::kRate &&
      (std::abs(panRate_) > limits_.maxRate || std::abs(tiltRate_) > limits_.maxRate)) {
    hold("max_rate lowered below the rate in force");
  }
}

HeadStatusReport PanTiltServer::report() const {
  HeadStatusReport r;
  r.time = backend_.state().time;
  r.mode = mode_;
  r.targetPan = targetPan_;
  r.targetTilt = targetTilt_;
  r.panRate = mode_ == HeadMode::kRate ? panRate_ : 0.0;
  r.tiltRate = mode_ == HeadMode::kRate ? tiltRate_ : 0.0;
  r.limits = limits_;
  r.rateTimeout = options_.rateTimeout;
  gate_->countInto(r);
  return r;
}

void PanTiltServer::publishState(const robot::HeadState& s) {
  Owned<JointStateMsg> m;
  m->header.stamp = toTimeMsg(s.time);
  setString(m->header.frame_id, "mast");
  setSequence(m->name, {std::string(kPanJoint), std::string(kTiltJoint)});
  const double pos[2] = {s.pan, s.tilt};
  const double vel[2] = {s.panRate, s.tiltRate};
  setSequence(m->position, pos);
  setSequence(m->velocity, vel);
  stateWriter_.write(*m);
  lastState_ = Clock::now();
}

void PanTiltServer::publishStatus() {
  const HeadStatusReport r = report();
  Owned<HeadStatusMsg> m;
  m->header.stamp = toTimeMsg(r.time);
  setString(m->header.frame_id, "mast");
  m->mode = static_cast<uint8_t>(r.mode);
  m->target_pan = r.targetPan;
  m->target_tilt = r.targetTilt;
  m->pan_rate_command = r.panRate;
  m->tilt_rate_command = r.tiltRate;
  m->pan_min = r.limits.panMin;
  m->pan_max = r.limits.panMax;
  m->tilt_min = r.limits.tiltMin;
  m->tilt_max = r.limits.tiltMax;
  m->max_rate = r.limits.maxRate;
  m->rate_timeout = r.rateTimeout;
  m->commands_accepted = r.accepted;
  m->commands_rejected = r.rejected;
  m->commands_dropped = r.dropped;
  setString(m->last_rejection, r.lastRejection);
  statusWriter_.write(*m);
  lastStatus_ = Clock::now();
  statusDirty_ = false;
}

}  // namespace vsr::transport
