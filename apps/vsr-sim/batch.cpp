// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-sim batch [--seeds 50] [--first-seed 1] [--presets default,paper] [--jobs N] -o DIR
//               [--distance MIN,MAX] [--jolts N] [--max-jolt DEG] [--distractors N]
//               [--files SCENARIO.yaml...] [--run-outputs] [-q]
//
// Monte Carlo runs of the closed loop over generated scenarios (rocky terrain, wheel-side
// rocks jolting the chassis in roll up to +-5 deg, lighting drift, look-alike distractors),
// every preset on every seed; the success rates side by side in DIR/table.md (docs/control.md).
#include "vsrover/simrover/batch.h"

#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"

#include "vsrover/core/error.h"

namespace vsr::simapp {
namespace {

struct BatchArgs {
  simrover::BatchOptions batch;
  std::string presets = "default,paper";
  std::string distance = "6,10";
  int firstSeed = 1;
  bool quiet = false;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

int runBatchCommand(BatchArgs a) {
  a.batch.presets = split(a.presets);
  const std::vector<std::string> d = split(a.distance);
  if (d.size() != 2)
    throw InvalidArgument("--distance '" + a.distance + "' must be MIN,MAX (metres)");
  a.batch.scenarios.minDistance = std::stod(d[0]);
  a.batch.scenarios.maxDistance = std::stod(d[1]);
  if (a.firstSeed < 0)
    throw InvalidArgument("--first-seed " + std::to_string(a.firstSeed) + " must be >= 0");
  a.batch.firstSeed = static_cast<std::uint64_t>(a.firstSeed);
  a.batch.progress = !a.quiet;
  const simrover::BatchResult r = simrover::runBatch(a.batch);
  simrover::writeBatch(r);
  std::cout << r.markdownTable() << "\n"
            << r.runs.size() << " runs in " << static_cast<int>(r.wallTime)
            << " s; report: " << (a.batch.out / "table.md").string()
            << ", runs.md, batch.json, batch.csv, batch.png"
            << (a.batch.files.empty() ? ", scenarios/" : "") << "\n";
  return 0;
}

}  // namespace

void addBatchCommand(CLI::App& app, Action& action) {
  auto args = std::make_shared<BatchArgs>();
  simrover::BatchOptions& b = args->batch;
  CLI::App* sub =
      app.add_subcommand("batch", "Monte Carlo runs of the closed loop (default vs paper preset)");
  sub->add_option("-o,--out", b.out, "output folder")->required();
  sub->add_option("--seeds", b.seeds, "number of generated scenarios")->capture_default_str();
  sub->add_option("--first-seed", args->firstSeed, "first seed")->capture_default_str();
  sub->add_option("--presets", args->presets, "controller presets, comma-separated")
      ->capture_default_str();
  sub->add_option("-j,--jobs", b.jobs, "runs in parallel")->capture_default_str();
  sub->add_option("--distance", args->distance, "target distance range MIN,MAX (m)")
      ->capture_default_str();
  sub->add_option("--jolts", b.scenarios.jolts, "wheel-side rocks per scenario")
      ->capture_default_str();
  sub->add_option("--max-jolt", b.scenarios.maxJoltDeg, "largest roll jolt (deg)")
      ->capture_default_str();
  sub->add_option("--distractors", b.scenarios.distractors, "look-alike features per scenario")
      ->capture_default_str();
  sub->add_option("--rock-density", b.scenarios.rockDensity, "random rocks per square metre")
      ->capture_default_str();
  sub->add_option(
         "--files", b.files,
         "run these scenario files (e.g. data/scenarios/*.yaml) instead of generated ones; "
         "runs.md has one row per file")
      ->check(CLI::ExistingFile);
  sub->add_flag("--run-outputs", b.runOutputs,
                "also write each run's summary, telemetry and figures (runs/)");
  sub->add_flag("-q,--quiet", args->quiet, "no progress bar");
  sub->callback([&action, args] { action = [args] { return runBatchCommand(*args); }; });
}

}  // namespace vsr::simapp
