// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-demo [--out DIR] [--scenario FILE] [--preset default|paper] [-q]
//
// The README's main job: the simulated traverse. The rover of the paper's first run (8.5 m to a
// rock ledge) is placed in the simulator with its head on the ledge; the operator's click
// designates a point on it; the vision-based controller (gaze fixation, stereo range, drive law,
// stop, supervisor) drives there from the camera images alone and stops within sampling
// distance. Prints the outcome and where the report is (report.md, summary.json,
// telemetry.csv and the figures in DIR). Exit status 0 when the goals are met (true range
// < 2 m, fixated within 3 px at 128x120), 1 otherwise.
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "vsrover/core/data_path.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/closed_loop.h"
#include "vsrover_app/cli.h"

namespace {

struct Args {
  std::string out = "out/demo";
  std::string scenario = "scenarios/ledge_8m.yaml";
  std::string preset = "default";
  bool quiet = false;
};

int run(const Args& a) {
  const std::filesystem::path file = std::filesystem::exists(a.scenario)
                                         ? std::filesystem::path(a.scenario)
                                         : vsr::DataPath::standard().find(a.scenario);
  const vsr::sim::Scenario scenario = vsr::sim::loadScenario(file);
  std::cout << "vsr-demo: " << scenario.name << " - " << scenario.description << "\n"
            << "  the operator designates the target point in the first image; the " << a.preset
            << " controller drives there from the images alone\n";
  vsr::simrover::RunOptions o;
  o.preset = a.preset;
  o.servo = vsr::control::ServoOptions::preset(a.preset);
  o.out = a.out;
  o.progress = !a.quiet;
  const vsr::simrover::RunSummary s = vsr::simrover::runClosedLoop(scenario, o);
  const std::filesystem::path out = std::filesystem::absolute(a.out);
  std::cout << s.briefReport() << "\n\n"
            << "report:    " << (out / "report.md").string() << "\n"
            << "numbers:   " << (out / "summary.json").string() << ", "
            << (out / "telemetry.csv").string() << "\n"
            << "figures:   " << (out / "trajectory.png").string()
            << " (path over the map), correlation.png,"
            << " range.png, image_track.png, commands.png\n"
            << "repeat it: vsr-sim run " << file.string() << " --preset " << a.preset
            << " --out DIR\n";
  return s.reached ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "vsr-demo: the simulated Marsokhod drives itself to a designated rock ledge (vision-based "
      "control)"};
  Args args;
  cli.add_option("-o,--out", args.out, "report folder")->capture_default_str();
  cli.add_option("--scenario", args.scenario, "scenario file (a path, or a name under data/)")
      ->capture_default_str();
  cli.add_option("--preset", args.preset, "controller preset: default or paper")
      ->check(CLI::IsMember({"default", "paper"}))
      ->capture_default_str();
  cli.add_flag("-q,--quiet", args.quiet, "no progress bar");
  if (const auto code = vsr::app::parseCommandLine(cli, argc, argv)) return *code;
  return vsr::app::runMain("vsr-demo", [&] { return run(args); });
}
