// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/control_yaml.h"

#include <string>
#include <vector>

#include "vsrover/config/correlator_yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/stereo/stereo_yaml.h"
#include "vsrover/track/tracker_yaml.h"

namespace vsr::config {
namespace {

template <class F>
void validated(const Node& n, F&& validate) {
  try {
    validate();
  } catch (const InvalidArgument& e) {
    throw ConfigError(n.where() + ": in '" + (n.path().empty() ? "<root>" : n.path()) +
                      "': " + e.what());
  }
}

std::vector<double> readVector(const Node& n, std::size_t size, const char* what) {
  const std::vector<double> v = n.as<std::vector<double>>();
  if (v.size() != size) n.fail(std::string("must be ") + what);
  return v;
}

template <class T>
void kv(YAML::Emitter& out, const char* key, const T& value) {
  out << YAML::Key << key << YAML::Value << value;
}

}  // namespace

void read(const Node& n, control::GazeOptions& o) {
  if (n.isNull()) return;
  n.allowOnly({"lambda_near", "lambda_far", "lambda_slope", "deadband_px", "max_rate", "offset",
               "feed_forward", "feed_forward_attitude", "default_depth"});
  n.read("lambda_near", o.lambdaNear);
  n.read("lambda_far", o.lambdaFar);
  n.read("lambda_slope", o.lambdaSlope);
  n.read("deadband_px", o.deadbandPx);
  n.read("max_rate", o.maxRate);
  if (n.has("offset")) {
    const std::vector<double> v = readVector(n.child("offset"), 2, "[x, y]");
    o.offset = Point2d{v[0], v[1]};
  }
  n.read("feed_forward", o.feedForward);
  n.read("feed_forward_attitude", o.feedForwardAttitude);
  n.read("default_depth", o.defaultDepth);
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, control::DriveLawOptions& o) {
  if (n.isNull()) return;
  n.allowOnly({"pan_offset_deg", "bearing_from_body_centre", "steer_gain", "turn_in_place_deg",
               "turn_in_place_rate", "bands", "no_range_speed", "stop_distance", "stop_sigmas",
               "stop_margin", "tilt_cue", "range_period", "range_median", "predict_range",
               "weak_speed_factor"});
  n.read("pan_offset_deg", o.panOffsetDeg);
  n.read("bearing_from_body_centre", o.bearingFromBodyCentre);
  n.read("steer_gain", o.steerGain);
  n.read("turn_in_place_deg", o.turnInPlaceDeg);
  n.read("turn_in_place_rate", o.turnInPlaceRate);
  if (n.has("bands")) {
    o.bands.clear();
    for (const Node& e : n.child("bands").elements()) {
      e.allowOnly({"min_range", "speed", "max_turn_rate"});
      control::SpeedBand b;
      e.read("min_range", b.minRange);
      e.read("speed", b.speed);
      e.read("max_turn_rate", b.maxTurnRate);
      o.bands.push_back(b);
    }
  }
  n.read("no_range_speed", o.noRangeSpeed);
  n.read("stop_distance", o.stopDistance);
  n.read("stop_sigmas", o.stopSigmas);
  n.read("stop_margin", o.stopMargin);
  if (n.has("tilt_cue")) {
    const Node t = n.child("tilt_cue");
    t.allowOnly({"enabled", "tolerance", "min_drop", "learn_rate", "learn_above"});
    t.read("enabled", o.tiltCue.enabled);
    t.read("tolerance", o.tiltCue.tolerance);
    t.read("min_drop", o.tiltCue.minDrop);
    t.read("learn_rate", o.tiltCue.learnRate);
    t.read("learn_above", o.tiltCue.learnAbove);
  }
  n.read("range_period", o.rangePeriod);
  n.read("range_median", o.rangeMedian);
  n.read("predict_range", o.predictRange);
  n.read("weak_speed_factor", o.weakSpeedFactor);
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, control::SupervisorOptions& o) {
  if (n.isNull()) return;
  n.allowOnly({"fixate_tolerance_px", "fixate_cycles", "fixate_timeout", "auto_approach",
               "search_timeout", "max_losses", "max_time"});
  n.read("fixate_tolerance_px", o.fixateTolerancePx);
  n.read("fixate_cycles", o.fixateCycles);
  n.read("fixate_timeout", o.fixateTimeout);
  n.read("auto_approach", o.autoApproach);
  n.read("search_timeout", o.searchTimeout);
  n.read("max_losses", o.maxLosses);
  n.read("max_time", o.maxTime);
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, control::CommandLimits& o) {
  if (n.isNull()) return;
  n.allowOnly({"max_speed", "max_turn_rate", "max_accel", "max_turn_accel", "max_head_rate",
               "max_head_accel"});
  n.read("max_speed", o.maxSpeed);
  n.read("max_turn_rate", o.maxTurnRate);
  n.read("max_accel", o.maxAccel);
  n.read("max_turn_accel", o.maxTurnAccel);
  n.read("max_head_rate", o.maxHeadRate);
  n.read("max_head_accel", o.maxHeadAccel);
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, control::HeadGeometry& o) {
  if (n.isNull()) return;
  n.allowOnly({"mast", "camera"});
  if (n.has("mast")) {
    const std::vector<double> v = readVector(n.child("mast"), 3, "[x, y, z]");
    o.mastX = v[0];
    o.mastY = v[1];
    o.mastZ = v[2];
  }
  if (n.has("camera")) {
    const std::vector<double> v = readVector(n.child("camera"), 3, "[forward, left, up]");
    o.cameraForward = v[0];
    o.cameraLeft = v[1];
    o.cameraUp = v[2];
  }
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, control::ServoOptions& o) {
  if (n.isNull()) return;
  n.allowOnly({"preset", "period", "motion_hints", "roll_from_attitude", "scale_from_range",
               "scale_hint_max_rel_sigma", "feed_forward_lead", "max_dropped_frames",
               "grab_timeout", "track", "range", "gaze", "drive", "supervisor", "limits", "head"});
  if (n.has("preset")) {
    const Node p = n.child("preset");
    validated(p, [&] { o = control::ServoOptions::preset(p.as<std::string>()); });
  }
  n.read("period", o.period);
  n.read("motion_hints", o.motionHints);
  n.read("roll_from_attitude", o.rollFromAttitude);
  n.read("scale_from_range", o.scaleFromRange);
  n.read("scale_hint_max_rel_sigma", o.scaleHintMaxRelSigma);
  n.read("feed_forward_lead", o.feedForwardLead);
  n.read("max_dropped_frames", o.maxDroppedFrames);
  n.read("grab_timeout", o.grabTimeout);
  if (n.has("track")) read(n.child("track"), o.track);
  if (n.has("range")) read(n.child("range"), o.range);
  if (n.has("gaze")) read(n.child("gaze"), o.gaze);
  if (n.has("drive")) read(n.child("drive"), o.drive);
  if (n.has("supervisor")) read(n.child("supervisor"), o.supervisor);
  if (n.has("limits")) read(n.child("limits"), o.limits);
  if (n.has("head")) read(n.child("head"), o.head);
  validated(n, [&] { o.validate(); });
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

void write(YAML::Emitter& out, const control::ServoOptions& o) {
  out << YAML::BeginMap;
  kv(out, "period", o.period);
  kv(out, "motion_hints", o.motionHints);
  kv(out, "roll_from_attitude", o.rollFromAttitude);
  kv(out, "scale_from_range", o.scaleFromRange);
  kv(out, "scale_hint_max_rel_sigma", o.scaleHintMaxRelSigma);
  kv(out, "feed_forward_lead", o.feedForwardLead);
  kv(out, "max_dropped_frames", o.maxDroppedFrames);
  kv(out, "grab_timeout", o.grabTimeout);
  out << YAML::Key << "track" << YAML::Value;
  write(out, o.track);

  const RangeCorrelatorOptions& r = o.range;
  out << YAML::Key << "range" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "front_end" << YAML::Value;
  write(out, r.frontEnd);
  out << YAML::Key << "template" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << r.templateSize.width << r.templateSize.height << YAML::EndSeq;
  kv(out, "min_disparity", r.minDisparity);
  kv(out, "max_disparity", r.maxDisparity);
  kv(out, "vertical_tolerance", r.verticalTolerance);
  kv(out, "min_score", r.minScore);
  kv(out, "min_margin", r.minMargin);
  kv(out, "require_texture", r.requireTexture);
  out << YAML::Key << "texture" << YAML::Value << YAML::Flow << YAML::BeginMap;
  kv(out, "min_strong_fraction", r.texture.minStrongFraction);
  kv(out, "min_sign_balance", r.texture.minSignBalance);
  out << YAML::EndMap;
  kv(out, "subpixel", subpixelMethodName(r.subpixel));
  kv(out, "roll_deg", r.rollDeg);
  out << YAML::EndMap;

  const control::GazeOptions& g = o.gaze;
  out << YAML::Key << "gaze" << YAML::Value << YAML::BeginMap;
  kv(out, "lambda_near", g.lambdaNear);
  kv(out, "lambda_far", g.lambdaFar);
  kv(out, "lambda_slope", g.lambdaSlope);
  kv(out, "deadband_px", g.deadbandPx);
  kv(out, "max_rate", g.maxRate);
  out << YAML::Key << "offset" << YAML::Value << YAML::Flow << YAML::BeginSeq << g.offset.x
      << g.offset.y << YAML::EndSeq;
  kv(out, "feed_forward", g.feedForward);
  kv(out, "feed_forward_attitude", g.feedForwardAttitude);
  kv(out, "default_depth", g.defaultDepth);
  out << YAML::EndMap;

  const control::DriveLawOptions& d = o.drive;
  out << YAML::Key << "drive" << YAML::Value << YAML::BeginMap;
  kv(out, "pan_offset_deg", d.panOffsetDeg);
  kv(out, "bearing_from_body_centre", d.bearingFromBodyCentre);
  kv(out, "steer_gain", d.steerGain);
  kv(out, "turn_in_place_deg", d.turnInPlaceDeg);
  kv(out, "turn_in_place_rate", d.turnInPlaceRate);
  out << YAML::Key << "bands" << YAML::Value << YAML::BeginSeq;
  for (const control::SpeedBand& b : d.bands) {
    out << YAML::Flow << YAML::BeginMap;
    kv(out, "min_range", b.minRange);
    kv(out, "speed", b.speed);
    kv(out, "max_turn_rate", b.maxTurnRate);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  kv(out, "no_range_speed", d.noRangeSpeed);
  kv(out, "stop_distance", d.stopDistance);
  kv(out, "stop_sigmas", d.stopSigmas);
  kv(out, "stop_margin", d.stopMargin);
  out << YAML::Key << "tilt_cue" << YAML::Value << YAML::Flow << YAML::BeginMap;
  kv(out, "enabled", d.tiltCue.enabled);
  kv(out, "tolerance", d.tiltCue.tolerance);
  kv(out, "min_drop", d.tiltCue.minDrop);
  kv(out, "learn_rate", d.tiltCue.learnRate);
  kv(out, "learn_above", d.tiltCue.learnAbove);
  out << YAML::EndMap;
  kv(out, "range_period", d.rangePeriod);
  kv(out, "range_median", d.rangeMedian);
  kv(out, "predict_range", d.predictRange);
  kv(out, "weak_speed_factor", d.weakSpeedFactor);
  out << YAML::EndMap;

  const control::SupervisorOptions& s = o.supervisor;
  out << YAML::Key << "supervisor" << YAML::Value << YAML::BeginMap;
  kv(out, "fixate_tolerance_px", s.fixateTolerancePx);
  kv(out, "fixate_cycles", s.fixateCycles);
  kv(out, "fixate_timeout", s.fixateTimeout);
  kv(out, "auto_approach", s.autoApproach);
  kv(out, "search_timeout", s.searchTimeout);
  kv(out, "max_losses", s.maxLosses);
  kv(out, "max_time", s.maxTime);
  out << YAML::EndMap;

  const control::CommandLimits& l = o.limits;
  out << YAML::Key << "limits" << YAML::Value << YAML::BeginMap;
  kv(out, "max_speed", l.maxSpeed);
  kv(out, "max_turn_rate", l.maxTurnRate);
  kv(out, "max_accel", l.maxAccel);
  kv(out, "max_turn_accel", l.maxTurnAccel);
  kv(out, "max_head_rate", l.maxHeadRate);
  kv(out, "max_head_accel", l.maxHeadAccel);
  out << YAML::EndMap;

  const control::HeadGeometry& h = o.head;
  out << YAML::Key << "head" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mast" << YAML::Value << YAML::Flow << YAML::BeginSeq << h.mastX << h.mastY
      << h.mastZ << YAML::EndSeq;
  out << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginSeq << h.cameraForward
      << h.cameraLeft << h.cameraUp << YAML::EndSeq;
  out << YAML::EndMap;
  out << YAML::EndMap;
}

}  // namespace vsr::config
