// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-sim run SCENARIO.yaml [--preset paper|default] [--config FILE] [--out DIR] [--calib FILE]
//             [--no-attitude] [--max-time S] [--no-plots] [--check] [-q]
//
// The whole loop in one process: the scenario's world and rover, the vision-based controller
// on the simulated devices, the operator's designation of the scenario's target point, the
// traverse; summary.json, telemetry.csv and the figures in DIR (docs/control.md).
#include <iostream>
#include <memory>

#include "commands.h"

#include "vsrover/control/control_yaml.h"
#include "vsrover/report/files.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/closed_loop.h"

namespace vsr::simapp {
namespace {

struct RunArgs {
  std::string scenario;
  std::string preset = "default";
  std::string config;
  std::string out;
  std::string calib;
  bool noAttitude = false;
  double maxTime = 0.0;
  bool noPlots = false;
  bool check = false;
  bool quiet = false;
};

int runRun(const RunArgs& a) {
  const sim::Scenario scenario = sim::loadScenario(a.scenario);
  simrover::RunOptions o;
  o.preset = a.preset;
  o.servo = control::ServoOptions::preset(a.preset);
  if (!a.config.empty()) {
    // The file's own `preset` key (if any) wins over --preset.
    const config::Node root = config::loadFile(a.config);
    config::read(root.isMap() && root.has("control") ? root.child("control") : root, o.servo);
    o.preset = a.preset + "+" + std::filesystem::path(a.config).filename().string();
  }
  if (!a.calib.empty()) o.calibration = StereoCalibration::load(a.calib);
  o.attitudeSensor = !a.noAttitude;
  o.maxTime = a.maxTime;
  o.plots = !a.noPlots;
  o.progress = !a.quiet;
  o.out = a.out;
  // The run's files (calibration.yaml, options.yaml, ...) may not replace what it reads.
  report::FileRoles roles;
  roles.inputFiles = {a.scenario, a.config, a.calib};
  roles.outputFiles = simrover::runOutputFiles(o);
  report::refuseInputOverwrite(roles);
  const simrover::RunSummary s = simrover::runClosedLoop(scenario, o);
  std::cout << s.briefReport() << "\n";
  if (!a.out.empty()) std::cout << "report: " << a.out << "/summary.json (figures *.png)\n";
  return a.check && !s.reached ? 1 : 0;
}

}  // namespace

void addRunCommand(CLI::App& app, Action& action) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand(
      "run", "drive to a scenario's target with the vision-based controller (closed loop)");
  sub->add_option("scenario", args->scenario, "scenario file (data/scenarios/*.yaml)")->required();
  sub->add_option("--preset", args->preset, "controller preset: default or paper")
      ->check(CLI::IsMember({"default", "paper"}))
      ->capture_default_str();
  sub->add_option("--config", args->config,
                  "controller options YAML (docs/control.md), over the preset");
  sub->add_option("-o,--out", args->out, "output folder (summary.json, telemetry.csv, figures)");
  sub->add_option("--calib", args->calib,
                  "stereo calibration file (default: calibrate the scenario's cameras first)");
  sub->add_flag("--no-attitude", args->noAttitude, "no chassis attitude sensor");
  sub->add_option("--max-time", args->maxTime,
                  "give up after this many simulated seconds (0: the scenario's)")
      ->capture_default_str();
  sub->add_flag("--no-plots", args->noPlots, "write no PNG figures");
  sub->add_flag("--check", args->check, "exit with status 1 when the goals are not met");
  sub->add_flag("-q,--quiet", args->quiet, "no progress bar");
  sub->callback([&action, args] { action = [args] { return runRun(*args); }; });
}

}  // namespace vsr::simapp
