// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-world: the simulated world, in its own process.
//
//   vsr-world SCENARIO.yaml [--namespace sim] [--public-namespace NS] [--rate 50]
//             [--camera-rate 10] [--time-scale 1] [--no-cameras] [--lockstep]
//             [--lockstep-timeout 0.2] [--state-period S] [--domain N]
//
// Owns the one simulator and serves the rover's drive, head and cameras over DDS in its
// namespace, for vsr-drive, vsr-pantilt and vsr-camera with `--backend world`; publishes clock
// and imu in the controller's namespace and the ground truth in its own; free-running on the
// wall clock or, with --lockstep, one frame period per answer of the controller. What it
// serves, publishes and how it steps: vsrover/simrover/world.h.
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/world.h"
#include "vsrover/transport/device_program.h"
#include "vsrover/transport/participant.h"
#include "vsrover/transport/process.h"
#include "vsrover_app/cli.h"
#include "vsrover_app/dds_options.h"

int main(int argc, char** argv) {
  CLI::App app{
      "The simulated world in its own process: serves the simulated rover's drive, head "
      "and cameras over DDS (namespace sim) for vsr-drive/vsr-pantilt/vsr-camera "
      "--backend world, and publishes clock, imu and ground truth."};
  vsr::transport::ProgramOptions common;
  common.ns = "sim";
  vsr::app::addProgramOptions(app, common);
  vsr::simrover::WorldOptions world;
  std::string scenarioFile;
  bool noCameras = false;
  app.add_option("scenario", scenarioFile, "scenario YAML (data/scenarios/...)")->required();
  app.add_option("--public-namespace", world.publicNs,
                 "namespace of clock and imu (default: none)");
  app.add_option("--rate", world.rate, "simulation steps per wall-clock second (default 50)");
  app.add_option("--camera-rate", world.cameraRate,
                 "stereo frames per simulated second (default 10)");
  app.add_option("--time-scale", world.timeScale,
                 "simulated seconds per wall-clock second (default 1)");
  app.add_flag("--no-cameras", noCameras, "do not render (drive and head only)");
  app.add_flag("--lockstep", world.lockstep,
               "advance one frame period per answer of the controller (vsr-servo), as fast as "
               "the processes allow (--rate and --time-scale do not apply)");
  app.add_option("--lockstep-timeout", world.lockstepOptions.timeout,
                 "with --lockstep: advance without an answer after this many wall-clock seconds "
                 "(default 0.2)");
  app.add_option("--state-period", world.statePeriod,
                 "period of the world's drive and head states (s; default 0.05, with --lockstep "
                 "0.005)");
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-world", [&]() -> int {
    vsr::transport::DomainOptions domain;
    if (!vsr::transport::startProgram("vsr-world", common, domain)) return 0;
    world.ns = common.ns;
    world.cameras = !noCameras;
    world.validate();
    const vsr::sim::Scenario scenario = vsr::sim::loadScenario(scenarioFile);
    spdlog::info("scenario '{}': {}", scenario.name, scenario.description);
    const vsr::transport::Participant participant(domain);
    vsr::simrover::World w(participant, scenario, world, vsr::transport::logEvents());
    w.run(vsr::transport::stopRequested);
    return 0;
  });
}
