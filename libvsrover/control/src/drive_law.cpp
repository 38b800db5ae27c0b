// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/drive_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "option_checks.h"

#include "vsrover/core/format.h"
#include "vsrover/core/numbers.h"
#include "vsrover/core/units.h"

namespace vsr::control {
namespace {}  // namespace

DriveLawOptions DriveLawOptions::paper() {
  DriveLawOptions o;
  o.turnInPlaceDeg = 30.0;
  o.bands = {{4.0, 0.07, 0.15}, {0.0, 0.05, 0.1}};
  o.noRangeSpeed = 0.05;
  o.stopSigmas = 0.0;
  o.stopMargin = 0.0;
  o.rangePeriod = 2.5;
  o.rangeMedian = 1;
  o.predictRange = false;
  o.weakSpeedFactor = 1.0;
  return o;
}

void DriveLawOptions::validate() const {
  const std::string c = "drive";
  detail::inRange(c, "pan_offset_deg", panOffsetDeg, -60.0, 60.0);
  detail::inRange(c, "steer_gain", steerGain, 1e-3, 20.0);
  detail::inRange(c, "turn_in_place_deg", turnInPlaceDeg, 1.0, 90.0);
  detail::inRange(c, "turn_in_place_rate", turnInPlaceRate, 1e-3, 5.0);
  if (bands.empty())
    throw InvalidArgument("drive option bands is empty (need one with min_range 0)");
  bool zero = false;
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const std::string b = "bands[" + std::to_string(i) + "]";
    detail::inRange(c, b + ".min_range", bands[i].minRange, 0.0, 1e4);
    detail::inRange(c, b + ".speed", bands[i].speed, 1e-4, 5.0);
    detail::inRange(c, b + ".max_turn_rate", bands[i].maxTurnRate, 1e-4, 5.0);
    zero = zero || bands[i].minRange == 0.0;
  }
  if (!zero) throw InvalidArgument("drive option bands has no band with min_range 0");
  detail::inRange(c, "no_range_speed", noRangeSpeed, 0.0, 5.0);
  detail::inRange(c, "stop_distance", stopDistance, 0.1, 100.0);
  detail::inRange(c, "stop_sigmas", stopSigmas, 0.0, 10.0);
  detail::inRange(c, "stop_margin", stopMargin, 0.0, 0.5);
  detail::inRange(c, "tilt_cue.tolerance", tiltCue.tolerance, 0.0, 10.0);
  detail::inRange(c, "tilt_cue.min_drop", tiltCue.minDrop, 0.0, 100.0);
  detail::inRange(c, "tilt_cue.learn_rate", tiltCue.learnRate, 1e-3, 1.0);
  detail::inRange(c, "tilt_cue.learn_above", tiltCue.learnAbove, 1.0, 100.0);
  detail::inRange(c, "range_period", rangePeriod, 1e-3, 600.0);
  detail::inRange(c, "range_median", rangeMedian, 1, 9);
  detail::inRange(c, "weak_speed_factor", weakSpeedFactor, 0.0, 1.0);
}

const SpeedBand& DriveLawOptions::bandFor(double range) const {
  const SpeedBand* best = nullptr;
  for (const SpeedBand& b : bands) {
    if (b.minRange <= range && (best == nullptr || b.minRange > best->minRange)) best = &b;
  }
  if (best == nullptr) {  // range below every band (validate() guarantees a 0 band) or NaN
    for (const SpeedBand& b : bands) {
      if (best == nullptr || b.minRange < best->minRange) best = &b;
    }
  }
  return *best;
}

RangeKeeper::RangeKeeper(const DriveLawOptions& options) : options_(options), drop_(kNaN) {
  options_.validate();
}

bool RangeKeeper::due(double time) const {
  return time - lastAttempt_ >= options_.rangePeriod - 1e-9;
}

void RangeKeeper::add(const RangeSample& s) {
  lastAttempt_ = s.time;
  samples_.push_back(s);
  while (samples_.size() > static_cast<std::size_t>(options_.rangeMedian)) samples_.pop_front();
  ++count_;
  // Learn the drop height of the feature below the camera from measurements well outside the
  // stopping distance (the cue checks the short ones).
  const double depression = -s.elevation;
  if (s.range > options_.tiltCue.learnAbove * options_.stopDistance) {
    const double h = s.range * std::sin(depression);
    drop_ = std::isfinite(drop_) ? drop_ + options_.tiltCue.learnRate * (h - drop_) : h;
  }
}

void RangeKeeper::missed(double time) {
  lastAttempt_ = time;
  ++failures_;
}

double RangeKeeper::measured() const {
  if (samples_.empty()) return kNaN;
  // Median of the recent measurements, each moved to the progress of the newest one (the rover
  // drives between them; without this a median lags by half the window).
  const RangeSample& last = samples_.back();
  std::vector<double> r;
  r.reserve(samples_.size());
  for (const RangeSample& s : samples_) r.push_back(s.range - (last.progress - s.progress));
  std::sort(r.begin(), r.end());
  const std::size_t n = r.size();
  return n % 2 == 1 ? r[n / 2] : 0.5 * (r[n / 2 - 1] + r[n / 2]);
}

double RangeKeeper::sigma() const {
  return samples_.empty() ? kNaN : samples_.back().sigma;
}

double RangeKeeper::current(double progress) const {
  const double m = measured();
  if (!std::isfinite(m) || !options_.predictRange) return m;
  return m - (progress - samples_.back().progress);
}

double RangeKeeper::tiltRange(double elevation) const {
  if (!std::isfinite(drop_) || drop_ < options_.tiltCue.minDrop) return kNaN;
  const double s = std::sin(-elevation);
  if (s <= 1e-3) return std::numeric_limits<double>::infinity();
  return drop_ / s;
}

DriveLaw::DriveLaw(const DriveLawOptions& options) : options_(options) {
  options_.validate();
}

DriveDecision DriveLaw::decide(const DriveInput& in) const {
  DriveDecision d;
  d.panError = in.bearing - options_.panOffsetDeg * kRadPerDeg;
  const bool haveRange = std::isfinite(in.range);

  // Stop: the range (less its uncertainty margin) inside the stopping distance, checked every
  // cycle when the range is predicted, otherwise at each measurement; and the tilt cue agrees.
  if (haveRange && (options_.predictRange || in.rangeFresh)) {
    const double margin = options_.stopSigmas * (std::isfinite(in.sigma) ? in.sigma : 0.0);
    if (in.range + margin < options_.stopDistance * (1.0 - options_.stopMargin)) {
      const double limit = options_.stopDistance * (1.0 + options_.tiltCue.tolerance);
      if (!options_.tiltCue.enabled || !std::isfinite(in.tiltRange) ||
          (in.tiltRange <= limit && !std::isinf(in.tiltRange))) {
        d.stop = true;
        d.reason =
            "range " + formatNumber(in.range) + " m (sigma " + formatNumber(in.sigma) +
            ") under the stopping distance " + formatNumber(options_.stopDistance) +
            " m less its margin" +
            (std::isfinite(in.tiltRange) ? ", tilt cue " + formatNumber(in.tiltRange) + " m agrees"
                                         : "");
        return d;
      }
      d.reason = "range " + formatNumber(in.range) +
                 " m under the stopping distance but the tilt "
                 "cue says " +
                 formatNumber(in.tiltRange) + " m: not stopping";
    }
  }

  const SpeedBand& band = haveRange ? options_.bandFor(in.range) : options_.bandFor(0.0);
  const double vmax = haveRange ? band.speed : options_.noRangeSpeed;
  const double limit = options_.turnInPlaceDeg * kRadPerDeg;
  const double e = d.panError;
  if (std::abs(e) > limit) {
    d.turnInPlace = true;
    d.v = 0.0;
    d.w = std::copysign(std::min(options_.turnInPlaceRate, band.maxTurnRate), e);
    return d;
  }
  d.w = std::clamp(options_.steerGain * e, -band.maxTurnRate, band.maxTurnRate);
  d.v = vmax * (1.0 - std::abs(e) / limit) * (in.weak ? options_.weakSpeedFactor : 1.0);
  return d;
}

}  // namespace vsr::control
