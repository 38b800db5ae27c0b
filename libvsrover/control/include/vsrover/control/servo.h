// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The vision-based controller: it drives the rover to the feature the operator designated in
/// its camera image and stops within sampling distance, fixated on it. It runs on the robot/
/// interfaces only (vsrover/robot/interfaces.h), so the same controller runs in one process
/// against the simulator (`vsr-sim run`) or across DDS processes (`vsr-servo`).
///
/// \code
///   vsr::control::VisualServo servo(devices, calibration, vsr::control::ServoOptions{});
///   servo.cycle();                          // idle: grabs frames, commands nothing
///   servo.designate({321.0, 240.0});        // the operator's click on the last frame
///   servo.approach();                       // the operator's drive command
///   while (!servo.finished()) {
///     const vsr::control::CycleRecord& r = servo.cycle();   // grab, track, range, command
///     ... log r, wait for the next frame ...
///   }
///   for (const auto& t : servo.transitions()) std::cout << t.reason << "\n";
/// \endcode
///
/// One cycle: grab a stereo pair; give the tracker the image motion expected from the head's
/// and the base's own motion since the last frame (motion hint), the image roll from the chassis
/// attitude (roll hint) and the range ratio (scale hint); track; measure the stereo range when
/// due; run the gaze servo (gaze.h), the drive law (drive_law.h) and the supervisor
/// (supervisor.h); bound and rate-limit the commands (command_limiter.h) and send them. Losing
/// the target stops the base in the same cycle.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vsrover/control/command_limiter.h"
#include "vsrover/control/drive_law.h"
#include "vsrover/control/gaze.h"
#include "vsrover/control/head_geometry.h"
#include "vsrover/control/supervisor.h"
#include "vsrover/robot/interfaces.h"
#include "vsrover/stereo/calibration.h"
#include "vsrover/stereo/range_correlator.h"
#include "vsrover/track/track_result.h"
#include "vsrover/track/tracker_options.h"

namespace vsr::control {

/// Everything the controller can be tuned with. Defaults: the improved controller (the paper's
/// loops plus what it named as future work); paper() is the 1997 one. YAML: control_yaml.h.
struct ServoOptions {
  /// The feature tracker: TrackerOptions{} with scale.maxScale 40 (a feature designated at
  /// 60 m is magnified 30 times at a 2 m stop; the tracker's own default, 16, would clamp the
  /// template scale beyond 32 m) and refresh.anchorWeight 0.7 (the tracker's default is 0.6; the
  /// closed loop was measured at 0.7 in docs/control.md, where an anchor peak on repetitive
  /// texture such as grass can be a few pixels off); TrackerOptions::paper() in the paper
  /// preset.
  TrackerOptions track = servoTracker();
  RangeCorrelatorOptions range;  ///< Stereo range correlator (settings must match the calibration).
  GazeOptions gaze;              ///< Gaze fixation servo.
  DriveLawOptions drive;         ///< Steering, speed and stop.
  SupervisorOptions supervisor;  ///< State machine thresholds.
  CommandLimits limits;          ///< Bounds and slew limits of the commands.
  HeadGeometry head;             ///< Where the camera is on the mast.
  /// Control period (s, 0.01 .. 10): the time a frame's commands hold. Default 0.1 (10 Hz;
  /// paper: 0.5, its 2 Hz tracking loop).
  double period = 0.1;
  /// Tell the tracker the image motion expected from the head's and base's own motion since
  /// the last frame. Default true (paper: false).
  bool motionHints = true;
  /// Tell the tracker the image roll caused by the chassis attitude (needs the attitude
  /// sensor). Default true (paper: false).
  bool rollFromAttitude = true;
  /// Tell the tracker the template scale (magnification since designation) from stereo:
  /// Z0 / Z, with the designation range Z0 estimated as every measurement plus the progress
  /// made since designation, weighted by the measurements' 1/sigma^2 (so the precise near
  /// measurements fix the far, noisy designation range). Default true (paper: false).
  bool scaleFromRange = true;
  /// The scale hint is given only while the range's relative sigma is below this (0 .. 1;
  /// otherwise the tracker estimates the scale itself). Default 0.02.
  double scaleHintMaxRelSigma = 0.02;
  /// The base motion fed forward to the gaze servo: (1 - lead) * the measured speed and turn
  /// rate + lead * the last command sent (which the base executes over the next period, after
  /// its latency), 0 .. 1; about the base's latency over the period. Default 1 (the simulated
  /// base's 0.1 s latency is one 10 Hz period: the measured rate lags by a whole cycle and the
  /// gaze error at the start of a turn is 7 times larger with 0 than with 1).
  double feedForwardLead = 1.0;
  /// Frames that may fail to arrive in a row before the base is stopped (>= 1). Default 3.
  int maxDroppedFrames = 3;
  /// Seconds to wait for a frame in grab() (> 0). Default 1.
  double grabTimeout = 1.0;

  /// The tracker options of the default preset (see `track`).
  static TrackerOptions servoTracker();
  /// The 1997 controller: TrackerOptions::paper(), the paper's 128x120 range correlator,
  /// GazeOptions::paper(), DriveLawOptions::paper(), 2 Hz, no hints.
  static ServoOptions paper();
  /// "paper" or "default". \throws vsr::InvalidArgument naming the text.
  static ServoOptions preset(const std::string& name);
  /// \throws vsr::InvalidArgument naming the bad field and its range.
  void validate() const;
};

/// What happened in one cycle (telemetry).
struct CycleRecord {
  long cycle = 0;                                  ///< 0 = first cycle.
  double time = 0.0;                               ///< Clock time at the start of the cycle (s).
  double frameTime = 0.0;                          ///< Capture time of the frame (s).
  bool frame = false;                              ///< A frame arrived.
  SupervisorState state = SupervisorState::kIdle;  ///< State after the cycle.
  robot::HeadState head;                           ///< Head at the frame.
  robot::BaseState base;                           ///< Base at the frame.
  std::optional<robot::Attitude> attitude;
  TrackResult track;            ///< Tracker result (state kIdle before designation).
  Point2d motionHint;           ///< Hint given to the tracker (px).
  double rollHintDeg = 0.0;     ///< Roll hint given (deg; 0 when none).
  bool rangeMeasured = false;   ///< A stereo measurement was attempted this cycle.
  bool rangeValid = false;      ///< ... and gave a valid range.
  std::string rangeStatus;      ///< Why not ("" when valid or not attempted).
  double disparity = 0.0;       ///< Disparity of this cycle's measurement (px; NaN when none).
  double rangeMeasuredM = 0.0;  ///< Its range (m; NaN when none).
  double range = 0.0;           ///< Range the drive law used (m; NaN when unknown).
  double rangeSigma = 0.0;      ///< Its sigma (m).
  double tiltRange = 0.0;       ///< Range from the tilt cue (m; NaN when unknown).
  double bearing = 0.0;         ///< Feature bearing from the heading (rad; from the body centre
                                ///< with drive.bearingFromBodyCentre and a known range).
  GazeCommand gaze;             ///< Gaze servo output (before limiting).
  DriveDecision drive;          ///< Drive law output (before limiting).
  Commands sent;                ///< What was sent (after limiting; zero when stopped).
  bool baseStopped = false;     ///< stop() was sent to the base this cycle.
  bool headAngles = false;      ///< The head got an angle command (search) instead of rates.
  double headPanTarget = 0.0;   ///< Angle command (rad), when headAngles.
  double headTiltTarget = 0.0;
  LimitReport limited;  ///< Limits that acted.
};

/// The controller. Not thread-safe; call cycle() from one thread at the frame rate.
class VisualServo {
 public:
  /// \p devices must have clock, camera, head and base (attitude may be null); they must outlive
  /// the servo. \p calibration must match options.range on the camera's image size.
  /// \throws vsr::InvalidArgument (options, missing devices), vsr::ConfigError (calibration made
  /// under other correlator settings).
  VisualServo(const robot::Devices& devices, const StereoCalibration& calibration,
              const ServoOptions& options);
  ~VisualServo();
  VisualServo(const VisualServo&) = delete;
  VisualServo& operator=(const VisualServo&) = delete;

  [[nodiscard]] const ServoOptions& options() const;
  [[nodiscard]] const robot::CameraModel& camera() const;

  /// Designates the feature at \p pixel (left image, full-resolution pixels) of the last frame
  /// cycle() grabbed (one is grabbed when there is none). Returns false when the tracker refuses
  /// the patch; the supervisor is then aborted with the reason (transitions()).
  bool designate(Point2d pixel);
  /// The operator's drive command (not needed with supervisor.autoApproach).
  void approach();
  /// Stops the base and head and aborts with \p why.
  void abort(const std::string& why);

  /// One control cycle (see the file comment). Never throws on device or tracking trouble
  /// (dropped frames, lost target, invalid range are states and records).
  const CycleRecord& cycle();

  [[nodiscard]] SupervisorState state() const;
  [[nodiscard]] bool finished() const;
  [[nodiscard]] const std::vector<Transition>& transitions() const;
  [[nodiscard]] int losses() const;
  [[nodiscard]] int reacquisitions() const;
  /// The last record.
  [[nodiscard]] const CycleRecord& last() const;
  /// The last frame grabbed (empty images before the first).
  [[nodiscard]] const robot::StereoFrame& frame() const;
  /// Where the gaze servo wants the feature (principal point + offset).
  [[nodiscard]] Point2d desiredPixel() const;
  /// Range at designation (m; NaN when none was measured).
  [[nodiscard]] double designationRange() const;
  /// The tracker's designation report.
  [[nodiscard]] const DesignationReport& designationReport() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsr::control
