// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/simrover/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "loss_causes.h"
#include "plots.h"
#include "run_outputs.h"
#include "telemetry_rows.h"

#include "vsrover/control/fresh_frame_camera.h"
#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/report/progress.h"
#include "vsrover/sim/map.h"
#include "vsrover/simrover/sim_calibration.h"
#include "vsrover/simrover/sim_devices.h"

namespace vsr::simrover {

namespace {

// Throws unless lo <= v <= hi (so never for NaN).
void requireWithin(const char* field, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi)) {
    throw InvalidArgument(std::string("run option ") + field + " = " + formatNumber(v) + unit +
                          " is outside " + formatNumber(lo) + " .. " + formatNumber(hi) + unit);
  }
}

}  // namespace

void RunOptions::validate() const {
  // A simulated million seconds is eleven days of driving: beyond it a value is a typo.
  constexpr double kMaxTime = 1e6;
  requireWithin("max_time", maxTime, 0.0, kMaxTime, " s");
  requireWithin("settle_time", settleTime, 0.0, 1e4, " s");
  requireWithin("goal_range", goalRange, 1e-3, 1e3, " m");
  requireWithin("goal_fixation_px", goalFixationPx, 1e-3, 1e3, " px");
  requireWithin("hide_target_at", hideTargetAt, 0.0, kMaxTime, " s");
  requireWithin("hide_target_for", hideTargetFor, 0.0, kMaxTime, " s");
  servo.validate();
}

RunSummary runClosedLoop(const sim::Scenario& scenario, const RunOptions& options,
                         std::vector<TelemetryRow>* telemetry) {
  const auto wall0 = std::chrono::steady_clock::now();
  options.validate();
  const double maxTime = options.maxTime > 0.0 ? options.maxTime : scenario.route.maxTime;

  sim::Simulator sim(scenario);
  SimRobot robot(sim, options.attitudeSensor);
  const StereoCalibration calibration =
      options.calibration
          ? *options.calibration
          : calibrateSimCameras(scenario.sim, scenario.dataPath, options.servo.range, scenario.seed)
                .calibration;
  // The camera path of vsr-servo: frames through the stale-frame filter (none is stale here).
  control::FreshFrameCamera camera(robot.camera, robot.clock);
  robot::Devices devices = robot.devices();
  devices.camera = &camera;
  control::VisualServo servo(devices, calibration, options.servo);
  const double period = options.servo.period;

  RunSummary sum;
  sum.scenario = scenario.name;
  sum.preset = options.preset;
  std::vector<TelemetryRow> rows;
  std::vector<Eigen::Vector2d> path;
  const sim::ChassisState start = sim.truth().chassis;
  const Point2d desired = servo.desiredPixel();
  const double sx = 128.0 / robot.camera.model().width;
  const double sy = 120.0 / robot.camera.model().height;

  // The operator's click: the designated point where it appears in the first frame.
  servo.cycle();
  const sim::Truth t0 = robot.camera.lastTruth();
  sum.startRange = t0.range;
  const bool accepted = servo.designate(t0.left.pixel);
  sum.designationRange = servo.designationRange();
  servo.approach();
  const double tStart = sim.time();

  report::ProgressOptions po;
  po.quiet = !options.progress;
  report::Progress progress("driving " + scenario.name, 1000, po);
  const double toGo = std::max(0.1, t0.range - options.servo.drive.stopDistance);

  LossRecorder losses(servo.state());
  double arrivedAt = -1.0;
  bool hidden = false;
  const int target = sim.targetFeature();
  while (accepted) {
    robot.step(period);
    const double now = sim.time();
    if (options.hideTargetFor > 0.0) {
      const bool hide =
          now >= options.hideTargetAt && now < options.hideTargetAt + options.hideTargetFor;
      if (hide != hidden) {
        sim.world().setFeatureVisible(target, !hide);
        hidden = hide;
      }
    }
    const control::CycleRecord& rec = servo.cycle();
    const sim::Truth& t = robot.camera.lastTruth();
    TelemetryRow r = telemetryRow(rec, t, desired);
    path.emplace_back(t.chassis.x, t.chassis.y);

    if (rec.track.state == TrackState::kTracking) {
      sum.maxTrackingErrorPx = std::max(sum.maxTrackingErrorPx, r.trackErrorPx);
    }
    sum.maxRollDeg = std::max(sum.maxRollDeg, std::abs(r.rollDeg));
    sum.maxPitchDeg = std::max(sum.maxPitchDeg, std::abs(r.pitchDeg));
    if (rec.state == control::SupervisorState::kApproaching) sum.driveTime += period;
    losses.update(rec, r, t, hidden);
    rows.push_back(std::move(r));

    if (std::isfinite(rec.range)) {
      const double done = std::clamp((t0.range - rec.range) / toGo, 0.0, 1.0);
      progress.update(static_cast<std::uint64_t>(std::lround(done * 1000.0)));
    }
    if (servo.state() == control::SupervisorState::kArrived && arrivedAt < 0.0) arrivedAt = now;
    if (servo.state() == control::SupervisorState::kAborted) break;
    if (arrivedAt >= 0.0 && now - arrivedAt >= options.settleTime - 1e-9) break;
    if (now - tStart >= maxTime) {
      servo.abort("time limit of the run: " + formatFixedOr(maxTime, 0, "n/a") + " s");
      break;
    }
  }
  progress.update(1000);
  progress.finish();

  const sim::Truth& tf = robot.camera.lastTruth();
  sum.finalState = control::supervisorStateName(servo.state());
  sum.transitions = servo.transitions();
  sum.endReason = sum.transitions.empty() ? "" : sum.transitions.back().reason;
  sum.arrived = servo.state() == control::SupervisorState::kArrived;
  sum.finalTrueRange = tf.range;
  sum.finalGroundDistance = tf.groundDistance;
  sum.finalEstimatedRange = servo.last().range;
  const double fx = tf.left.pixel.x - desired.x;
  const double fy = tf.left.pixel.y - desired.y;
  sum.fixationErrorPx = std::hypot(fx, fy);
  sum.fixationError128 = std::hypot(fx * sx, fy * sy);
  const Point2d p = servo.last().track.position;
  sum.trackingErrorPx = std::hypot(p.x - tf.left.pixel.x, p.y - tf.left.pixel.y);
  sum.withinRange = tf.range < options.goalRange;
  sum.fixated = sum.fixationError128 < options.goalFixationPx;
  sum.reached = sum.arrived && sum.withinRange && sum.fixated;
  sum.distanceDriven = tf.odometer;
  sum.simTime = sim.time() - tStart;
  sum.meanSpeed = sum.driveTime > 0.0 ? sum.distanceDriven / sum.driveTime
                                      : std::numeric_limits<double>::quiet_NaN();
  sum.cycles = static_cast<long>(rows.size());
  sum.losses = servo.losses();
  sum.reacquisitions = servo.reacquisitions();
  sum.lossEvents = losses.events();
  for (const TelemetryRow& r : rows) {
    if (!r.rangeMeasured) continue;
    if (std::isfinite(r.rangeMeasuredM)) {
      ++sum.rangeMeasurements;
    } else {
      ++sum.rangeFailures;
    }
  }
  sum.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  if (!options.out.empty()) {
    const PlotContext plot{scenario.name + " (" + options.preset + ")",
                           desired,
                           robot.camera.model().width,
                           robot.camera.model().height,
                           options.servo.track.accept.minScore,
                           options.servo.track.accept.weakScore,
                           options.servo.drive.stopDistance};
    writeRunOutputs(RunRecord{scenario, options, calibration, sum, rows}, plot, [&] {
      return sim::renderMap(sim.world(), path, start, sim.truth().chassis, sim.base().options(),
                            sim.target(), sim.targetFeature());
    });
  }
  if (telemetry != nullptr) *telemetry = std::move(rows);
  return sum;
}

}  // namespace vsr::simrover
