// SPDX-License-Identifier: GPL-2.0-or-later
// runLaunch: the launch step by step (launch.h); each step is in its own file.
#include "launch.h"

#include "command_lines.h"
#include "format.h"
#include "launch_run.h"
#include "preparation.h"

#include "vsrover/core/error.h"
#include "vsrover/report/files.h"
#include "vsrover/transport/topics.h"

namespace vsr::launch {

namespace tr = vsr::transport;

void LaunchOptions::validate() const {
  if (scenario.empty()) throw InvalidArgument("vsr-launch: a scenario file is required");
  if (out.empty()) throw InvalidArgument("vsr-launch: an output folder is required");
  if (preset != "default" && preset != "paper") {
    throw InvalidArgument("vsr-launch: preset '" + preset + "' is not default or paper");
  }
  if (!(timeScale > 0.0 && timeScale <= 100.0)) {
    throw InvalidArgument("vsr-launch: time scale " + formatFixedOr(timeScale, 2, "n/a") +
                          " must be in (0, 100]");
  }
  if (!(lockstepTimeout >= 0.01 && lockstepTimeout <= 10.0)) {
    throw InvalidArgument("vsr-launch: lockstep timeout " +
                          formatFixedOr(lockstepTimeout, 3, "n/a") + " s must be in 0.01 .. 10 s");
  }
  if (!(maxTime >= 0.0))
    throw InvalidArgument("vsr-launch: max time " + formatFixedOr(maxTime, 2, "n/a") +
                          " s must be >= 0");
  if (!(timeout > 0.0))
    throw InvalidArgument("vsr-launch: timeout " + formatFixedOr(timeout, 2, "n/a") +
                          " s must be > 0");
  if (!(settleTime >= 0.0))
    throw InvalidArgument("vsr-launch: settle time " + formatFixedOr(settleTime, 2, "n/a") +
                          " s must be >= 0");
  if (!(goalRange > 0.0))
    throw InvalidArgument("vsr-launch: goal range " + formatFixedOr(goalRange, 2, "n/a") +
                          " m must be > 0");
  if (domain < -1 || domain > 232) {
    throw InvalidArgument("vsr-launch: domain " + std::to_string(domain) + " is outside 0 .. 232");
  }
  tr::validateNamespace(ns);
}

LaunchSummary runLaunch(const LaunchOptions& options) {
  options.validate();
  const auto wall0 = Clock::now();
  const LaunchPlan plan = loadPlan(options);
  const RunFolder folder = prepareRunFolder(options, plan);
  LaunchRun run(options, plan, folder, wall0);
  bool ok = run.startProcesses(commandLines(options, folder, plan.servo.period));
  if (ok && options.designate) {
    ok = run.designate();
    if (ok) run.waitForArrivalOrFailure();
  }
  run.measure();
  if (ok && (options.keepRunning || !options.designate)) run.keepRunning();
  run.tearDown();
  report::writeTextFile(folder.out / "summary.json", run.summary().toJson().dump(2) + "\n");
  return run.summary();
}

}  // namespace vsr::launch
