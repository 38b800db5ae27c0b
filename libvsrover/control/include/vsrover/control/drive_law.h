// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The motion loop: steering from the pan angle, speed from the range, and the stop.
///
/// - Steering. The bearing of the feature from the body's heading is the pan angle plus the
///   feature's angle from the image centre (seen from the mast; converted to the body centre
///   with the range). The base turns to hold it at a desired pan offset
///   (a non-zero offset approaches with the feature off the nose, so the rover does not hide it
///   behind itself): w = steerGain * (bearing - panOffset), bounded by the band's turn rate.
///   The forward speed shrinks as that pan error grows (v * (1 - |e| / turnInPlace)) and beyond
///   turnInPlaceDeg the rover turns in place.
/// - Speed. Range thresholds (bands) set the forward speed and the turn-rate bound: fast far
///   away, slow on the final approach.
/// - Range. A stereo range is taken every rangePeriod seconds (the paper: 2.5 s, ~15 cm of
///   motion); optionally the range between measurements is predicted from odometry (the
///   distance driven projected on the line of sight: times the cosines of the bearing and of the
///   line of sight's elevation), and measurements are median-filtered.
/// - Stop. When the range (plus stopSigmas of its uncertainty) is under the stopping distance
///   less a margin,
///   and the tilt cue agrees: the line of sight drops as the feature nears, and the drop height
///   learnt from earlier range measurements (h = R sin(depression)) predicts the range from the
///   current depression; a short stereo range the depression contradicts (a false match) does
///   not stop the rover.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace vsr::control {

/// Forward speed and turn-rate bound for ranges at or above minRange.
struct SpeedBand {
  double minRange = 0.0;     ///< m (>= 0).
  double speed = 0.07;       ///< m/s (> 0).
  double maxTurnRate = 0.2;  ///< rad/s (> 0).
};

/// The tilt cue of the stop.
struct TiltCueOptions {
  /// Require the cue to agree before stopping. Default true.
  bool enabled = true;
  /// The range the depression predicts may exceed the stopping distance by this fraction.
  /// Default 0.3.
  double tolerance = 0.3;
  /// Below this drop height (m) the depression says nothing (feature at camera height) and the
  /// cue is not required. Default 0.25.
  double minDrop = 0.25;
  /// Weight of a new measurement in the drop-height estimate (0 .. 1]. Default 0.3.
  double learnRate = 0.3;
  /// The drop height is learnt from ranges above this multiple of the stopping distance (the
  /// cue must not be trained by the measurement it is meant to check). Default 1.3.
  double learnAbove = 1.3;
};

/// Everything the drive law can be tuned with. Defaults: the improved controller; paper() is
/// the 1997 one.
struct DriveLawOptions {
  /// Desired bearing of the feature from the heading (deg, -60 .. 60, positive left). Default 0.
  double panOffsetDeg = 0.0;
  /// Measure that bearing from the body centre (the mast is 0.3 m left of it: with range known,
  /// the servo converts the pan angle), so a 0 offset drives the centre of the rover at the
  /// feature; false: the pan angle itself (the mast's line of sight). Default true.
  bool bearingFromBodyCentre = true;
  /// Turn rate per radian of pan error (1/s, > 0). Default 0.8.
  double steerGain = 0.8;
  /// Pan error beyond which the rover turns in place (deg, 1 .. 90). Default 25.
  double turnInPlaceDeg = 25.0;
  /// Turn rate when turning in place (rad/s, > 0). Default 0.15.
  double turnInPlaceRate = 0.15;
  /// Speed bands by range (any order; the one with the largest minRange <= range applies; one
  /// band must have minRange 0). Default: 0.08 m/s beyond 6 m, 0.06 m/s beyond 3.5 m, 0.04 m/s
  /// on the final approach.
  std::vector<SpeedBand> bands{{6.0, 0.08, 0.2}, {3.5, 0.06, 0.15}, {0.0, 0.04, 0.1}};
  /// Speed before any range is known (m/s, >= 0). Default 0.04.
  double noRangeSpeed = 0.04;
  /// Stopping distance (m, > 0). Default 2 (the paper's "within sampling distance").
  double stopDistance = 2.0;
  /// Stop when range + stopSigmas * sigma < stopDistance * (1 - stopMargin) (>= 0; 0 uses the
  /// range itself). Default 1.
  double stopSigmas = 1.0;
  /// Share of the stopping distance kept as a margin for range errors the model's sigma does
  /// not know (the range template straddles depths; about 1 % near 2 m in the simulator)
  /// (0 .. 0.5). Default 0.03 (stops inside 1.94 m; paper: 0).
  double stopMargin = 0.03;
  TiltCueOptions tiltCue;
  /// Seconds between stereo range measurements (> 0). Default 0.5 (paper: 2.5).
  double rangePeriod = 0.5;
  /// Median over this many recent measurements (1 .. 9; 1: none). Default 3.
  int rangeMedian = 3;
  /// Predict the range between measurements from odometry (distance driven projected on the
  /// line of sight) and check the stop every cycle. Default true (paper: false, the stop is
  /// checked at each range measurement).
  bool predictRange = true;
  /// Speed factor while the tracker reports a weak sighting (0 .. 1). Default 0.5.
  double weakSpeedFactor = 0.5;

  /// The 1997 drive law: range every 2.5 s, no prediction or filter, stop on the range itself
  /// at 2 m with the tilt cue, 7 cm/s then 5 cm/s inside 4 m, turn in place beyond 30 deg.
  static DriveLawOptions paper();
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
  /// The band for \p range.
  [[nodiscard]] const SpeedBand& bandFor(double range) const;
};

/// A stereo range measurement as the drive law uses it.
struct RangeSample {
  double time = 0.0;   ///< s
  double range = 0.0;  ///< m
  double sigma = 0.0;  ///< m
  /// The rover's own progress toward the feature when it was taken (m): the distance driven
  /// projected on the line of sight, summed since designation (see VisualServo). Measurements
  /// taken at different places are compared through it.
  double progress = 0.0;
  double elevation = 0.0;  ///< Line-of-sight elevation at the measurement (rad).
};

/// Keeps the range: filtered measurements, prediction from odometry, the tilt cue. Not
/// thread-safe.
class RangeKeeper {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  explicit RangeKeeper(const DriveLawOptions& options);

  /// Whether a measurement is due at \p time (the first one always is).
  [[nodiscard]] bool due(double time) const;
  /// Adds a valid measurement.
  void add(const RangeSample& s);
  /// Notes a failed measurement attempt at \p time (the period restarts from it).
  void missed(double time);

  [[nodiscard]] bool have() const { return !samples_.empty(); }
  /// Filtered range at the last measurement (m); NaN when none.
  [[nodiscard]] double measured() const;
  /// Its sigma (m); NaN when none.
  [[nodiscard]] double sigma() const;
  /// Range now: measured(), minus the progress made since it when prediction is on.
  /// \p progress: RangeSample::progress now. NaN when none.
  [[nodiscard]] double current(double progress) const;
  /// Learnt drop height of the feature below the camera (m); NaN before it is known.
  [[nodiscard]] double dropHeight() const { return drop_; }
  /// Range the tilt cue predicts for line-of-sight elevation \p elevation (rad), NaN when the
  /// cue is unknown or uninformative.
  [[nodiscard]] double tiltRange(double elevation) const;
  /// Number of measurements taken and attempts that failed.
  [[nodiscard]] int count() const { return count_; }
  [[nodiscard]] int failures() const { return failures_; }

 private:
  DriveLawOptions options_;
  std::deque<RangeSample> samples_;
  double lastAttempt_ = -1e300;
  double drop_;
  int count_ = 0;
  int failures_ = 0;
};

/// What the drive law needs in one cycle.
struct DriveInput {
  double bearing = 0.0;     ///< Feature bearing from the heading (rad, positive left).
  double range = 0.0;       ///< Current range (m), NaN when unknown.
  double sigma = 0.0;       ///< Its sigma (m).
  bool rangeFresh = false;  ///< A measurement was taken this cycle.
  double tiltRange = 0.0;   ///< Range from the tilt cue (m), NaN when unknown/uninformative.
  bool weak = false;        ///< Weak sighting this cycle.
};

/// The drive law's decision.
struct DriveDecision {
  double v = 0.0;         ///< m/s
  double w = 0.0;         ///< rad/s
  double panError = 0.0;  ///< bearing - panOffset (rad)
  bool turnInPlace = false;
  bool stop = false;  ///< Within stopping distance (and the tilt cue agrees).
  /// Why it stops, or why it does not although the range says so (tilt cue disagrees).
  std::string reason;
};

/// The steering and speed law. Stateless apart from its options.
class DriveLaw {
 public:
  /// \throws vsr::InvalidArgument for invalid options.
  explicit DriveLaw(const DriveLawOptions& options);
  [[nodiscard]] const DriveLawOptions& options() const { return options_; }
  [[nodiscard]] DriveDecision decide(const DriveInput& in) const;

 private:
  DriveLawOptions options_;
};

}  // namespace vsr::control
