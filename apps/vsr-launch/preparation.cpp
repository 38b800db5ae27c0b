// SPDX-License-Identifier: GPL-2.0-or-later
#include "preparation.h"

#include <spdlog/spdlog.h>

#include "vsrover/control/control_yaml.h"
#include "vsrover/report/files.h"
#include "vsrover/simrover/sim_calibration.h"

namespace vsr::launch {

namespace fs = std::filesystem;

LaunchPlan loadPlan(const LaunchOptions& options) {
  LaunchPlan plan{sim::loadScenario(options.scenario),
                  control::ServoOptions::preset(options.preset), 0.0};
  if (!options.config.empty()) {
    const config::Node root = config::loadFile(options.config);
    config::read(root.isMap() && root.has("control") ? root.child("control") : root, plan.servo);
  }
  plan.maxTime = options.maxTime > 0.0 ? options.maxTime : plan.scenario.route.maxTime;
  return plan;
}

RunFolder prepareRunFolder(const LaunchOptions& options, const LaunchPlan& plan) {
  RunFolder f;
  f.out = options.out;
  f.logDir = f.out / "logs";
  fs::create_directories(f.logDir);

  f.calibration = options.calib;
  if (f.calibration.empty()) {
    f.calibration = f.out / "calibration.yaml";
    spdlog::info("calibrating the scenario's cameras for the controller's range correlator");
    const sim::Scenario& s = plan.scenario;
    simrover::calibrateSimCameras(s.sim, s.dataPath, plan.servo.range, s.seed,
                                  f.out / "calibration-capture")
        .calibration.save(f.calibration);
    spdlog::info("calibration written to {}", f.calibration.string());
  } else {
    (void)StereoCalibration::load(f.calibration);  // fail early on a bad file
  }

  if (options.time == TimeMode::kLockstep) {
    // Lockstep waits for the devices' states to show the new time before each frame: publish
    // them often (vsrover/simrover/lockstep.h).
    const fs::path devices = f.out / "devices.yaml";
    report::writeTextFile(devices,
                          "# vsr-launch (lockstep): device state periods\n"
                          "drive: {state_period: 0.005}\npantilt: {state_period: 0.005}\n");
    f.deviceConfig = {"--config", devices.string()};
  }
  return f;
}

}  // namespace vsr::launch
