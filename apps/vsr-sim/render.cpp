// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-sim render SCENARIO.yaml -o DIR [--frames N] [--map] [--prefix P]
//
// Drives the scenario's traverse with the truth-guided driver (TruthDriver: ground truth, not
// vision) and writes to DIR: N stereo frames spread over the traverse (P000_left.png,
// P000_right.png, ...), truth.csv (every control cycle), truth.json (summary and the truth of
// the written frames) and, with --map, map.png (top-down view with the path).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "commands.h"
#include "vsrover/core/error.h"
#include "vsrover/report/csv_writer.h"
#include "vsrover/report/png.h"
#include "vsrover/report/progress.h"
#include "vsrover/sim/map.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/sim/truth_driver.h"

namespace vsr::simapp {
namespace {

constexpr double kRad = 180.0 / std::numbers::pi;

struct RenderArgs {
  std::string scenario;
  std::string out;
  int frames = 3;
  bool map = false;
  std::string prefix = "frame";
};

nlohmann::json cameraJson(const sim::CameraTruth& c) {
  nlohmann::json j{{"pixel", {c.pixel.x, c.pixel.y}}, {"depth_m", c.depth}, {"in_front", c.inFront},
                   {"in_image", c.inImage}};
  if (c.visible) j["visible"] = *c.visible;
  return j;
}

nlohmann::json truthJson(const sim::Truth& t) {
  const sim::ChassisState& c = t.chassis;
  return {{"time_s", t.time},
          {"body", {{"x", c.x}, {"y", c.y}, {"z", c.z}, {"yaw_deg", c.yaw * kRad}, {"pitch_deg", c.pitch * kRad},
                    {"roll_deg", c.roll * kRad}, {"front_pitch_deg", c.frontPitch * kRad},
                    {"rear_pitch_deg", c.rearPitch * kRad}}},
          {"pan_deg", t.pan * kRad},
          {"tilt_deg", t.tilt * kRad},
          {"target", {t.target.x(), t.target.y(), t.target.z()}},
          {"left", cameraJson(t.left)},
          {"right", cameraJson(t.right)},
          {"range_m", t.range},
          {"ground_distance_m", t.groundDistance},
          {"disparity_px", t.disparity},
          {"odometer_m", t.odometer},
          {"gain", {t.gainLeft, t.gainRight}},
          {"offset", {t.offsetLeft, t.offsetRight}}};
}

int runRender(const RenderArgs& a) {
  if (a.frames < 0) throw InvalidArgument("--frames " + std::to_string(a.frames) + " must be >= 0");
  const sim::Scenario scenario = sim::loadScenario(a.scenario);
  const std::filesystem::path out(a.out);
  std::filesystem::create_directories(out);
  const double dt = 1.0 / scenario.route.controlRate;
  const auto maxCycles = static_cast<long>(std::ceil(scenario.route.maxTime / dt));

  // Pass 1 (no images): how long the traverse takes, so frames can be spread over it.
  long cycles = 0;
  {
    sim::Simulator sim(scenario);
    sim::TruthDriver driver(scenario.route);
    while (cycles < maxCycles && driver.update(sim)) {
      sim.step(dt);
      ++cycles;
    }
  }
  std::vector<long> at;
  for (int k = 0; k < a.frames; ++k) {
    at.push_back(a.frames == 1 ? 0 : static_cast<long>(std::lround(static_cast<double>(cycles) * k / (a.frames - 1))));
  }

  // Pass 2: the same traverse (deterministic), logging every cycle and rendering the chosen ones.
  sim::Simulator sim(scenario);
  sim::TruthDriver driver(scenario.route);
  report::CsvWriter csv(out / "truth.csv",
                        {"t_s", "x_m", "y_m", "z_m", "yaw_deg", "pitch_deg", "roll_deg", "front_pitch_deg",
                         "rear_pitch_deg", "pan_deg", "tilt_deg", "v_mps", "w_radps", "left_u", "left_v",
                         "right_u", "right_v", "disparity_px", "range_m", "ground_distance_m", "left_in_image",
                         "right_in_image", "odometer_m"},
                        report::CsvOptions{.decimals = 5, .flushEachRow = false});
  nlohmann::json frames = nlohmann::json::array();
  std::vector<Eigen::Vector2d> path;
  const sim::ChassisState start = sim.truth().chassis;
  report::Progress progress("rendering " + scenario.name, static_cast<std::uint64_t>(cycles + 1));
  sim::StereoFrame frame;
  std::size_t next = 0;
  for (long cycle = 0; cycle <= cycles; ++cycle) {
    const sim::Truth t = sim.truth();
    const sim::ChassisState& c = t.chassis;
    path.emplace_back(c.x, c.y);
    csv.row(t.time, c.x, c.y, c.z, c.yaw * kRad, c.pitch * kRad, c.roll * kRad, c.frontPitch * kRad,
            c.rearPitch * kRad, t.pan * kRad, t.tilt * kRad, t.drive.v, t.drive.w, t.left.pixel.x, t.left.pixel.y,
            t.right.pixel.x, t.right.pixel.y, t.disparity, t.range, t.groundDistance, t.left.inImage,
            t.right.inImage, t.odometer);
    while (next < at.size() && at[next] == cycle) {
      sim.renderStereo(frame);
      char name[64];
      std::snprintf(name, sizeof name, "%s%03zu", a.prefix.c_str(), next);
      const std::string left = std::string(name) + "_left.png";
      const std::string right = std::string(name) + "_right.png";
      report::saveGray(out / left, frame.left);
      report::saveGray(out / right, frame.right);
      nlohmann::json j = truthJson(frame.truth);
      j["cycle"] = cycle;
      j["left_image"] = left;
      j["right_image"] = right;
      frames.push_back(j);
      ++next;
    }
    const bool driving = driver.update(sim);
    if (cycle < cycles && driving) sim.step(dt);
    progress.update(static_cast<std::uint64_t>(cycle + 1));
  }
  progress.finish();
  csv.close();
  const sim::Truth last = sim.truth();
  if (a.map) {
    report::saveRgb(out / "map.png", sim::renderMap(sim.world(), path, start, last.chassis, scenario.sim.drive,
                                                    sim.target(), sim.targetFeature()));
  }
  nlohmann::json summary{{"scenario", scenario.name},
                         {"description", scenario.description},
                         {"paper", scenario.paper},
                         {"file", scenario.file.string()},
                         {"seed", scenario.seed},
                         {"driver", "truth-guided (ground truth, not vision)"},
                         {"arrived", driver.arrived()},
                         {"simulated_s", last.time},
                         {"cycles", cycles},
                         {"distance_driven_m", last.odometer},
                         {"final_ground_distance_m", last.groundDistance},
                         {"final_range_m", last.range},
                         {"frames", frames}};
  if (a.map) summary["map"] = "map.png";
  std::ofstream js(out / "truth.json");
  js << summary.dump(2) << "\n";
  if (!js) throw IoError("cannot write '" + (out / "truth.json").string() + "'");
  std::cout << scenario.name << ": " << (driver.arrived() ? "arrived" : "not arrived") << " after "
            << last.time << " s, " << last.odometer << " m driven, " << a.frames << " frames in " << out.string()
            << "\n";
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, Action& action) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "render a scenario's traverse (truth-guided driver): frames, map, truth log");
  sub->add_option("scenario", args->scenario, "scenario file (data/scenarios/*.yaml)")->required();
  sub->add_option("-o,--out", args->out, "output folder")->required();
  sub->add_option("--frames", args->frames, "stereo frames spread over the traverse (0: none)")->capture_default_str();
  sub->add_flag("--map", args->map, "also write map.png (top-down view with the path)");
  sub->add_option("--prefix", args->prefix, "file name prefix of the frames")->capture_default_str();
  sub->callback([&action, args] { action = [args] { return runRender(*args); }; });
}

}  // namespace vsr::simapp
