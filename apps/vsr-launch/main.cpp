// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-launch: the whole rover on loopback for a scenario, as separate processes (launch.h).
//
//   vsr-launch SCENARIO.yaml [-o OUT] [--preset default|paper] [--config FILE] [--calib FILE]
//              [--time lockstep|realtime] [--time-scale S] [--max-time S] [--timeout S]
//              [--no-designate] [--keep-running] [--domain N] [--namespace NS] [--log-level L]
//              [--bin-dir DIR] [--check] [-q]
//
// Starts vsr-world, vsr-drive, vsr-pantilt, vsr-camera and vsr-servo (logs in
// OUT/logs/<program>.log), designates the scenario's target, waits for arrival, writes
// OUT/summary.json and tears the set down (also on Ctrl-C/SIGTERM, or as soon as any process ends
// on its own).
#include <iostream>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "launch.h"

#include "vsrover/core/error.h"
#include "vsrover/transport/process.h"
#include "vsrover_app/cli.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Start the rover's processes on loopback for a scenario (vsr-world, vsr-drive, "
      "vsr-pantilt, vsr-camera, vsr-servo), designate its target, wait for arrival, "
      "tear everything down."};
  vsr::launch::LaunchOptions o;
  std::string scenario, out, config, calib, time = "lockstep", binDir;
  bool noDesignate = false;
  bool check = false;
  bool quiet = false;
  app.add_option("scenario", scenario, "scenario file (data/scenarios/*.yaml)")->required();
  app.add_option("-o,--out", out,
                 "output folder: logs/, calibration.yaml, summary.json (default vsr-launch-out)");
  app.add_option("--preset", o.preset, "controller preset: default or paper")
      ->check(CLI::IsMember({"default", "paper"}));
  app.add_option("--config", config, "controller options YAML (docs/control.md), over the preset");
  app.add_option("--calib", calib,
                 "stereo calibration (default: calibrate the scenario's cameras first)");
  app.add_option("--time", time,
                 "lockstep (default: the world's clock drives everyone, as fast as the "
                 "processes allow) or realtime (the world follows the wall clock)")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--time-scale", o.timeScale,
                 "realtime: simulated seconds per wall-clock second (default 1)");
  app.add_option("--lockstep-timeout", o.lockstepTimeout,
                 "lockstep: the world advances without the controller's answer after this many "
                 "wall-clock seconds (default 0.2)");
  app.add_option("--max-time", o.maxTime,
                 "give up after this many simulated seconds (default: the scenario's)");
  app.add_option("--timeout", o.timeout,
                 "give up after this many wall-clock seconds (default 900)");
  app.add_option("--settle", o.settleTime,
                 "keep fixating this long after arrival (simulated s, default 2)");
  app.add_option("--goal-range", o.goalRange,
                 "reached: arrived with the true range below this (m, default 2)");
  app.add_flag("--no-designate", noDesignate,
               "start the set and wait for Ctrl-C (designate with another tool)");
  app.add_flag("--keep-running", o.keepRunning, "after the end, keep the set running until Ctrl-C");
  app.add_option("--max-designation-age", o.maxDesignationAge,
                 "vsr-servo's limit on a designation's age (s; default: the servo's 5 s)");
  app.add_option("--domain", o.domain,
                 "DDS domain id of every process (default: ROS_DOMAIN_ID or 0)");
  app.add_option("--namespace", o.ns,
                 "controller's ROS 2 namespace (default: none; the world's is NS/sim)");
  app.add_option("--log-level", o.logLevel, "log level of the processes (default info)");
  app.add_option("--bin-dir", binDir, "folder of the programs (default: next to vsr-launch)");
  app.add_flag("--check", check, "exit with status 1 when the target was not reached");
  app.add_flag("-q,--quiet", quiet, "no progress bar");
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-launch", [&]() -> int {
    auto logger = spdlog::stderr_color_mt("vsr-launch");
    spdlog::set_default_logger(logger);
    spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
    vsr::transport::installStopSignals();
    o.scenario = scenario;
    o.out = out.empty() ? "vsr-launch-out" : out;
    o.config = config;
    o.calib = calib;
    o.time =
        time == "realtime" ? vsr::launch::TimeMode::kRealtime : vsr::launch::TimeMode::kLockstep;
    o.designate = !noDesignate;
    o.binDir = binDir;
    o.progress = !quiet;
    const vsr::launch::LaunchSummary s = vsr::launch::runLaunch(o);
    std::cout << s.briefReport() << "\nsummary: " << (o.out / "summary.json").string() << "\n";
    if (s.failed) return 1;
    return check && !s.reached ? 1 : 0;
  });
}
