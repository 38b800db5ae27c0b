// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/command_limiter.h"

#include <algorithm>
#include <cmath>

#include "option_checks.h"

namespace vsr::control {
namespace {

// Clips x to [-bound, bound]; sets flag when it had to.
double bound(double x, double b, bool& flag) {
  if (x > b) {
    flag = true;
    return b;
  }
  if (x < -b) {
    flag = true;
    return -b;
  }
  return x;
}

// Moves from previous toward x by at most step; sets flag when it had to.
double slew(double x, double previous, double step, bool& flag) {
  if (x > previous + step) {
    flag = true;
    return previous + step;
  }
  if (x < previous - step) {
    flag = true;
    return previous - step;
  }
  return x;
}

}  // namespace

void CommandLimits::validate() const {
  const std::string c = "limits";
  detail::inRange(c, "max_speed", maxSpeed, 1e-4, 10.0);
  detail::inRange(c, "max_turn_rate", maxTurnRate, 1e-4, 10.0);
  detail::inRange(c, "max_accel", maxAccel, 1e-4, 100.0);
  detail::inRange(c, "max_turn_accel", maxTurnAccel, 1e-4, 100.0);
  detail::inRange(c, "max_head_rate", maxHeadRate, 1e-4, 20.0);
  detail::inRange(c, "max_head_accel", maxHeadAccel, 1e-4, 1000.0);
}

std::string LimitReport::describe() const {
  std::string s;
  const auto add = [&](bool f, const char* name) {
    if (!f) return;
    if (!s.empty()) s += ",";
    s += name;
  };
  add(speed, "speed");
  add(turn, "turn");
  add(accel, "accel");
  add(head, "head");
  return s;
}

CommandLimiter::CommandLimiter(const CommandLimits& limits) : limits_(limits) {
  limits_.validate();
}

Commands CommandLimiter::apply(const Commands& wanted, double time, LimitReport& report) {
  report = LimitReport{};
  Commands c;
  c.v = bound(wanted.v, limits_.maxSpeed, report.speed);
  c.w = bound(wanted.w, limits_.maxTurnRate, report.turn);
  c.panRate = bound(wanted.panRate, limits_.maxHeadRate, report.head);
  c.tiltRate = bound(wanted.tiltRate, limits_.maxHeadRate, report.head);
  if (!first_) {
    const double dt = std::max(0.0, time - lastTime_);
    c.v = slew(c.v, last_.v, limits_.maxAccel * dt, report.accel);
    c.w = slew(c.w, last_.w, limits_.maxTurnAccel * dt, report.accel);
    c.panRate = slew(c.panRate, last_.panRate, limits_.maxHeadAccel * dt, report.head);
    c.tiltRate = slew(c.tiltRate, last_.tiltRate, limits_.maxHeadAccel * dt, report.head);
  }
  first_ = false;
  last_ = c;
  lastTime_ = time;
  return c;
}

void CommandLimiter::baseStopped() {
  last_.v = 0.0;
  last_.w = 0.0;
}

}  // namespace vsr::control
