// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/rover.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"

namespace vsr::sim {
namespace {

constexpr double kMaxSubstep = 0.01;

void positive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw InvalidArgument(std::string(name) + " " + formatNumber(v) + " must be > 0");
  }
}

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& m) {
  vpHomogeneousMatrix out;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 4; ++c) out[r][c] = m.matrix()(r, c);
  }
  return out;
}

}  // namespace

void DriveOptions::validate() const {
  positive(maxSpeed, "drive max_speed");
  positive(maxTurnRate, "drive max_turn_rate");
  positive(maxWheelSpeed, "drive max_wheel_speed");
  positive(maxAccel, "drive max_accel");
  positive(maxTurnAccel, "drive max_turn_accel");
  positive(track, "drive track");
  positive(axleSpacing, "drive axle_spacing");
  positive(wheelRadius, "drive wheel_radius");
  if (!(latency >= 0.0 && latency <= 5.0)) {
    throw InvalidArgument("drive latency " + formatNumber(latency) + " s must be in [0, 5]");
  }
  if (!(turnSlip >= 0.0 && turnSlip <= 0.9)) {
    throw InvalidArgument("drive turn_slip " + formatNumber(turnSlip) + " must be in [0, 0.9]");
  }
}

void PanTiltOptions::validate() const {
  if (!std::isfinite(mastX) || !std::isfinite(mastY) || !std::isfinite(mastZ)) {
    throw InvalidArgument("mast position must be finite");
  }
  if (!(panMinDeg < panMaxDeg) || panMinDeg < -360.0 || panMaxDeg > 360.0) {
    throw InvalidArgument("pan range [" + formatNumber(panMinDeg) + ", " + formatNumber(panMaxDeg) +
                          "] deg must satisfy -360 <= min < max <= 360");
  }
  if (!(tiltMinDeg < tiltMaxDeg) || tiltMinDeg < -90.0 || tiltMaxDeg > 90.0) {
    throw InvalidArgument("tilt range [" + formatNumber(tiltMinDeg) + ", " +
                          formatNumber(tiltMaxDeg) + "] deg must satisfy -90 <= min < max <= 90");
  }
  positive(maxRateDegS, "pan-tilt max_rate_deg_s");
  if (!(resolutionArcmin >= 0.0 && resolutionArcmin <= 600.0)) {
    throw InvalidArgument("pan-tilt resolution_arcmin " + formatNumber(resolutionArcmin) +
                          " must be in [0, 600]");
  }
  if (!(latency >= 0.0 && latency <= 5.0)) {
    throw InvalidArgument("pan-tilt latency " + formatNumber(latency) + " s must be in [0, 5]");
  }
}

vpHomogeneousMatrix ChassisState::wMb() const {
  const Eigen::Isometry3d m = Eigen::Translation3d(x, y, z) *
                              Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return toVisp(m);
}

ChassisState settleChassis(const Terrain& terrain, const DriveOptions& o, double x, double y,
                           double yaw) {
  ChassisState c;
  c.x = x;
  c.y = y;
  c.yaw = yaw;
  const double cy = std::cos(yaw);
  const double sy = std::sin(yaw);
  const double r = o.wheelRadius;
  const double bx[3] = {o.axleSpacing, 0.0, -o.axleSpacing};
  const double by[2] = {o.track / 2, -o.track / 2};
  for (std::size_t axle = 0; axle < 3; ++axle) {
    for (std::size_t side = 0; side < 2; ++side) {
      const double wx = x + cy * bx[axle] - sy * by[side];
      const double wy = y + sy * bx[axle] + cy * by[side];
      // The wheel rests on the highest ground under its rim: sample along the heading.
      double bottom = -1e300;
      for (int k = -2; k <= 2; ++k) {
        const double d = k * r / 3.0;
        const double g = terrain.height(wx + d * cy, wy + d * sy);
        bottom = std::max(bottom, g + std::sqrt(r * r - d * d) - r);
      }
      c.wheelZ[axle * 2 + side] = bottom;
    }
  }
  double z[3];
  for (std::size_t axle = 0; axle < 3; ++axle) {
    const double zl = c.wheelZ[axle * 2];
    const double zr = c.wheelZ[axle * 2 + 1];
    z[axle] = (zl + zr) / 2;
    c.axleRoll[axle] = std::atan2(zl - zr, o.track);
  }
  c.frontPitch = std::atan2(z[0] - z[1], o.axleSpacing);
  c.rearPitch = std::atan2(z[1] - z[2], o.axleSpacing);
  c.pitch = (c.frontPitch + c.rearPitch) / 2;
  c.roll = (c.axleRoll[0] + 2 * c.axleRoll[1] + c.axleRoll[2]) / 4;
  c.z = z[1] + r;
  return c;
}

SkidSteerBase::SkidSteerBase(const DriveOptions& options, const Terrain& terrain, double x,
                             double y, double yaw)
    : options_(options), terrain_(&terrain) {
  options_.validate();
  place(x, y, yaw);
}

void SkidSteerBase::place(double x, double y, double yaw) {
  chassis_ = settleChassis(*terrain_, options_, x, y, yaw);
  status_ = DriveStatus{};
  pending_.clear();
}

void SkidSteerBase::command(double now, double v, double w) {
  if (!std::isfinite(v) || !std::isfinite(w)) {
    throw InvalidArgument("drive command (" + formatNumber(v) + ", " + formatNumber(w) +
                          ") must be finite");
  }
  pending_.emplace_back(now + options_.latency, std::make_pair(v, w));
}

void SkidSteerBase::step(double now, double dt) {
  double t = now;
  double left = dt;
  while (left > 1e-12) {
    const double h = std::min(kMaxSubstep, left);
    substep(t, h);
    t += h;
    left -= h;
  }
}

void SkidSteerBase::substep(double now, double h) {
  while (!pending_.empty() && pending_.front().first <= now + 1e-9) {
    status_.commandedV = pending_.front().second.first;
    status_.commandedW = pending_.front().second.second;
    pending_.pop_front();
  }
  const DriveOptions& o = options_;
  double v = status_.commandedV;
  double w = status_.commandedW;
  status_.speedLimited = std::abs(v) > o.maxSpeed;
  status_.turnLimited = std::abs(w) > o.maxTurnRate;
  v = std::clamp(v, -o.maxSpeed, o.maxSpeed);
  w = std::clamp(w, -o.maxTurnRate, o.maxTurnRate);
  const double wheel = std::abs(v) + std::abs(w) * o.track / 2;
  status_.wheelLimited = wheel > o.maxWheelSpeed;
  if (status_.wheelLimited) {
    const double k = o.maxWheelSpeed / wheel;
    v *= k;
    w *= k;
  }
  // Ramp the actual motion toward the command (w before slip).
  const double wPrev = o.turnSlip < 1.0 ? status_.w / (1.0 - o.turnSlip) : 0.0;
  const double dv = std::clamp(v - status_.v, -o.maxAccel * h, o.maxAccel * h);
  const double dw = std::clamp(w - wPrev, -o.maxTurnAccel * h, o.maxTurnAccel * h);
  status_.accelLimited = std::abs(v - status_.v) > o.maxAccel * h + 1e-12 ||
                         std::abs(w - wPrev) > o.maxTurnAccel * h + 1e-12;
  status_.v += dv;
  const double wAct = (wPrev + dw) * (1.0 - o.turnSlip);
  status_.w = wAct;
  const double yawMid = chassis_.yaw + 0.5 * wAct * h;
  const double ground = status_.v * std::cos(chassis_.pitch) * h;
  const double x = chassis_.x + ground * std::cos(yawMid);
  const double y = chassis_.y + ground * std::sin(yawMid);
  double yaw = chassis_.yaw + wAct * h;
  yaw = std::remainder(yaw, 2.0 * std::numbers::pi);
  odometer_ += std::abs(status_.v) * h;
  chassis_ = settleChassis(*terrain_, o, x, y, yaw);
}

PanTiltUnit::PanTiltUnit(const PanTiltOptions& options, double pan, double tilt)
    : options_(options) {
  options_.validate();
  place(pan, tilt);
}

double PanTiltUnit::quantise(double a) const {
  if (options_.resolutionArcmin <= 0.0) return a;
  const double step = options_.resolutionArcmin / 60.0 * kRadPerDeg;
  return std::round(a / step) * step;
}

void PanTiltUnit::place(double pan, double tilt) {
  pan_ = std::clamp(pan, options_.panMinDeg * kRadPerDeg, options_.panMaxDeg * kRadPerDeg);
  tilt_ = std::clamp(tilt, options_.tiltMinDeg * kRadPerDeg, options_.tiltMaxDeg * kRadPerDeg);
  pending_.clear();
  haveCommand_ = false;
  panRate_ = 0.0;
  tiltRate_ = 0.0;
  status_ = PanTiltStatus{};
}

void PanTiltUnit::command(double now, const PanTiltCommand& cmd) {
  if (!std::isfinite(cmd.pan) || !std::isfinite(cmd.tilt)) {
    throw InvalidArgument("pan-tilt command (" + formatNumber(cmd.pan) + ", " +
                          formatNumber(cmd.tilt) + ") must be finite");
  }
  pending_.emplace_back(now + options_.latency, cmd);
}

void PanTiltUnit::step(double now, double dt) {
  const double pan0 = pan_;
  const double tilt0 = tilt_;
  const double rate = options_.maxRateDegS * kRadPerDeg;
  const double panLo = options_.panMinDeg * kRadPerDeg;
  const double panHi = options_.panMaxDeg * kRadPerDeg;
  const double tiltLo = options_.tiltMinDeg * kRadPerDeg;
  const double tiltHi = options_.tiltMaxDeg * kRadPerDeg;
  status_ = PanTiltStatus{};
  double t = now;
  double left = dt;
  while (left > 1e-12) {
    const double h = std::min(kMaxSubstep, left);
    while (!pending_.empty() && pending_.front().first <= t + 1e-9) {
      active_ = pending_.front().second;
      haveCommand_ = true;
      pending_.pop_front();
    }
    if (haveCommand_) {
      const auto axis = [&](double& angle, double target, double lo, double hi, bool& atLimit) {
        if (active_.mode == PanTiltCommand::Mode::kPosition) {
          const double goal = std::clamp(target, lo, hi);
          atLimit = atLimit || goal != target;
          const double d = goal - angle;
          if (std::abs(d) > rate * h) {
            angle += std::copysign(rate * h, d);
            status_.rateLimited = true;
          } else {
            angle = goal;
          }
        } else {
          const double r = std::clamp(target, -rate, rate);
          status_.rateLimited = status_.rateLimited || r != target;
          const double next = angle + r * h;
          angle = std::clamp(next, lo, hi);
          atLimit = atLimit || angle != next;
        }
      };
      axis(pan_, active_.pan, panLo, panHi, status_.panAtLimit);
      axis(tilt_, active_.tilt, tiltLo, tiltHi, status_.tiltAtLimit);
    }
    t += h;
    left -= h;
  }
  panRate_ = dt > 0.0 ? (pan_ - pan0) / dt : 0.0;
  tiltRate_ = dt > 0.0 ? (tilt_ - tilt0) / dt : 0.0;
}

vpHomogeneousMatrix PanTiltUnit::bMh() const {
  return bMh(pan(), tilt());
}

vpHomogeneousMatrix PanTiltUnit::bMh(double pan, double tilt) const {
  const Eigen::Isometry3d m = Eigen::Translation3d(options_.mastX, options_.mastY, options_.mastZ) *
                              Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY());
  return toVisp(m);
}

}  // namespace vsr::sim
