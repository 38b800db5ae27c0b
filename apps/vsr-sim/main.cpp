// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-sim <subcommand> ...: the Marsokhod simulator from the command line.
//   render               PNG frames, a top-down map and the truth log of a scenario's traverse
//   capture-calibration  a simulated twelve-target stereo capture set for vsr-calibrate
//   run                  the closed loop: drive to a scenario's target with the controller
//   batch                Monte Carlo runs of the closed loop, default vs paper preset
#include <CLI/CLI.hpp>

#include "commands.h"

#include "vsrover_app/cli.h"

int main(int argc, char** argv) {
  CLI::App app{"vsr-sim: the simulated Marsokhod rover (terrain, chassis, mast, stereo cameras)"};
  app.require_subcommand(1);
  vsr::simapp::Action action;
  vsr::simapp::addRenderCommand(app, action);
  vsr::simapp::addCaptureCalibrationCommand(app, action);
  vsr::simapp::addRunCommand(app, action);
  vsr::simapp::addBatchCommand(app, action);
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;
  return vsr::app::runMain("vsr-sim", [&] { return action(); });
}
