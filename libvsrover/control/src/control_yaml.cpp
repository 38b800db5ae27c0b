// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/control_yaml.h"

#include "vsrover/stereo/stereo_yaml.h"
#include "vsrover/track/tracker_yaml.h"

namespace vsr::config {
namespace {

using control::CommandLimits;
using control::DriveLawOptions;
using control::GazeOptions;
using control::HeadGeometry;
using control::ServoOptions;
using control::SpeedBand;
using control::SupervisorOptions;
using control::TiltCueOptions;

const Fields<GazeOptions>& gazeFields() {
  static const Fields<GazeOptions> table{
      field("lambda_near", &GazeOptions::lambdaNear),
      field("lambda_far", &GazeOptions::lambdaFar),
      field("lambda_slope", &GazeOptions::lambdaSlope),
      field("deadband_px", &GazeOptions::deadbandPx),
      field("max_rate", &GazeOptions::maxRate),
      field("offset", &GazeOptions::offset),
      field("feed_forward", &GazeOptions::feedForward),
      field("feed_forward_attitude", &GazeOptions::feedForwardAttitude),
      field("default_depth", &GazeOptions::defaultDepth),
  };
  return table;
}

const Fields<DriveLawOptions>& driveFields() {
  static const Fields<DriveLawOptions> table{
      field("pan_offset_deg", &DriveLawOptions::panOffsetDeg),
      field("bearing_from_body_centre", &DriveLawOptions::bearingFromBodyCentre),
      field("steer_gain", &DriveLawOptions::steerGain),
      field("turn_in_place_deg", &DriveLawOptions::turnInPlaceDeg),
      field("turn_in_place_rate", &DriveLawOptions::turnInPlaceRate),
      field("bands", &DriveLawOptions::bands,
            listOf(Flow{Fields<SpeedBand>{
                field("min_range", &SpeedBand::minRange),
                field("speed", &SpeedBand::speed),
                field("max_turn_rate", &SpeedBand::maxTurnRate),
            }})),
      field("no_range_speed", &DriveLawOptions::noRangeSpeed),
      field("stop_distance", &DriveLawOptions::stopDistance),
      field("stop_sigmas", &DriveLawOptions::stopSigmas),
      field("stop_margin", &DriveLawOptions::stopMargin),
      field("tilt_cue", &DriveLawOptions::tiltCue,
            Flow{Fields<TiltCueOptions>{
                field("enabled", &TiltCueOptions::enabled),
                field("tolerance", &TiltCueOptions::tolerance),
                field("min_drop", &TiltCueOptions::minDrop),
                field("learn_rate", &TiltCueOptions::learnRate),
                field("learn_above", &TiltCueOptions::learnAbove),
            }}),
      field("range_period", &DriveLawOptions::rangePeriod),
      field("range_median", &DriveLawOptions::rangeMedian),
      field("predict_range", &DriveLawOptions::predictRange),
      field("weak_speed_factor", &DriveLawOptions::weakSpeedFactor),
  };
  return table;
}

const Fields<SupervisorOptions>& supervisorFields() {
  static const Fields<SupervisorOptions> table{
      field("fixate_tolerance_px", &SupervisorOptions::fixateTolerancePx),
      field("fixate_cycles", &SupervisorOptions::fixateCycles),
      field("fixate_timeout", &SupervisorOptions::fixateTimeout),
      field("auto_approach", &SupervisorOptions::autoApproach),
      field("search_timeout", &SupervisorOptions::searchTimeout),
      field("max_losses", &SupervisorOptions::maxLosses),
      field("max_time", &SupervisorOptions::maxTime),
  };
  return table;
}

const Fields<CommandLimits>& limitsFields() {
  static const Fields<CommandLimits> table{
      field("max_speed", &CommandLimits::maxSpeed),
      field("max_turn_rate", &CommandLimits::maxTurnRate),
      field("max_accel", &CommandLimits::maxAccel),
      field("max_turn_accel", &CommandLimits::maxTurnAccel),
      field("max_head_rate", &CommandLimits::maxHeadRate),
      field("max_head_accel", &CommandLimits::maxHeadAccel),
  };
  return table;
}

const Fields<HeadGeometry>& headFields() {
  static const Fields<HeadGeometry> table{
      spread("mast", "[x, y, z]", &HeadGeometry::mastX, &HeadGeometry::mastY, &HeadGeometry::mastZ),
      spread("camera", "[forward, left, up]", &HeadGeometry::cameraForward,
             &HeadGeometry::cameraLeft, &HeadGeometry::cameraUp),
  };
  return table;
}

}  // namespace

const Fields<ServoOptions>& servoFields() {
  static const Fields<ServoOptions> table{
      preset<ServoOptions>(),
      field("period", &ServoOptions::period),
      field("motion_hints", &ServoOptions::motionHints),
      field("roll_from_attitude", &ServoOptions::rollFromAttitude),
      field("scale_from_range", &ServoOptions::scaleFromRange),
      field("scale_hint_max_rel_sigma", &ServoOptions::scaleHintMaxRelSigma),
      field("feed_forward_lead", &ServoOptions::feedForwardLead),
      field("max_dropped_frames", &ServoOptions::maxDroppedFrames),
      field("grab_timeout", &ServoOptions::grabTimeout),
      field("track", &ServoOptions::track, trackerFields()),
      field("range", &ServoOptions::range, rangeCorrelatorFields()),
      field("gaze", &ServoOptions::gaze, gazeFields()),
      field("drive", &ServoOptions::drive, driveFields()),
      field("supervisor", &ServoOptions::supervisor, supervisorFields()),
      field("limits", &ServoOptions::limits, limitsFields()),
      field("head", &ServoOptions::head, headFields()),
  };
  return table;
}

void read(const Node& n, control::GazeOptions& o) {
  gazeFields().read(n, o);
}
void read(const Node& n, control::DriveLawOptions& o) {
  driveFields().read(n, o);
}
void read(const Node& n, control::SupervisorOptions& o) {
  supervisorFields().read(n, o);
}
void read(const Node& n, control::CommandLimits& o) {
  limitsFields().read(n, o);
}
void read(const Node& n, control::HeadGeometry& o) {
  headFields().read(n, o);
}
void read(const Node& n, control::ServoOptions& o) {
  servoFields().read(n, o);
}
void write(YAML::Emitter& out, const control::ServoOptions& o) {
  servoFields().write(out, o);
}

control::ServoOptions loadServoOptions(const std::filesystem::path& file) {
  const Node root = loadFile(file);
  control::ServoOptions o;
  if (root.isMap() && root.has("control")) {
    read(root.child("control"), o);
  } else {
    read(root, o);
  }
  return o;
}

}  // namespace vsr::config
