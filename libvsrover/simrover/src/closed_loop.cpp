// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/simrover/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "plots.h"

#include "vsrover/control/control_yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/report/csv_writer.h"
#include "vsrover/report/files.h"
#include "vsrover/report/progress.h"
#include "vsrover/sim/map.h"
#include "vsrover/simrover/sim_calibration.h"
#include "vsrover/simrover/sim_devices.h"

namespace vsr::simrover {
namespace {

constexpr double kRad = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// JSON has no NaN: null instead.
nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

std::string fmt(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

// Recent history for judging loss causes.
struct Sample {
  double time = 0.0;
  double roll = 0.0;
  double pitch = 0.0;
  double trackError = 0.0;
  bool tracked = false;
};

// A human-readable report of the run (report.md beside the figures).
std::string markdownReport(const RunSummary& s, const sim::Scenario& scenario,
                           const RunOptions& o) {
  std::ostringstream m;
  m << "# " << s.scenario << " with the " << s.preset << " controller\n\n";
  if (!scenario.description.empty()) m << scenario.description << "\n\n";
  if (!scenario.paper.empty()) m << "The paper: " << scenario.paper << ".\n\n";
  m << "**" << (s.reached ? "Reached" : "Not reached") << "**: " << s.finalState << " after "
    << fmt(s.simTime, 1) << " s of simulated time (" << fmt(s.wallTime, 1)
    << " s of computing).\n\n";
  m << "| measure | value | goal |\n| --- | --- | --- |\n";
  m << "| final true range (cameras to the designated point) | " << fmt(s.finalTrueRange)
    << " m | < " << fmt(o.goalRange, 1) << " m |\n";
  m << "| final estimated range | " << fmt(s.finalEstimatedRange) << " m | |\n";
  m << "| final fixation error (designated point vs image centre) | " << fmt(s.fixationErrorPx, 1)
    << " px = " << fmt(s.fixationError128) << " px at 128x120 | < " << fmt(o.goalFixationPx, 0)
    << " px at 128x120 |\n";
  m << "| tracker error at the end (tracked vs true pixel) | " << fmt(s.trackingErrorPx, 1)
    << " px | |\n";
  m << "| range at designation: true / estimated | " << fmt(s.startRange) << " / "
    << fmt(s.designationRange) << " m | |\n";
  m << "| distance driven | " << fmt(s.distanceDriven) << " m | |\n";
  m << "| mean speed while approaching | " << fmt(s.meanSpeed * 100.0, 1) << " cm/s | |\n";
  m << "| largest chassis roll / pitch | " << fmt(s.maxRollDeg, 1) << " / " << fmt(s.maxPitchDeg, 1)
    << " deg | |\n";
  m << "| target losses / re-acquisitions | " << s.losses << " / " << s.reacquisitions << " | |\n";
  m << "| stereo range measurements (failed) | " << s.rangeMeasurements << " (" << s.rangeFailures
    << ") | |\n\n";
  if (!s.lossEvents.empty()) {
    m << "## Losses\n\n| time (s) | true range (m) | cause (from ground truth) | re-acquired |\n"
      << "| --- | --- | --- | --- |\n";
    for (const LossEvent& e : s.lossEvents) {
      m << "| " << fmt(e.time, 1) << " | " << fmt(e.trueRange) << " | " << e.cause << " | "
        << (e.reacquired ? "yes" : "no") << " |\n";
    }
    m << "\n";
  }
  m << "## State transitions\n\n| time (s) | from | to | reason |\n| --- | --- | --- | --- |\n";
  for (const control::Transition& t : s.transitions) {
    m << "| " << fmt(t.time, 1) << " | " << control::supervisorStateName(t.from) << " | "
      << control::supervisorStateName(t.to) << " | " << t.reason << " |\n";
  }
  if (o.plots) {
    m << "\n## Figures\n\n"
      << "Path over the scene map (the paper's Figure 9):\n\n![trajectory](trajectory.png)\n\n"
      << "Correlation peak per iteration (Figure 8):\n\n![correlation](correlation.png)\n\n"
      << "Estimated vs true range (Figure 7):\n\n![range](range.png)\n\n"
      << "Peak location in the image during the motion (Figure 10):\n\n![image "
         "track](image_track.png)\n\n"
      << "Commands and head angles:\n\n![commands](commands.png)\n";
  }
  m << "\nFiles: `summary.json` (this, as numbers), `telemetry.csv` (every control cycle), "
       "`options.yaml` (the controller options), `calibration.yaml` (the stereo calibration).\n";
  return m.str();
}

}  // namespace

nlohmann::json RunSummary::toJson() const {
  nlohmann::json tr = nlohmann::json::array();
  for (const control::Transition& t : transitions) {
    tr.push_back({{"time_s", t.time},
                  {"cycle", t.cycle},
                  {"from", control::supervisorStateName(t.from)},
                  {"to", control::supervisorStateName(t.to)},
                  {"reason", t.reason}});
  }
  nlohmann::json events = nlohmann::json::array();
  for (const LossEvent& l : lossEvents) {
    events.push_back({{"time_s", l.time},
                      {"true_range_m", l.trueRange},
                      {"cause", l.cause},
                      {"roll_change_deg", l.rollChangeDeg},
                      {"pitch_change_deg", l.pitchChangeDeg},
                      {"track_error_px", l.trackErrorPx},
                      {"reacquired", l.reacquired}});
  }
  return {{"scenario", scenario},
          {"preset", preset},
          {"reached", reached},
          {"arrived", arrived},
          {"within_range", withinRange},
          {"fixated", fixated},
          {"final_state", finalState},
          {"end_reason", endReason},
          {"start_true_range_m", num(startRange)},
          {"designation_range_m", num(designationRange)},
          {"final_true_range_m", num(finalTrueRange)},
          {"final_estimated_range_m", num(finalEstimatedRange)},
          {"final_ground_distance_m", num(finalGroundDistance)},
          {"fixation_error_px", num(fixationErrorPx)},
          {"fixation_error_px_128x120", num(fixationError128)},
          {"tracking_error_px", num(trackingErrorPx)},
          {"max_tracking_error_px", num(maxTrackingErrorPx)},
          {"distance_driven_m", distanceDriven},
          {"sim_time_s", simTime},
          {"drive_time_s", driveTime},
          {"mean_speed_mps", num(meanSpeed)},
          {"wall_time_s", wallTime},
          {"max_roll_deg", maxRollDeg},
          {"max_pitch_deg", maxPitchDeg},
          {"cycles", cycles},
          {"losses", losses},
          {"loss_events", events},
          {"reacquisitions", reacquisitions},
          {"range_measurements", rangeMeasurements},
          {"range_failures", rangeFailures},
          {"transitions", tr}};
}

std::string RunSummary::briefReport() const {
  std::ostringstream s;
  s << scenario << " (" << preset << "): " << (reached ? "REACHED" : "NOT REACHED") << ", "
    << finalState << " after " << fmt(simTime, 1) << " s, " << fmt(distanceDriven) << " m driven ("
    << fmt(meanSpeed * 100.0, 1) << " cm/s)\n"
    << "  final range " << fmt(finalTrueRange) << " m true, " << fmt(finalEstimatedRange)
    << " m estimated\n"
    << "  fixation error " << fmt(fixationErrorPx, 1) << " px (" << fmt(fixationError128, 2)
    << " px at 128x120), tracker error " << fmt(trackingErrorPx, 1) << " px\n"
    << "  losses " << losses << ", re-acquisitions " << reacquisitions << ", transitions "
    << transitions.size();
  if (!endReason.empty()) s << "\n  end: " << endReason;
  return s.str();
}

RunSummary runClosedLoop(const sim::Scenario& scenario, const RunOptions& options,
                         std::vector<TelemetryRow>* telemetry) {
  const auto wall0 = std::chrono::steady_clock::now();
  options.servo.validate();
  if (!(options.settleTime >= 0.0)) {
    throw InvalidArgument("settle time " + fmt(options.settleTime) + " s must be >= 0");
  }
  const double maxTime = options.maxTime > 0.0 ? options.maxTime : scenario.route.maxTime;

  sim::Simulator sim(scenario);
  SimRobot robot(sim, options.attitudeSensor);
  const StereoCalibration calibration =
      options.calibration
          ? *options.calibration
          : calibrateSimCameras(scenario.sim, scenario.dataPath, options.servo.range, scenario.seed)
                .calibration;
  control::VisualServo servo(robot.devices(), calibration, options.servo);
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

  std::deque<Sample> recent;
  control::SupervisorState prevState = servo.state();
  double arrivedAt = -1.0;
  bool hidden = false;
  const int target = sim.targetFeature();
  std::string endReason;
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

    TelemetryRow r;
    r.time = t.time;
    r.cycle = rec.cycle;
    r.state = control::supervisorStateName(rec.state);
    r.x = t.chassis.x;
    r.y = t.chassis.y;
    r.z = t.chassis.z;
    r.yawDeg = t.chassis.yaw * kRad;
    r.pitchDeg = t.chassis.pitch * kRad;
    r.rollDeg = t.chassis.roll * kRad;
    r.panDeg = t.pan * kRad;
    r.tiltDeg = t.tilt * kRad;
    r.trackState = trackStateName(rec.track.state);
    r.trackLevel = trackLevelName(rec.track.level);
    r.score = rec.track.score;
    r.refreshed = rec.track.refreshed;
    r.anchored = rec.track.anchored;
    r.bankSearched = rec.track.bankSearched;
    r.wholeImageSearched = rec.track.wholeImageSearched;
    r.scale = rec.track.scale;
    r.trackRollDeg = rec.track.rollDeg;
    r.rollHintDeg = rec.rollHintDeg;
    r.hintU = rec.motionHint.x;
    r.hintV = rec.motionHint.y;
    r.trackU = rec.track.position.x;
    r.trackV = rec.track.position.y;
    r.trueU = t.left.pixel.x;
    r.trueV = t.left.pixel.y;
    r.visible = t.left.inImage && t.left.inFront && t.left.visible.value_or(true);
    r.trackErrorPx = std::hypot(r.trackU - r.trueU, r.trackV - r.trueV);
    r.fixationErrorPx = std::hypot(r.trueU - desired.x, r.trueV - desired.y);
    r.rangeMeasured = rec.rangeMeasured;
    r.rangeStatus = rec.rangeStatus.substr(0, rec.rangeStatus.find(':'));
    r.rangeMeasuredM = rec.rangeValid ? rec.rangeMeasuredM : kNaN;
    r.rangeUsed = rec.range;
    r.rangeSigma = rec.rangeSigma;
    r.tiltRange = rec.tiltRange;
    r.trueRange = t.range;
    r.vCmd = rec.sent.v;
    r.wCmd = rec.sent.w;
    r.panRateCmd = rec.sent.panRate;
    r.tiltRateCmd = rec.sent.tiltRate;
    r.v = t.drive.v;
    r.w = t.drive.w;
    r.odometer = t.odometer;
    r.limited = rec.limited.describe();
    path.emplace_back(t.chassis.x, t.chassis.y);

    const bool tracked = rec.track.state == TrackState::kTracking;
    if (tracked) sum.maxTrackingErrorPx = std::max(sum.maxTrackingErrorPx, r.trackErrorPx);
    sum.maxRollDeg = std::max(sum.maxRollDeg, std::abs(r.rollDeg));
    sum.maxPitchDeg = std::max(sum.maxPitchDeg, std::abs(r.pitchDeg));
    if (rec.state == control::SupervisorState::kApproaching) sum.driveTime += period;

    // Loss causes, from the ground truth of the last two seconds.
    if (rec.state == control::SupervisorState::kLost &&
        prevState != control::SupervisorState::kLost) {
      LossEvent e;
      e.time = t.time;
      e.trueRange = t.range;
      double rmin = r.rollDeg, rmax = r.rollDeg, pmin = r.pitchDeg, pmax = r.pitchDeg;
      double before = 0.0;
      for (const Sample& s : recent) {
        rmin = std::min(rmin, s.roll);
        rmax = std::max(rmax, s.roll);
        pmin = std::min(pmin, s.pitch);
        pmax = std::max(pmax, s.pitch);
      }
      for (auto it = recent.rbegin(); it != recent.rend(); ++it) {
        if (it->tracked) {
          before = it->trackError;
          break;
        }
      }
      e.rollChangeDeg = rmax - rmin;
      e.pitchChangeDeg = pmax - pmin;
      e.trackErrorPx = before;
      if (hidden) {
        e.cause = "target hidden (drill)";
      } else if (before > 16.0) {
        e.cause = "false match";  // the tracker had left the target before it was lost
      } else if (!t.left.inImage || !t.left.inFront) {
        e.cause = "out of view";
      } else if (!t.left.visible.value_or(true)) {
        e.cause = "occluded";
      } else if (e.rollChangeDeg > 1.0 || e.pitchChangeDeg > 1.5) {
        e.cause = "chassis jolt";
      } else {
        e.cause = "correlation decay";
      }
      sum.lossEvents.push_back(e);
    }
    if (rec.state == control::SupervisorState::kReacquired &&
        prevState != control::SupervisorState::kReacquired && !sum.lossEvents.empty()) {
      sum.lossEvents.back().reacquired = true;
    }
    recent.push_back(
        Sample{t.time, r.rollDeg, r.pitchDeg, r.trackErrorPx,
               rec.track.state == TrackState::kTracking || rec.track.state == TrackState::kWeak});
    while (!recent.empty() && recent.front().time < t.time - 2.0) recent.pop_front();
    prevState = rec.state;
    rows.push_back(std::move(r));

    if (std::isfinite(rec.range)) {
      const double done = std::clamp((t0.range - rec.range) / toGo, 0.0, 1.0);
      progress.update(static_cast<std::uint64_t>(std::lround(done * 1000.0)));
    }
    if (servo.state() == control::SupervisorState::kArrived && arrivedAt < 0.0) arrivedAt = now;
    if (servo.state() == control::SupervisorState::kAborted) break;
    if (arrivedAt >= 0.0 && now - arrivedAt >= options.settleTime - 1e-9) break;
    if (now - tStart >= maxTime) {
      servo.abort("time limit of the run: " + fmt(maxTime, 0) + " s");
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
  sum.meanSpeed = sum.driveTime > 0.0 ? sum.distanceDriven / sum.driveTime : kNaN;
  sum.cycles = static_cast<long>(rows.size());
  sum.losses = servo.losses();
  sum.reacquisitions = servo.reacquisitions();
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
    const std::filesystem::path& out = options.out;
    std::filesystem::create_directories(out);
    report::writeTextFile(out / "summary.json", sum.toJson().dump(2) + "\n");
    report::CsvWriter csv(out / "telemetry.csv",
                          {"t_s",
                           "cycle",
                           "state",
                           "x_m",
                           "y_m",
                           "z_m",
                           "yaw_deg",
                           "pitch_deg",
                           "roll_deg",
                           "pan_deg",
                           "tilt_deg",
                           "track_state",
                           "track_level",
                           "score",
                           "refreshed",
                           "anchored",
                           "bank_search",
                           "whole_image_search",
                           "scale",
                           "track_roll_deg",
                           "roll_hint_deg",
                           "hint_u",
                           "hint_v",
                           "track_u",
                           "track_v",
                           "true_u",
                           "true_v",
                           "visible",
                           "track_error_px",
                           "fixation_error_px",
                           "range_measured",
                           "range_status",
                           "range_measured_m",
                           "range_used_m",
                           "range_sigma_m",
                           "tilt_range_m",
                           "true_range_m",
                           "v_cmd",
                           "w_cmd",
                           "pan_rate_cmd",
                           "tilt_rate_cmd",
                           "v",
                           "w",
                           "odometer_m",
                           "limited"},
                          report::CsvOptions{.decimals = 5, .flushEachRow = false});
    for (const TelemetryRow& r : rows) {
      csv.row(r.time, r.cycle, r.state, r.x, r.y, r.z, r.yawDeg, r.pitchDeg, r.rollDeg, r.panDeg,
              r.tiltDeg, r.trackState, r.trackLevel, r.score, r.refreshed ? 1 : 0,
              r.anchored ? 1 : 0, r.bankSearched ? 1 : 0, r.wholeImageSearched ? 1 : 0, r.scale,
              r.trackRollDeg, r.rollHintDeg, r.hintU, r.hintV, r.trackU, r.trackV, r.trueU, r.trueV,
              r.visible ? 1 : 0, r.trackErrorPx, r.fixationErrorPx, r.rangeMeasured ? 1 : 0,
              r.rangeStatus, r.rangeMeasuredM, r.rangeUsed, r.rangeSigma, r.tiltRange, r.trueRange,
              r.vCmd, r.wCmd, r.panRateCmd, r.tiltRateCmd, r.v, r.w, r.odometer, r.limited);
    }
    csv.close();
    YAML::Emitter yo;
    config::write(yo, options.servo);
    report::writeTextFile(out / "options.yaml", "# vsr-sim run: controller options (preset " +
                                                    options.preset + ")\n" + yo.c_str() + "\n");
    report::writeTextFile(out / "calibration.yaml", calibration.toYaml());
    report::writeTextFile(out / "report.md", markdownReport(sum, scenario, options));
    if (options.plots) {
      const sim::ChassisState end = sim.truth().chassis;
      PlotContext ctx{scenario.name + " (" + options.preset + ")",
                      desired,
                      robot.camera.model().width,
                      robot.camera.model().height,
                      options.servo.track.accept.minScore,
                      options.servo.track.accept.weakScore,
                      options.servo.drive.stopDistance};
      writePlots(out, ctx, rows,
                 sim::renderMap(sim.world(), path, start, end, sim.base().options(), sim.target(),
                                sim.targetFeature()));
    }
  }
  if (telemetry != nullptr) *telemetry = std::move(rows);
  return sum;
}

}  // namespace vsr::simrover
