// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-sim render SCENARIO.yaml -o DIR [--frames N] [--map] [--prefix P] [--sheet H]
//
// Drives the scenario's traverse with the truth-guided driver (TruthDriver: ground truth, not
// vision) and writes to DIR: N stereo frames spread over the traverse (P000_left.png,
// P000_right.png, ...), truth.csv (every control cycle), truth.json (summary and the truth of
// the written frames), with --map map.png (top-down view with the path), with --plot
// attitude.png (roll and pitch over time) and with --sheet H sheet.png (the first and last left
// frames and the map, H pixels high: the pictures in docs/simulator.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"
#include "vsrover/report/csv_writer.h"
#include "vsrover/report/files.h"
#include "vsrover/report/overlay.h"
#include "vsrover/report/plot.h"
#include "vsrover/report/png.h"
#include "vsrover/report/progress.h"
#include "vsrover/sim/map.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/sim/truth_driver.h"

namespace vsr::simapp {
namespace {

struct RenderArgs {
  std::string scenario;
  std::string out;
  int frames = 3;
  bool map = false;
  std::string prefix = "frame";
  int sheet = 0;
  int sheetLevels = 64;
  bool plot = false;
};

// Area-averaged to height h, grey levels quantised to `levels` (smaller PNG files), as colour.
report::RgbImage thumbnail(const GrayImage& g, int h, int levels) {
  const int w =
      std::max(1, static_cast<int>(std::lround(static_cast<double>(g.width()) * h / g.height())));
  const GrayImage small = sim::resampleImage(g, w, h);
  const int step = std::max(1, 256 / std::max(2, levels));
  report::RgbImage out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int v = std::min(255, (small(x, y) / step) * step + step / 2);
      const auto b = static_cast<std::uint8_t>(v);
      out(x, y) = report::Rgb{b, b, b};
    }
  }
  return out;
}

report::RgbImage thumbnail(const report::RgbImage& c, int h) {
  const int w =
      std::max(1, static_cast<int>(std::lround(static_cast<double>(c.width()) * h / c.height())));
  GrayImage ch[3];
  for (int k = 0; k < 3; ++k) {
    GrayImage g(c.width(), c.height());
    for (int y = 0; y < c.height(); ++y) {
      for (int x = 0; x < c.width(); ++x)
        g(x, y) = k == 0 ? c(x, y).r : k == 1 ? c(x, y).g : c(x, y).b;
    }
    ch[k] = sim::resampleImage(g, w, h);
  }
  report::RgbImage out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) out(x, y) = report::Rgb{ch[0](x, y), ch[1](x, y), ch[2](x, y)};
  }
  return out;
}

// Panels side by side with a 4-pixel white gap, each with a caption.
report::RgbImage sheetOf(const std::vector<std::pair<report::RgbImage, std::string>>& panels) {
  int w = 0;
  int h = 0;
  for (const auto& p : panels) {
    w += p.first.width() + (w > 0 ? 4 : 0);
    h = std::max(h, p.first.height());
  }
  report::RgbImage out(w, h, report::colors::kWhite);
  int x0 = 0;
  for (const auto& [img, caption] : panels) {
    for (int y = 0; y < img.height(); ++y) {
      for (int x = 0; x < img.width(); ++x) out(x0 + x, y) = img(x, y);
    }
    x0 += img.width() + 4;
  }
  report::Overlay ov(out, 1);
  x0 = 0;
  for (const auto& [img, caption] : panels) {
    ov.text(Point2d{x0 + 4.0, 4.0}, caption, report::colors::kYellow, 0.4);
    x0 += img.width() + 4;
  }
  return ov.image();
}

// "<prefix><index, 3 digits>": the name of a stereo frame without "_left.png" / "_right.png".
std::string frameName(const std::string& prefix, std::size_t index) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%03zu", index);
  return prefix + digits;
}

nlohmann::json cameraJson(const sim::CameraTruth& c) {
  nlohmann::json j{{"pixel", {c.pixel.x, c.pixel.y}},
                   {"depth_m", c.depth},
                   {"in_front", c.inFront},
                   {"in_image", c.inImage}};
  if (c.visible) j["visible"] = *c.visible;
  return j;
}

nlohmann::json truthJson(const sim::Truth& t) {
  const sim::ChassisState& c = t.chassis;
  return {{"time_s", t.time},
          {"body",
           {{"x", c.x},
            {"y", c.y},
            {"z", c.z},
            {"yaw_deg", c.yaw * kDegPerRad},
            {"pitch_deg", c.pitch * kDegPerRad},
            {"roll_deg", c.roll * kDegPerRad},
            {"front_pitch_deg", c.frontPitch * kDegPerRad},
            {"rear_pitch_deg", c.rearPitch * kDegPerRad}}},
          {"pan_deg", t.pan * kDegPerRad},
          {"tilt_deg", t.tilt * kDegPerRad},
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
  if (a.sheet < 0 || a.sheet > 2000)
    throw InvalidArgument("--sheet " + std::to_string(a.sheet) + " must be in [0, 2000]");
  if (a.sheetLevels < 2 || a.sheetLevels > 256) {
    throw InvalidArgument("--sheet-levels " + std::to_string(a.sheetLevels) +
                          " must be in [2, 256]");
  }
  const sim::Scenario scenario = sim::loadScenario(a.scenario);
  const std::filesystem::path out(a.out);
  // None of the files written may replace the scenario.
  report::FileRoles roles;
  roles.inputFiles = {a.scenario};
  roles.outputFiles = {out / "truth.csv", out / "truth.json", out / "attitude.png", out / "map.png",
                       out / "sheet.png"};
  for (int k = 0; k < a.frames; ++k) {
    const std::string name = frameName(a.prefix, static_cast<std::size_t>(k));
    roles.outputFiles.push_back(out / (name + "_left.png"));
    roles.outputFiles.push_back(out / (name + "_right.png"));
  }
  report::refuseInputOverwrite(roles);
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
  at.reserve(static_cast<std::size_t>(a.frames));
  for (int k = 0; k < a.frames; ++k) {
    at.push_back(a.frames == 1 ? 0
                               : static_cast<long>(std::lround(static_cast<double>(cycles) * k /
                                                               (a.frames - 1))));
  }

  // Pass 2: the same traverse (deterministic), logging every cycle and rendering the chosen ones.
  sim::Simulator sim(scenario);
  sim::TruthDriver driver(scenario.route);
  report::CsvWriter csv(out / "truth.csv",
                        {"t_s",
                         "x_m",
                         "y_m",
                         "z_m",
                         "yaw_deg",
                         "pitch_deg",
                         "roll_deg",
                         "front_pitch_deg",
                         "rear_pitch_deg",
                         "pan_deg",
                         "tilt_deg",
                         "v_mps",
                         "w_radps",
                         "left_u",
                         "left_v",
                         "right_u",
                         "right_v",
                         "disparity_px",
                         "range_m",
                         "ground_distance_m",
                         "left_in_image",
                         "right_in_image",
                         "odometer_m"},
                        report::CsvOptions{.decimals = 5, .flushEachRow = false});
  nlohmann::json frames = nlohmann::json::array();
  std::vector<Eigen::Vector2d> path;
  std::vector<double> ts, roll, pitch, front, rear;
  const sim::ChassisState start = sim.truth().chassis;
  report::Progress progress("rendering " + scenario.name, static_cast<std::uint64_t>(cycles + 1));
  sim::StereoFrame frame;
  std::vector<std::pair<GrayImage, std::string>> shots;  // for the sheet
  std::size_t next = 0;
  for (long cycle = 0; cycle <= cycles; ++cycle) {
    const sim::Truth t = sim.truth();
    const sim::ChassisState& c = t.chassis;
    path.emplace_back(c.x, c.y);
    ts.push_back(t.time);
    roll.push_back(c.roll * kDegPerRad);
    pitch.push_back(c.pitch * kDegPerRad);
    front.push_back(c.frontPitch * kDegPerRad);
    rear.push_back(c.rearPitch * kDegPerRad);
    csv.row(t.time, c.x, c.y, c.z, c.yaw * kDegPerRad, c.pitch * kDegPerRad, c.roll * kDegPerRad,
            c.frontPitch * kDegPerRad, c.rearPitch * kDegPerRad, t.pan * kDegPerRad,
            t.tilt * kDegPerRad, t.drive.v, t.drive.w, t.left.pixel.x, t.left.pixel.y,
            t.right.pixel.x, t.right.pixel.y, t.disparity, t.range, t.groundDistance,
            t.left.inImage, t.right.inImage, t.odometer);
    while (next < at.size() && at[next] == cycle) {
      sim.renderStereo(frame);
      const std::string name = frameName(a.prefix, next);
      const std::string left = name + "_left.png";
      const std::string right = name + "_right.png";
      report::saveGray(out / left, frame.left);
      report::saveGray(out / right, frame.right);
      nlohmann::json j = truthJson(frame.truth);
      j["cycle"] = cycle;
      j["left_image"] = left;
      j["right_image"] = right;
      frames.push_back(j);
      if (a.sheet > 0) {
        char caption[96];
        std::snprintf(caption, sizeof caption, "t %.0f s, range %.1f m", frame.truth.time,
                      frame.truth.range);
        shots.emplace_back(frame.left, caption);
      }
      ++next;
    }
    const bool driving = driver.update(sim);
    if (cycle < cycles && driving) sim.step(dt);
    progress.update(static_cast<std::uint64_t>(cycle + 1));
  }
  progress.finish();
  csv.close();
  const sim::Truth last = sim.truth();
  if (a.plot) {
    report::Plot p("Chassis attitude: " + scenario.name);
    p.xlabel("time [s]").ylabel("angle [deg]");
    report::SeriesOptions thin;
    thin.lineWidth = 1;
    p.line("roll (mast)", ts, roll).line("pitch (mast)", ts, pitch);
    p.line("front segment pitch", ts, front, thin).line("rear segment pitch", ts, rear, thin);
    p.save(out / "attitude.png", Size{560, 260});
  }
  if (a.map || a.sheet > 0) {
    const report::RgbImage map =
        sim::renderMap(sim.world(), path, start, last.chassis, scenario.sim.drive, sim.target(),
                       sim.targetFeature());
    if (a.map) report::saveRgb(out / "map.png", map);
    if (a.sheet > 0) {
      std::vector<std::pair<report::RgbImage, std::string>> panels;
      if (!shots.empty())
        panels.emplace_back(thumbnail(shots.front().first, a.sheet, a.sheetLevels),
                            shots.front().second);
      if (shots.size() > 1)
        panels.emplace_back(thumbnail(shots.back().first, a.sheet, a.sheetLevels),
                            shots.back().second);
      panels.emplace_back(thumbnail(map, a.sheet), "map");
      report::saveRgb(out / "sheet.png", sheetOf(panels));
    }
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
  report::writeTextFile(out / "truth.json", summary.dump(2) + "\n");
  std::cout << scenario.name << ": " << (driver.arrived() ? "arrived" : "not arrived") << " after "
            << last.time << " s, " << last.odometer << " m driven, " << a.frames << " frames in "
            << out.string() << "\n";
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, Action& action) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand(
      "render", "render a scenario's traverse (truth-guided driver): frames, map, truth log");
  sub->add_option("scenario", args->scenario, "scenario file (data/scenarios/*.yaml)")->required();
  sub->add_option("-o,--out", args->out, "output folder")->required();
  sub->add_option("--frames", args->frames, "stereo frames spread over the traverse (0: none)")
      ->capture_default_str();
  sub->add_flag("--map", args->map, "also write map.png (top-down view with the path)");
  // The frames go into --out and nowhere else: the prefix is part of a file name, not a path,
  // and short enough that no frame name is ever cut (two frames would then share a file).
  sub->add_option("--prefix", args->prefix, "file name prefix of the frames")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& p) -> std::string {
            if (p.size() > 64) return "a prefix of at most 64 characters";
            if (p.find_first_of("/\\") != std::string::npos || p == "." || p == "..")
              return "'" + vsr::formatExcerpt(p) + "' is a path; give a file name prefix";
            return {};
          },
          "PREFIX"));
  sub->add_option("--sheet", args->sheet,
                  "also write sheet.png: first and last left frame and the map, this many pixels "
                  "high (0: none)")
      ->capture_default_str();
  sub->add_flag("--plot", args->plot,
                "also write attitude.png (roll, pitch and segment pitches vs time)");
  sub->add_option("--sheet-levels", args->sheetLevels,
                  "grey levels of the sheet's frames (2 .. 256; fewer: smaller file)")
      ->capture_default_str();
  sub->callback([&action, args] { action = [args] { return runRender(*args); }; });
}

}  // namespace vsr::simapp
