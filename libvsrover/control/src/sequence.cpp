// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/sequence.h"

#include <cmath>
#include <numbers>

#include <yaml-cpp/yaml.h>

#include "option_checks.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"

namespace vsr::control {
namespace {

// An approach whose designation the node neither took nor refused by then is given up (s).
constexpr double kNotHandled = 30.0;
// The approach's final state is reported this long before the panorama starts (simulated s).
constexpr double kShowFinal = 2.0;

void check(const config::Node& n, bool ok, const std::string& what) {
  if (!ok) n.fail(what);
}

}  // namespace

Sequence parseSequence(const config::Node& root) {
  if (!root.isMap()) root.fail("a sequence must be a mapping with id and steps (or release)");
  root.allowOnly({"id", "steps", "release"});
  Sequence s;
  if (!root.has("id")) root.fail("a sequence needs an id");
  const int id = root.child("id").as<int>();
  check(root.child("id"), id > 0, "the id must be > 0");
  s.id = static_cast<std::uint32_t>(id);
  root.read("release", s.release);
  if (s.release) {
    if (root.has("steps")) root.fail("release takes no steps");
    return s;
  }
  if (!root.has("steps") || !root.child("steps").isSequence()) {
    root.fail("a sequence needs steps: a list of approach, panorama, report");
  }
  const std::vector<config::Node> steps = root.child("steps").elements();
  check(root.child("steps"), !steps.empty(), "steps must not be empty");
  int order = 0;  // approach < panorama < report, each at most once
  for (const config::Node& step : steps) {
    if (!step.isMap() || step.keys().size() != 1) {
      step.fail("each step is one of {approach: {...}}, {panorama: {...}}, {report: {}}");
    }
    const std::string kind = step.keys().front();
    const config::Node body = step.child(kind);
    if (kind == "approach") {
      check(step, order < 1, "approach must come first, once");
      order = 1;
      body.allowOnly({"u", "v", "time", "stopping_distance"});
      robot::Designation d;
      d.id = s.id;
      d.action = robot::DesignationAction::kApproach;
      if (!body.has("u") || !body.has("v") || !body.has("time")) {
        body.fail("approach needs u, v (the pixel) and time (the image's stamp)");
      }
      body.read("u", d.u);
      body.read("v", d.v);
      body.read("time", d.time);
      body.read("stopping_distance", d.stoppingDistance);
      s.approach = d;
    } else if (kind == "panorama") {
      check(step, order < 2, "panorama comes after approach and before report, once");
      order = 2;
      PanoramaStep p;
      if (!body.isNull()) {
        body.allowOnly({"pan_deg", "tilt_deg", "settle", "tolerance", "timeout"});
        body.read("pan_deg", p.panDeg);
        body.read("tilt_deg", p.tiltDeg);
        body.read("settle", p.settle);
        body.read("tolerance", p.tolerance);
        body.read("timeout", p.timeout);
      }
      check(body, !p.panDeg.empty() && p.panDeg.size() <= 36, "pan_deg must have 1 .. 36 angles");
      for (double a : p.panDeg) check(body, std::isfinite(a), "pan_deg must be finite angles");
      check(body, std::isfinite(p.tiltDeg), "tilt_deg must be finite");
      check(body, p.settle >= 0.0 && p.settle <= 10.0,
            "settle = " + formatFixed(p.settle, 3) + " s is outside 0 .. 10 s");
      check(body, p.tolerance >= 0.01 && p.tolerance <= 10.0,
            "tolerance = " + formatFixed(p.tolerance, 3) + " deg is outside 0.01 .. 10 deg");
      check(body, p.timeout >= 0.5 && p.timeout <= 300.0,
            "timeout = " + formatFixed(p.timeout, 3) + " s is outside 0.5 .. 300 s");
      s.panorama = p;
    } else if (kind == "report") {
      check(step, order < 3, "report comes last, once");
      order = 3;
      s.report = true;
    } else {
      step.fail("unknown step '" + kind + "' (allowed: approach, panorama, report)");
    }
  }
  return s;
}

SequenceExecutor::SequenceExecutor(ServoNode& node, const robot::Devices& devices)
    : node_(node), devices_(devices) {}

std::optional<robot::Designation> SequenceExecutor::start(const Sequence& s) {
  if (s.release) {
    node_.release("sequence " + std::to_string(s.id) + ": released; the head is the operator's");
    return std::nullopt;
  }
  if (!node_.haveFrame()) {
    throw InvalidArgument("sequence " + std::to_string(s.id) +
                          " refused: no camera frame yet (a "
                          "sequence uploaded before this servo started is not resumed)");
  }
  if (busy()) {
    throw InvalidArgument("sequence " + std::to_string(seq_.id) + " is running (" + describe() +
                          "); stop it first (a cancel designation)");
  }
  seq_ = s;
  outcome_.clear();
  reason_.clear();
  finalRange_ = 0.0;
  skipped_.clear();
  taken_ = 0;
  sawAccepted_ = false;
  reachedAt_.reset();
  report_.reset();
  started_ = node_.latestFrameTime();
  if (s.approach) {
    phase_ = Phase::kApproach;
    return s.approach;
  }
  outcome_ = "no approach";
  if (s.panorama) {
    startPanorama(started_);
  } else {
    finish(started_);
  }
  return std::nullopt;
}

void SequenceExecutor::startPanorama(double now) {
  node_.release("sequence " + std::to_string(seq_.id) + ": panorama of " +
                std::to_string(seq_.panorama->panDeg.size()) + " images");
  phase_ = Phase::kPanorama;
  shot_ = 0;
  shotStart_ = now;
  reachedAt_.reset();
  devices_.head->commandAngles(seq_.panorama->panDeg[0] * kRadPerDeg,
                               seq_.panorama->tiltDeg * kRadPerDeg);
}

void SequenceExecutor::finish(double now) {
  phase_ = Phase::kIdle;
  if (!seq_.report) {
    report_.reset();
    return;
  }
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "sequence" << YAML::Value << seq_.id;
  out << YAML::Key << "outcome" << YAML::Value << outcome_;
  out << YAML::Key << "reason" << YAML::Value << reason_;
  out << YAML::Key << "final_range_m" << YAML::Value << finalRange_;
  out << YAML::Key << "images" << YAML::Value << taken_;
  out << YAML::Key << "skipped_pan_deg" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& x : skipped_) out << x;
  out << YAML::EndSeq;
  out << YAML::Key << "started" << YAML::Value << started_;
  out << YAML::Key << "ended" << YAML::Value << now;
  out << YAML::EndMap;
  report_ = std::string(out.c_str()) + "\n";
}

void SequenceExecutor::afterCycle(const CycleRecord& r) {
  if (phase_ == Phase::kIdle) return;
  const double now = r.frame ? r.frameTime : node_.latestFrameTime();
  if (phase_ == Phase::kApproach) {
    const robot::ServoStatus st = node_.status();
    if (node_.designationId() != seq_.id) {
      // Refused (the node keeps the previous designation): its message says why.
      const std::string name = "designation " + std::to_string(seq_.id) + " refused";
      const bool refused = node_.message().rfind(name, 0) == 0;
      if (refused || (std::isfinite(started_) && now - started_ > kNotHandled)) {
        outcome_ = "refused";
        reason_ = refused
                      ? node_.message()
                      : "designation " + std::to_string(seq_.id) + " was not handled in " +
                            formatFixed(kNotHandled, 0) + " s (an id not above the last one used?)";
        if (seq_.panorama) {
          startPanorama(now);
        } else {
          finish(now);
        }
      }
      return;
    }
    sawAccepted_ = true;
    if (st.state == "arrived" || st.state == "aborted") {
      // The final state stays on the status for a moment before the head moves on.
      if (!reachedAt_) reachedAt_ = now;
      if (now - *reachedAt_ < kShowFinal) return;
      outcome_ = st.state;
      reason_ = node_.message();
      finalRange_ = st.range;
      if (seq_.panorama) {
        startPanorama(now);
      } else {
        finish(now);
      }
    }
    return;
  }
  // Panorama.
  const PanoramaStep& p = *seq_.panorama;
  const robot::HeadState h = r.frame ? r.head : devices_.head->state();
  const double pan = p.panDeg[shot_], tilt = p.tiltDeg;
  const bool there = std::abs(h.pan / kRadPerDeg - pan) <= p.tolerance &&
                     std::abs(h.tilt / kRadPerDeg - tilt) <= p.tolerance;
  bool next = false;
  if (there && !reachedAt_) reachedAt_ = now;
  if (reachedAt_ && r.frame && now - *reachedAt_ >= p.settle - 1e-9) {
    const robot::StereoFrame& f = node_.servo().frame();
    if (!f.left.empty()) {
      ++taken_;
      frames_.push_back(PanoramaFrame{
          f.time,
          "sequence " + std::to_string(seq_.id) + " image " + std::to_string(shot_ + 1) + "/" +
              std::to_string(p.panDeg.size()) + " pan " + formatFixed(h.pan / kRadPerDeg, 1) +
              " tilt " + formatFixed(h.tilt / kRadPerDeg, 1),
          f.left});
      next = true;
    }
  } else if (now - shotStart_ > p.timeout) {
    skipped_.push_back(formatFixed(pan, 1));
    next = true;
  }
  if (next) {
    ++shot_;
    reachedAt_.reset();
    shotStart_ = now;
    if (shot_ >= p.panDeg.size()) {
      finish(now);
    } else {
      devices_.head->commandAngles(p.panDeg[shot_] * kRadPerDeg, p.tiltDeg * kRadPerDeg);
    }
  }
}

std::vector<PanoramaFrame> SequenceExecutor::takeFrames() {
  std::vector<PanoramaFrame> out;
  out.swap(frames_);
  return out;
}

std::optional<std::string> SequenceExecutor::takeReport() {
  std::optional<std::string> r;
  r.swap(report_);
  return r;
}

std::string SequenceExecutor::describe() const {
  switch (phase_) {
    case Phase::kIdle: return "idle";
    case Phase::kApproach: return "approach";
    case Phase::kPanorama:
      return "panorama " + std::to_string(shot_ + 1) + "/" +
             std::to_string(seq_.panorama->panDeg.size());
  }
  return "idle";
}

}  // namespace vsr::control
