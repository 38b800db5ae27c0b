// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-sim capture-calibration [--scenario S] -o DIR [--targets 12] [--distant 1] [--seed N]
//                             [--format png|jpg] [--jpeg-quality Q]
//
// Renders a stereo calibration capture set (targets at known distances, plus distant ones for
// the roll calibration) in the vsrover-capture-1 format that vsr-calibrate reads. The cameras
// (misalignment, noise), head and lighting are the scenario's when --scenario is given.
#include <iostream>
#include <memory>

#include "commands.h"

#include "vsrover/core/data_path.h"
#include "vsrover/sim/capture.h"
#include "vsrover/sim/scenario.h"

namespace vsr::simapp {
namespace {

struct CaptureArgs {
  std::string scenario;
  std::string out;
  sim::CaptureOptions capture;
  int seed = -1;
};

int runCapture(CaptureArgs a) {
  sim::SimulatorOptions options;
  DataPath path = DataPath::standard();
  if (!a.scenario.empty()) {
    const sim::Scenario s = sim::loadScenario(a.scenario);
    options = s.sim;
    path = s.dataPath;
    if (a.seed < 0) a.capture.seed = s.seed;
  }
  if (a.seed >= 0) a.capture.seed = static_cast<std::uint64_t>(a.seed);
  const std::vector<sim::CaptureTarget> targets =
      sim::writeCaptureSet(a.out, a.capture, options, path);
  for (const sim::CaptureTarget& t : targets) {
    std::cout << t.name << "  distance " << t.distance << " m  pixel (" << t.pixel.x << ", "
              << t.pixel.y << ")  true disparity " << t.disparity << " px\n";
  }
  std::cout << targets.size() << " stereo pairs and manifest.yaml in " << a.out << "\n";
  return 0;
}

}  // namespace

void addCaptureCalibrationCommand(CLI::App& app, Action& action) {
  auto args = std::make_shared<CaptureArgs>();
  CLI::App* sub = app.add_subcommand(
      "capture-calibration",
      "render a twelve-target stereo calibration capture set (vsrover-capture-1)");
  sub->add_option("--scenario", args->scenario,
                  "take cameras, head, lighting from this scenario file");
  sub->add_option("-o,--out", args->out, "output folder")->required();
  sub->add_option("--targets", args->capture.targets,
                  "near targets, spread from --nearest to --farthest")
      ->capture_default_str();
  sub->add_option("--nearest", args->capture.nearest, "nearest target (m)")->capture_default_str();
  sub->add_option("--farthest", args->capture.farthest, "farthest near target (m)")
      ->capture_default_str();
  sub->add_option("--distant", args->capture.distantTargets, "distant targets (>= 50 m)")
      ->capture_default_str();
  sub->add_option("--distant-distance", args->capture.distantDistance,
                  "distance of the distant target (m)")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "seed (default: the scenario's, else 1)");
  sub->add_option("--format", args->capture.imageFormat, "image format: png or jpg")
      ->capture_default_str();
  sub->add_option("--jpeg-quality", args->capture.jpegQuality, "JPEG quality (50 .. 100)")
      ->capture_default_str();
  sub->add_option("--max-offset", args->capture.maxOffsetPixels,
                  "largest offset of the target from the image centre (px)")
      ->capture_default_str();
  sub->callback([&action, args] { action = [args] { return runCapture(*args); }; });
}

}  // namespace vsr::simapp
