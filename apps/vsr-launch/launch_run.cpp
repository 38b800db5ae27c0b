// SPDX-License-Identifier: GPL-2.0-or-later
#include "launch_run.h"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "vsrover/report/progress.h"
#include "vsrover/transport/process.h"

namespace vsr::launch {
namespace {

namespace tr = vsr::transport;

tr::DomainOptions domainOptions(const LaunchOptions& o) {
  tr::DomainOptions d;
  d.domainId = o.domain;
  return d;
}

std::string interruptedBySignal() {
  return "interrupted by signal " + std::to_string(tr::stopSignal());
}

}  // namespace

LaunchRun::LaunchRun(const LaunchOptions& options, const LaunchPlan& plan, const RunFolder& folder,
                     Clock::time_point wall0)
    : options_(options),
      plan_(plan),
      participant_(domainOptions(options)),
      obs_(participant_, options.ns, worldNamespace(options.ns)),
      children_(folder.logDir, options),
      wall0_(wall0),
      wallDesignated_(Clock::now()) {
  sum_.scenario = plan.scenario.name;
  sum_.preset =
      options.preset + (options.config.empty() ? "" : "+" + options.config.filename().string());
  sum_.timeMode = options.time == TimeMode::kLockstep
                      ? "lockstep"
                      : "realtime x" + formatFixedOr(options.timeScale, 2, "n/a");
}

void LaunchRun::fail(const std::string& why) {
  sum_.failed = true;
  sum_.endReason = why;
  spdlog::error("{}", why);
}

bool LaunchRun::interrupted() {
  if (tr::stopRequested()) {
    sum_.endReason = interruptedBySignal();
    return true;
  }
  if (auto e = children_.ended()) {
    fail(*e);
    return true;
  }
  return false;
}

bool LaunchRun::waitFor(const std::function<bool()>& pred, double timeout,
                        const std::string& what) {
  const auto t0 = Clock::now();
  while (since(t0) < timeout) {
    obs_.poll();
    if (pred()) return true;
    if (interrupted()) return false;
    sleepFor(0.01);
  }
  fail("timed out after " + formatFixedOr(timeout, 0, "n/a") + " s waiting for " + what);
  return false;
}

bool LaunchRun::startProcesses(const CommandLines& lines) {
  children_.start("vsr-world", lines.world);
  bool ok = waitFor([&] { return obs_.haveTruth; }, 60.0, "vsr-world's ground truth");
  if (ok) {
    children_.start("vsr-drive", lines.devices);
    children_.start("vsr-pantilt", lines.devices);
    children_.start("vsr-camera", lines.camera);
    children_.start("vsr-servo", lines.servo);
    ok = waitFor([&] { return obs_.haveStatus && obs_.haveInfo && obs_.servoListening(); }, 120.0,
                 "vsr-servo's first status");
  }
  wallDesignated_ = Clock::now();  // the wall time of a run that designates nothing counts here
  return ok;
}

bool LaunchRun::designate() {
  obs_.poll();
  if (!obs_.truth.targetInImage) {
    fail("the scenario's target is not in the left image at the start (truth pixel " +
         formatFixedOr(obs_.truth.targetU, 1, "n/a") + ", " +
         formatFixedOr(obs_.truth.targetV, 1, "n/a") + ")");
    return false;
  }
  const robot::Designation d = tr::approachTarget(obs_.truth, id_);
  t0_ = obs_.truth.time;
  odometer0_ = obs_.truth.odometer;
  sum_.startTrueRange = obs_.truth.range;
  obs_.counting = true;
  obs_.designate(d);
  wallDesignated_ = Clock::now();
  sum_.setupTime = std::chrono::duration<double>(wallDesignated_ - wall0_).count();
  spdlog::info(
      "designated the target at ({:.1f}, {:.1f}) in the frame of t = {:.2f} s, true "
      "range {:.2f} m",
      d.u, d.v, d.time, obs_.truth.range);
  return true;
}

bool LaunchRun::redesignate(const robot::ServoStatus& s) {
  if (s.message.find("before this servo's first frame") == std::string::npos ||
      redesignations_ >= 5 || !obs_.truth.targetInImage) {
    return false;
  }
  // The servo got its first frame after the one clicked on (it came up as the world stepped):
  // click again on the current image, as an operator would.
  ++redesignations_;
  ++id_;
  const robot::Designation d = tr::approachTarget(obs_.truth, id_);
  obs_.designate(d);
  spdlog::info(
      "designation {} came before vsr-servo's first frame; designated again as {} "
      "in the frame of t = {:.2f} s",
      id_ - 1, id_, d.time);
  return true;
}

bool LaunchRun::designationEnded(const robot::ServoStatus& s, std::optional<double>& arrivedAt) {
  if (s.designationId == id_) {
    if (s.state == "arrived") {
      if (!arrivedAt) arrivedAt = s.time;
      if (s.time - *arrivedAt >= options_.settleTime - 1e-9) {
        sum_.endReason = "arrived: " + s.message;
        return true;
      }
    } else if (s.state == "aborted") {
      sum_.endReason = "aborted: " + s.message;
      return true;
    }
  } else if (s.message.find("designation " + std::to_string(id_) + " refused") !=
             std::string::npos) {
    if (!redesignate(s)) {
      sum_.endReason = "designation refused: " + s.message;
      return true;
    }
  }
  return false;
}

bool LaunchRun::outOfTime(const robot::ServoStatus& s) {
  if (s.time - t0_ >= plan_.maxTime) {
    robot::Designation c;
    c.id = id_ + 1;
    c.action = robot::DesignationAction::kCancel;
    c.time = s.time;
    obs_.designate(c);
    sum_.endReason =
        "time limit of the run: " + formatFixedOr(plan_.maxTime, 0, "n/a") + " simulated s";
    return true;
  }
  if (since(wallDesignated_) >= options_.timeout) {
    sum_.endReason =
        "timed out after " + formatFixedOr(options_.timeout, 0, "n/a") + " wall-clock s";
    return true;
  }
  return false;
}

void LaunchRun::waitForArrivalOrFailure() {
  report::ProgressOptions po;
  po.quiet = !options_.progress;
  report::Progress progress("approach " + plan_.scenario.name, 1000, po);
  const double toGo = std::max(0.1, sum_.startTrueRange - plan_.servo.drive.stopDistance);
  std::optional<double> arrivedAt;
  for (;;) {
    obs_.poll();
    if (obs_.haveTruth) {
      const double frac = std::clamp((sum_.startTrueRange - obs_.truth.range) / toGo, 0.0, 1.0);
      progress.update(static_cast<std::uint64_t>(std::lround(frac * 1000.0)));
    }
    if (interrupted()) break;
    const robot::ServoStatus& s = obs_.status;
    if (designationEnded(s, arrivedAt) || outOfTime(s)) break;
    sleepFor(0.005);
  }
  progress.update(1000);
  progress.finish();
}

void LaunchRun::measure() {
  obs_.poll();
  const control::ServoOptions& servo = plan_.servo;
  sum_.wallTime = std::chrono::duration<double>(Clock::now() - wallDesignated_).count();
  sum_.finalState = obs_.haveStatus ? obs_.status.state : "none";
  sum_.lastMessage = obs_.status.message;
  sum_.arrived = obs_.status.designationId == id_ && obs_.status.state == "arrived";
  if (obs_.haveTruth) {
    sum_.finalTrueRange = obs_.truth.range;
    sum_.finalGroundDistance = obs_.truth.groundDistance;
    sum_.distanceDriven = obs_.truth.odometer - odometer0_;
    sum_.simTime = obs_.truth.time - t0_;
    if (obs_.haveInfo) {
      sum_.fixationErrorPx = std::hypot(obs_.truth.targetU - (obs_.u0 + servo.gaze.offset.x),
                                        obs_.truth.targetV - (obs_.v0 + servo.gaze.offset.y));
    }
    sum_.trackingErrorPx =
        std::hypot(obs_.status.u - obs_.truth.targetU, obs_.status.v - obs_.truth.targetV);
  }
  sum_.finalEstimatedRange = obs_.status.range > 0.0 ? obs_.status.range : std::nan("");
  sum_.cycles = obs_.cycles;
  if (!options_.designate) sum_.wallTime = 0.0;
  sum_.loopRate = sum_.wallTime > 0.0 ? static_cast<double>(sum_.cycles) / sum_.wallTime : 0.0;
  sum_.realTimeFactor = sum_.wallTime > 0.0 ? sum_.simTime / sum_.wallTime : 0.0;
  sum_.reached = sum_.arrived && sum_.finalTrueRange < options_.goalRange && !sum_.failed;
  sum_.events = obs_.events;
}

void LaunchRun::keepRunning() {
  spdlog::info("the set keeps running: Ctrl-C (SIGINT) or SIGTERM ends it");
  while (!tr::stopRequested()) {
    if (auto e = children_.ended()) {
      fail(*e);
      break;
    }
    sleepFor(0.05);
  }
  if (!options_.designate && !sum_.failed) sum_.endReason = interruptedBySignal();
}

void LaunchRun::tearDown() {
  children_.teardown();
  sum_.processes = children_.records();
  for (const ProcessRecord& p : sum_.processes) {
    if (p.exitCode != 0 && !sum_.failed) {
      sum_.failed = true;
      sum_.endReason += "; " + p.name + " exited with code " + std::to_string(p.exitCode) +
                        " (log " + p.log.string() + ")";
    }
  }
  sum_.reached = sum_.reached && !sum_.failed;
}

}  // namespace vsr::launch
