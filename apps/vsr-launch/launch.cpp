// SPDX-License-Identifier: GPL-2.0-or-later
#include "launch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <functional>
#include <optional>
#include <sstream>
#include <thread>

#include <spdlog/spdlog.h>

#include "vsrover/control/control_yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/report/files.h"
#include "vsrover/report/progress.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/sim_calibration.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/process.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"

namespace vsr::launch {
namespace {

namespace fs = std::filesystem;
namespace tr = vsr::transport;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
void sleepFor(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

std::string fmt(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

std::string joinNs(const std::string& ns, const std::string& child) {
  return ns.empty() ? child : ns + "/" + child;
}

// The child processes, ended by pid in reverse start order (the controller first).
class Children {
 public:
  Children(fs::path logDir, const LaunchOptions& o) : logDir_(std::move(logDir)), options_(o) {}
  ~Children() { teardown(); }
  Children(const Children&) = delete;
  Children& operator=(const Children&) = delete;

  void start(const std::string& name, std::vector<std::string> args) {
    if (options_.domain >= 0) {
      args.push_back("--domain");
      args.push_back(std::to_string(options_.domain));
    }
    args.push_back("--log-level");
    args.push_back(options_.logLevel);
    ProcessRecord r;
    r.name = name;
    r.log = logDir_ / (name + ".log");
    r.out = logDir_ / (name + ".stdout");
    tr::SpawnOptions so;
    so.args = std::move(args);
    so.stderrFile = r.log;
    so.stdoutFile = r.out;
    tr::Subprocess p = tr::Subprocess::spawn(tr::findProgram(options_.binDir, name), so);
    r.pid = p.pid();
    spdlog::info("started {} (pid {}), log {}", name, r.pid, r.log.string());
    records_.push_back(r);
    procs_.push_back(std::move(p));
  }

  /// The first child that ended on its own: "<name> (pid N) exited with code C".
  std::optional<std::string> ended() {
    for (std::size_t i = 0; i < procs_.size(); ++i) {
      if (!procs_[i].running()) {
        records_[i].exitCode = procs_[i].exitCode().value_or(-1);
        return records_[i].name + " (pid " + std::to_string(records_[i].pid) +
               ") exited with code " + std::to_string(records_[i].exitCode) + " (log " +
               records_[i].log.string() + ")";
      }
    }
    return std::nullopt;
  }

  void teardown() {
    for (std::size_t k = procs_.size(); k-- > 0;) {
      if (procs_[k].running()) {
        records_[k].exitCode = procs_[k].terminate(5.0);
        spdlog::info("{} (pid {}) ended: exit code {}", records_[k].name, records_[k].pid,
                     records_[k].exitCode);
      } else if (procs_[k].exitCode()) {
        records_[k].exitCode = *procs_[k].exitCode();
      }
    }
  }

  [[nodiscard]] const std::vector<ProcessRecord>& records() const { return records_; }

 private:
  fs::path logDir_;
  const LaunchOptions& options_;
  std::vector<ProcessRecord> records_;
  std::vector<tr::Subprocess> procs_;
};

// What the launcher watches: the world's truth, the servo's status, the left camera info.
class Observer {
 public:
  Observer(const tr::Participant& p, const std::string& ns, const std::string& worldNs)
      : truthTopic_(p, tr::topicName(worldNs, tr::topic::kTruth)),
        statusTopic_(p, tr::topicName(ns, tr::topic::kServoStatus)),
        infoTopic_(p, tr::topicName(ns, tr::topic::kLeftInfo)),
        designationTopic_(p, tr::topicName(ns, tr::topic::kDesignation)),
        truth_(p, truthTopic_, tr::stateQos()),
        status_(p, statusTopic_, tr::stateQos(256)),
        info_(p, infoTopic_, tr::latchedQos()),
        designations_(p, designationTopic_, tr::latchedQos()) {}

  void poll() {
    truth_.take([&](const tr::SimTruthMsg& m, const tr::SampleMeta&) {
      truth = tr::fromMessage(m);
      haveTruth = true;
    });
    status_.take([&](const tr::ServoStatusMsg& m, const tr::SampleMeta&) {
      const robot::ServoStatus s = tr::fromMessage(m);
      if (s.time > lastStamp_) {
        lastStamp_ = s.time;
        if (counting) ++cycles;
      }
      if (s.message != status.message || !haveStatus) {
        events.push_back("t = " + fmt(s.time, 1) + " s [" + s.state + "] " + s.message);
      }
      status = s;
      haveStatus = true;
    });
    info_.take([&](const tr::CameraInfoMsg& m, const tr::SampleMeta&) {
      u0 = m.k[2];
      v0 = m.k[5];
      haveInfo = true;
    });
  }

  void designate(const robot::Designation& d) {
    tr::Owned<tr::DesignationMsg> m;
    tr::toMessage(d, m);
    designations_.write(*m);
  }
  [[nodiscard]] bool servoListening() const { return designations_.matched().current > 0; }

  tr::SimTruth truth;
  bool haveTruth = false;
  robot::ServoStatus status;
  bool haveStatus = false;
  bool counting = false;
  long cycles = 0;
  std::vector<std::string> events;
  double u0 = 0.0, v0 = 0.0;
  bool haveInfo = false;

 private:
  tr::Topic<tr::SimTruthMsg> truthTopic_;
  tr::Topic<tr::ServoStatusMsg> statusTopic_;
  tr::Topic<tr::CameraInfoMsg> infoTopic_;
  tr::Topic<tr::DesignationMsg> designationTopic_;
  tr::Reader<tr::SimTruthMsg> truth_;
  tr::Reader<tr::ServoStatusMsg> status_;
  tr::Reader<tr::CameraInfoMsg> info_;
  tr::Writer<tr::DesignationMsg> designations_;
  double lastStamp_ = -1e300;
};

}  // namespace

void LaunchOptions::validate() const {
  if (scenario.empty()) throw InvalidArgument("vsr-launch: a scenario file is required");
  if (out.empty()) throw InvalidArgument("vsr-launch: an output folder is required");
  if (preset != "default" && preset != "paper") {
    throw InvalidArgument("vsr-launch: preset '" + preset + "' is not default or paper");
  }
  if (!(timeScale > 0.0 && timeScale <= 100.0)) {
    throw InvalidArgument("vsr-launch: time scale " + fmt(timeScale) + " must be in (0, 100]");
  }
  if (!(lockstepTimeout >= 0.01 && lockstepTimeout <= 10.0)) {
    throw InvalidArgument("vsr-launch: lockstep timeout " + fmt(lockstepTimeout, 3) +
                          " s must be in 0.01 .. 10 s");
  }
  if (!(maxTime >= 0.0))
    throw InvalidArgument("vsr-launch: max time " + fmt(maxTime) + " s must be >= 0");
  if (!(timeout > 0.0))
    throw InvalidArgument("vsr-launch: timeout " + fmt(timeout) + " s must be > 0");
  if (!(settleTime >= 0.0))
    throw InvalidArgument("vsr-launch: settle time " + fmt(settleTime) + " s must be >= 0");
  if (!(goalRange > 0.0))
    throw InvalidArgument("vsr-launch: goal range " + fmt(goalRange) + " m must be > 0");
  if (domain < -1 || domain > 232) {
    throw InvalidArgument("vsr-launch: domain " + std::to_string(domain) + " is outside 0 .. 232");
  }
  tr::validateNamespace(ns);
}

nlohmann::json LaunchSummary::toJson() const {
  nlohmann::json procs = nlohmann::json::array();
  for (const ProcessRecord& p : processes) {
    procs.push_back({{"name", p.name},
                     {"pid", p.pid},
                     {"log", p.log.string()},
                     {"stdout", p.out.string()},
                     {"exit_code", p.exitCode}});
  }
  return {{"scenario", scenario},
          {"preset", preset},
          {"time_mode", timeMode},
          {"reached", reached},
          {"arrived", arrived},
          {"failed", failed},
          {"final_state", finalState},
          {"end_reason", endReason},
          {"last_message", lastMessage},
          {"start_true_range_m", num(startTrueRange)},
          {"final_true_range_m", num(finalTrueRange)},
          {"final_estimated_range_m", num(finalEstimatedRange)},
          {"final_ground_distance_m", num(finalGroundDistance)},
          {"distance_driven_m", num(distanceDriven)},
          {"fixation_error_px", num(fixationErrorPx)},
          {"tracking_error_px", num(trackingErrorPx)},
          {"sim_time_s", num(simTime)},
          {"wall_time_s", num(wallTime)},
          {"setup_time_s", num(setupTime)},
          {"cycles", cycles},
          {"loop_rate_hz", num(loopRate)},
          {"real_time_factor", num(realTimeFactor)},
          {"events", events},
          {"processes", procs}};
}

std::string LaunchSummary::briefReport() const {
  std::ostringstream s;
  s << scenario << " (" << preset << ", " << timeMode
    << ", across processes): " << (reached ? "REACHED" : "NOT REACHED") << ", " << finalState
    << " after " << fmt(simTime, 1) << " s simulated, " << fmt(distanceDriven) << " m driven\n"
    << "  final range " << fmt(finalTrueRange) << " m true, " << fmt(finalEstimatedRange)
    << " m estimated; fixation error " << fmt(fixationErrorPx, 1) << " px, tracker error "
    << fmt(trackingErrorPx, 1) << " px\n"
    << "  " << cycles << " control cycles in " << fmt(wallTime, 1) << " s wall ("
    << fmt(loopRate, 1) << " cycles/s, " << fmt(realTimeFactor, 2) << "x real time; setup "
    << fmt(setupTime, 1) << " s)\n"
    << "  end: " << endReason;
  for (const ProcessRecord& p : processes) {
    s << "\n  " << p.name << " pid " << p.pid << " exit " << p.exitCode << "  log "
      << p.log.string();
  }
  return s.str();
}

LaunchSummary runLaunch(const LaunchOptions& options) {
  options.validate();
  const auto wall0 = Clock::now();
  const sim::Scenario scenario = sim::loadScenario(options.scenario);
  control::ServoOptions servo = control::ServoOptions::preset(options.preset);
  if (!options.config.empty()) {
    const config::Node root = config::loadFile(options.config);
    config::read(root.isMap() && root.has("control") ? root.child("control") : root, servo);
  }
  const double period = servo.period;
  const double maxTime = options.maxTime > 0.0 ? options.maxTime : scenario.route.maxTime;

  LaunchSummary sum;
  sum.scenario = scenario.name;
  sum.preset =
      options.preset + (options.config.empty() ? "" : "+" + options.config.filename().string());
  sum.timeMode =
      options.time == TimeMode::kLockstep ? "lockstep" : "realtime x" + fmt(options.timeScale, 2);

  const fs::path out = options.out;
  const fs::path logDir = out / "logs";
  fs::create_directories(logDir);

  // Calibration (as vsr-sim run makes it for itself), unless given.
  fs::path calib = options.calib;
  if (calib.empty()) {
    calib = out / "calibration.yaml";
    spdlog::info("calibrating the scenario's cameras for the controller's range correlator");
    simrover::calibrateSimCameras(scenario.sim, scenario.dataPath, servo.range, scenario.seed,
                                  out / "calibration-capture")
        .calibration.save(calib);
    spdlog::info("calibration written to {}", calib.string());
  } else {
    (void)StereoCalibration::load(calib);  // fail early on a bad file
  }

  const std::string worldNs = joinNs(options.ns, "sim");
  std::vector<std::string> deviceConfig;
  if (options.time == TimeMode::kLockstep) {
    // Lockstep waits for the devices' states to show the new time before each frame: publish
    // them often (vsrover/simrover/lockstep.h).
    const fs::path devices = out / "devices.yaml";
    report::writeTextFile(devices,
                          "# vsr-launch (lockstep): device state periods\n"
                          "drive: {state_period: 0.005}\npantilt: {state_period: 0.005}\n");
    deviceConfig = {"--config", devices.string()};
  }

  tr::DomainOptions domain;
  domain.domainId = options.domain;
  tr::Participant participant(domain);
  Observer obs(participant, options.ns, worldNs);
  Children children(logDir, options);

  auto fail = [&](const std::string& why) {
    sum.failed = true;
    sum.endReason = why;
    spdlog::error("{}", why);
  };
  // Waits for pred while watching the children and signals; false (and the reason) otherwise.
  auto waitFor = [&](const std::function<bool()>& pred, double timeout, const std::string& what) {
    const auto t0 = Clock::now();
    while (since(t0) < timeout) {
      obs.poll();
      if (pred()) return true;
      if (tr::stopRequested()) {
        sum.endReason = "interrupted by signal " + std::to_string(tr::stopSignal());
        return false;
      }
      if (auto e = children.ended()) {
        fail(*e);
        return false;
      }
      sleepFor(0.01);
    }
    fail("timed out after " + fmt(timeout, 0) + " s waiting for " + what);
    return false;
  };

  std::vector<std::string> worldArgs{options.scenario.string(), "--namespace", worldNs,
                                     "--public-namespace",      options.ns,    "--camera-rate",
                                     fmt(1.0 / period, 6)};
  if (options.time == TimeMode::kLockstep) {
    worldArgs.insert(worldArgs.end(),
                     {"--lockstep", "--lockstep-timeout", fmt(options.lockstepTimeout, 3)});
  } else {
    worldArgs.insert(worldArgs.end(), {"--time-scale", fmt(options.timeScale, 6)});
  }
  std::vector<std::string> backend{"--backend", "world",       "--world-namespace",
                                   worldNs,     "--namespace", options.ns};
  std::vector<std::string> servoArgs{"--calib",        calib.string(), "--preset", options.preset,
                                     "--use-sim-time", "--namespace",  options.ns};
  if (!options.config.empty())
    servoArgs.insert(servoArgs.end(), {"--config", options.config.string()});
  if (options.maxDesignationAge >= 0.0) {
    servoArgs.insert(servoArgs.end(), {"--max-designation-age", fmt(options.maxDesignationAge, 3)});
  }

  bool ok = true;
  children.start("vsr-world", worldArgs);
  ok = waitFor([&] { return obs.haveTruth; }, 60.0, "vsr-world's ground truth");
  if (ok) {
    std::vector<std::string> drive = backend;
    drive.insert(drive.end(), deviceConfig.begin(), deviceConfig.end());
    children.start("vsr-drive", drive);
    children.start("vsr-pantilt", drive);
    children.start("vsr-camera", backend);
    children.start("vsr-servo", servoArgs);
    ok = waitFor([&] { return obs.haveStatus && obs.haveInfo && obs.servoListening(); }, 120.0,
                 "vsr-servo's first status");
  }

  double t0 = 0.0;  // simulated time of the designation
  double odometer0 = 0.0;
  auto wallDesignated = Clock::now();
  std::uint32_t id = 1;
  int redesignations = 0;
  if (ok && options.designate) {
    obs.poll();
    if (!obs.truth.targetInImage) {
      fail("the scenario's target is not in the left image at the start (truth pixel " +
           fmt(obs.truth.targetU, 1) + ", " + fmt(obs.truth.targetV, 1) + ")");
      ok = false;
    } else {
      const robot::Designation d = tr::approachTarget(obs.truth, id);
      t0 = obs.truth.time;
      odometer0 = obs.truth.odometer;
      sum.startTrueRange = obs.truth.range;
      obs.counting = true;
      obs.designate(d);
      wallDesignated = Clock::now();
      sum.setupTime = std::chrono::duration<double>(wallDesignated - wall0).count();
      spdlog::info(
          "designated the target at ({:.1f}, {:.1f}) in the frame of t = {:.2f} s, true "
          "range {:.2f} m",
          d.u, d.v, d.time, obs.truth.range);
    }
  }

  if (ok && options.designate) {
    report::ProgressOptions po;
    po.quiet = !options.progress;
    report::Progress progress("approach " + scenario.name, 1000, po);
    const double toGo = std::max(0.1, sum.startTrueRange - servo.drive.stopDistance);
    std::optional<double> arrivedAt;
    bool done = false;
    while (!done) {
      obs.poll();
      const robot::ServoStatus& s = obs.status;
      const double elapsed = s.time - t0;
      if (obs.haveTruth) {
        const double frac = std::clamp((sum.startTrueRange - obs.truth.range) / toGo, 0.0, 1.0);
        progress.update(static_cast<std::uint64_t>(std::lround(frac * 1000.0)));
      }
      if (tr::stopRequested()) {
        sum.endReason = "interrupted by signal " + std::to_string(tr::stopSignal());
        break;
      }
      if (auto e = children.ended()) {
        fail(*e);
        break;
      }
      if (s.designationId == id) {
        if (s.state == "arrived") {
          if (!arrivedAt) arrivedAt = s.time;
          if (s.time - *arrivedAt >= options.settleTime - 1e-9) {
            sum.endReason = "arrived: " + s.message;
            done = true;
          }
        } else if (s.state == "aborted") {
          sum.endReason = "aborted: " + s.message;
          done = true;
        }
      } else if (s.message.find("designation " + std::to_string(id) + " refused") !=
                 std::string::npos) {
        if (s.message.find("before this servo's first frame") != std::string::npos &&
            redesignations < 5 && obs.truth.targetInImage) {
          // The servo got its first frame after the one clicked on (it came up as the world
          // stepped): click again on the current image, as an operator would.
          ++redesignations;
          ++id;
          const robot::Designation d = tr::approachTarget(obs.truth, id);
          obs.designate(d);
          spdlog::info(
              "designation {} came before vsr-servo's first frame; designated again as {} "
              "in the frame of t = {:.2f} s",
              id - 1, id, d.time);
        } else {
          sum.endReason = "designation refused: " + s.message;
          done = true;
        }
      }
      if (!done && elapsed >= maxTime) {
        robot::Designation c;
        c.id = id + 1;
        c.action = robot::DesignationAction::kCancel;
        c.time = s.time;
        obs.designate(c);
        sum.endReason = "time limit of the run: " + fmt(maxTime, 0) + " simulated s";
        done = true;
      }
      if (!done && since(wallDesignated) >= options.timeout) {
        sum.endReason = "timed out after " + fmt(options.timeout, 0) + " wall-clock s";
        done = true;
      }
      if (!done) sleepFor(0.005);
    }
    progress.update(1000);
    progress.finish();
  }

  // Final measurements (the rover stands: the controller stopped it, or it still approaches).
  obs.poll();
  sum.wallTime = std::chrono::duration<double>(Clock::now() - wallDesignated).count();
  sum.finalState = obs.haveStatus ? obs.status.state : "none";
  sum.lastMessage = obs.status.message;
  sum.arrived = obs.status.designationId == id && obs.status.state == "arrived";
  if (obs.haveTruth) {
    sum.finalTrueRange = obs.truth.range;
    sum.finalGroundDistance = obs.truth.groundDistance;
    sum.distanceDriven = obs.truth.odometer - odometer0;
    sum.simTime = obs.truth.time - t0;
    if (obs.haveInfo) {
      sum.fixationErrorPx = std::hypot(obs.truth.targetU - (obs.u0 + servo.gaze.offset.x),
                                       obs.truth.targetV - (obs.v0 + servo.gaze.offset.y));
    }
    sum.trackingErrorPx =
        std::hypot(obs.status.u - obs.truth.targetU, obs.status.v - obs.truth.targetV);
  }
  sum.finalEstimatedRange = obs.status.range > 0.0 ? obs.status.range : std::nan("");
  sum.cycles = obs.cycles;
  if (!options.designate) sum.wallTime = 0.0;
  sum.loopRate = sum.wallTime > 0.0 ? static_cast<double>(sum.cycles) / sum.wallTime : 0.0;
  sum.realTimeFactor = sum.wallTime > 0.0 ? sum.simTime / sum.wallTime : 0.0;
  sum.reached = sum.arrived && sum.finalTrueRange < options.goalRange && !sum.failed;
  sum.events = obs.events;

  if (ok && (options.keepRunning || !options.designate)) {
    spdlog::info("the set keeps running: Ctrl-C (SIGINT) or SIGTERM ends it");
    while (!tr::stopRequested()) {
      if (auto e = children.ended()) {
        fail(*e);
        break;
      }
      sleepFor(0.05);
    }
    if (!options.designate && !sum.failed) {
      sum.endReason = "interrupted by signal " + std::to_string(tr::stopSignal());
    }
  }
  children.teardown();
  sum.processes = children.records();
  for (const ProcessRecord& p : sum.processes) {
    if (p.exitCode != 0 && !sum.failed) {
      sum.failed = true;
      sum.endReason += "; " + p.name + " exited with code " + std::to_string(p.exitCode) +
                       " (log " + p.log.string() + ")";
    }
  }
  sum.reached = sum.reached && !sum.failed;
  report::writeTextFile(out / "summary.json", sum.toJson().dump(2) + "\n");
  return sum;
}

}  // namespace vsr::launch
