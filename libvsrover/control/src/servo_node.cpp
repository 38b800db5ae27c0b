// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/servo_node.h"

#include <cmath>
#include <limits>

#include <yaml-cpp/yaml.h>

#include "option_checks.h"

#include "vsrover/control/control_yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::control {
namespace {

// Stamps travel as integer nanoseconds; designations in the same instant as a frame must pass.
constexpr double kStampTolerance = 1e-6;

bool tracked(TrackState s) {
  return s == TrackState::kTracking || s == TrackState::kWeak;
}

// The controller as vsr-servo runs it: the designation's action decides about the approach.
ServoOptions forNode(ServoOptions o) {
  o.supervisor.autoApproach = false;
  return o;
}

}  // namespace

void ServoNodeOptions::validate() const {
  if (!(maxDesignationAge >= 0.0 && maxDesignationAge <= 3600.0)) {
    throw InvalidArgument("servo node option max_designation_age = " +
                          formatFixed(maxDesignationAge, 3) + " s is outside 0 .. 3600 s");
  }
}

ServoNode::ServoNode(const robot::Devices& devices, const StereoCalibration& calibration,
                     const ServoOptions& options, const ServoNodeOptions& nodeOptions)
    : devices_(devices),
      calibration_(calibration),
      nodeOptions_((nodeOptions.validate(), nodeOptions)),
      options_(forNode(options)),
      servoOptions_(options_) {
  servo_ = std::make_unique<VisualServo>(devices_, calibration_, servoOptions_);
  message_ = "idle: waiting for a designation";
}

ServoNode::~ServoNode() = default;

double ServoNode::latestFrameTime() const {
  return latestFrame_ ? *latestFrame_ : std::numeric_limits<double>::quiet_NaN();
}

void ServoNode::rebuild(const ServoOptions& options) {
  // Construct first: a throwing constructor changes nothing.
  auto fresh = std::make_unique<VisualServo>(devices_, calibration_, options);
  servo_ = std::move(fresh);
  servoOptions_ = options;
  transitionsSeen_ = 0;
  designated_ = false;
}

void ServoNode::noteTransitions() {
  const std::vector<Transition>& t = servo_->transitions();
  for (; transitionsSeen_ < t.size(); ++transitionsSeen_) {
    const Transition& x = t[transitionsSeen_];
    message_ = supervisorStateName(x.from) + " -> " + supervisorStateName(x.to) + ": " + x.reason;
  }
}

const CycleRecord& ServoNode::cycle() {
  const CycleRecord& r = servo_->cycle();
  if (r.frame) {
    if (!firstFrame_) firstFrame_ = r.frameTime;
    latestFrame_ = r.frameTime;
  }
  noteTransitions();
  return r;
}

bool ServoNode::active() const {
  if (!designated_) return false;
  const SupervisorState s = servo_->state();
  return s != SupervisorState::kIdle && !servo_->finished();
}

DesignationOutcome ServoNode::handle(const robot::Designation& d) {
  DesignationOutcome o;
  const std::string name = "designation " + std::to_string(d.id);
  if (lastId_ != 0 && d.id <= lastId_) {
    o.duplicate = true;
    o.message = name + " ignored: its id is not above the last one handled (" +
                std::to_string(lastId_) + ")";
    return o;
  }
  lastId_ = d.id;
  auto refuse = [&](const std::string& why) {
    o.accepted = false;
    o.message = name + " refused: " + why;
    message_ = o.message;
    return o;
  };
  if (!latestFrame_ || !firstFrame_) return refuse("no camera frame yet");
  if (!std::isfinite(d.time)) return refuse("its stamp is not finite");
  if (d.time < *firstFrame_ - kStampTolerance) {
    return refuse("stamped t = " + formatFixed(d.time, 3) +
                  " s, before this servo's first frame (t = " + formatFixed(*firstFrame_, 3) +
                  " s): a designation made before the servo (re)started is "
                  "not resumed (the rover may have moved since); designate again");
  }
  const double age = *latestFrame_ - d.time;
  if (std::abs(age) > nodeOptions_.maxDesignationAge + kStampTolerance) {
    return refuse(std::string("stamped ") + formatFixed(std::abs(age), 3) + " s " +
                  (age > 0.0 ? "before" : "after") + " the latest frame (t = " +
                  formatFixed(*latestFrame_, 3) + " s; max_designation_age " +
                  formatFixed(nodeOptions_.maxDesignationAge, 3) + " s)");
  }

  if (d.action == robot::DesignationAction::kCancel) {
    if (active()) {
      servo_->abort("operator cancelled (" + name + ")");
    } else {
      devices_.base->stop();
      devices_.head->commandRates(0.0, 0.0);
    }
    noteTransitions();
    o.accepted = true;
    o.message = name + " accepted: cancel; base stopped, head holding";
    message_ = o.message;
    return o;
  }

  const bool approach = d.action == robot::DesignationAction::kApproach;
  if (approach && (std::isnan(d.u) || std::isnan(d.v))) {
    if (!active()) return refuse("approach without a pixel, but no designation is being served");
    servo_->approach();
    noteTransitions();
    o.accepted = true;
    o.message = name + " accepted: approach designation " + std::to_string(designationId_);
    message_ = o.message;
    return o;
  }

  const robot::CameraModel& cam = servo_->camera();
  if (!std::isfinite(d.u) || !std::isfinite(d.v) || d.u < 0.0 || d.v < 0.0 ||
      d.u > cam.width - 1.0 || d.v > cam.height - 1.0) {
    return refuse("pixel (" + formatFixed(d.u, 1) + ", " + formatFixed(d.v, 1) +
                  ") is outside the " + std::to_string(cam.width) + "x" +
                  std::to_string(cam.height) + " image");
  }
  ServoOptions next = options_;
  if (!(std::isfinite(d.stoppingDistance) && d.stoppingDistance >= 0.0)) {
    return refuse("stopping distance " + formatFixed(d.stoppingDistance, 3) +
                  " m must be >= 0 (0: the "
                  "parameter's " +
                  formatFixed(options_.drive.stopDistance, 3) + " m)");
  }
  if (d.stoppingDistance > 0.0) next.drive.stopDistance = d.stoppingDistance;
  try {
    next.validate();
  } catch (const InvalidArgument& e) {
    return refuse(e.what());
  }
  // Each designation starts a fresh controller (tracker, range, limiter, supervisor log), as a
  // run of vsr-sim does. The one in force keeps running if the new one refuses the patch.
  auto fresh = std::make_unique<VisualServo>(devices_, calibration_, next);
  const bool ok = fresh->designate(Point2d{d.u, d.v});
  if (!fresh->frame().left.empty()) latestFrame_ = fresh->frame().time;  // it grabbed a frame
  if (!ok) {
    const std::vector<Transition>& t = fresh->transitions();
    return refuse(t.empty() ? std::string("the tracker refused the patch") : t.back().reason);
  }
  servo_ = std::move(fresh);
  servoOptions_ = next;
  transitionsSeen_ = 0;
  designated_ = true;
  designationId_ = d.id;
  if (approach) servo_->approach();
  noteTransitions();
  o.accepted = true;
  o.message = name + " accepted: " + (approach ? "approach" : "fixate") + " (" +
              formatFixed(d.u, 1) + ", " + formatFixed(d.v, 1) + "), stopping distance " +
              formatFixed(next.drive.stopDistance, 2) + " m";
  message_ = o.message;
  return o;
}

std::string ServoNode::setParameters(const config::Node& root) {
  if (active()) {
    throw InvalidArgument("parameters change only between designations: designation " +
                          std::to_string(designationId_) + " is being served (state " +
                          supervisorStateName(servo_->state()) + "); cancel it first");
  }
  ServoOptions next = options_;
  try {
    config::read(root, next);
  } catch (const Exception&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(root.where() + ": " + e.what());
  }
  next = forNode(next);
  next.validate();
  rebuild(next);  // throws vsr::ConfigError when the correlator no longer matches the calibration
  options_ = next;
  message_ = "parameters applied";
  return parametersYaml();
}

std::string ServoNode::parametersYaml() const {
  YAML::Emitter out;
  config::write(out, options_);
  return std::string(out.c_str()) + "\n";
}

void ServoNode::stop(const std::string& why) {
  if (active()) {
    servo_->abort(why);
    noteTransitions();
  } else {
    devices_.base->stop();
    devices_.head->commandRates(0.0, 0.0);
  }
}

void ServoNode::release(const std::string& why) {
  stop(why);
  rebuild(options_);
  message_ = why;
}

robot::ServoStatus ServoNode::status() const {
  robot::ServoStatus s;
  const CycleRecord& r = servo_->last();
  s.time = latestFrame_ ? *latestFrame_ : devices_.clock->now();
  s.designationId = designationId_;
  s.state = supervisorStateName(servo_->state());
  s.tracking = designated_ && r.frame && tracked(r.track.state);
  s.u = r.track.position.x;
  s.v = r.track.position.y;
  s.score = r.track.score;
  s.range = std::isfinite(r.range) ? r.range : 0.0;
  s.rangeSigma = std::isfinite(r.rangeSigma) ? r.rangeSigma : 0.0;
  s.pan = r.head.pan;
  s.tilt = r.head.tilt;
  s.vCommand = r.sent.v;
  s.wCommand = r.sent.w;
  s.message = message_;
  return s;
}

}  // namespace vsr::control
